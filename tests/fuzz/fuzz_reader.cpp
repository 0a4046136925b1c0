// libFuzzer harness for the reader: any bytes end in an instance or in one
// InputError of one bounded line, never a crash, a hang or another exception;
// what is read is written and read back to the same text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "mdp/json_io.hpp"

namespace {

void check_one_line(const olc::InputError& e) {
  const std::string line = e.path + ": " + e.what();
  if (line.find_first_of("\n\r") != std::string::npos || line.size() > 4000) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  olc::Instance<olc::Rational> instance;
  try {
    instance = olc::read_instance_string(text);
  } catch (const olc::InputError& e) {
    check_one_line(e);
    return 0;
  }
  // "p/q" may need more digits than the decimal it came from ("1e-1000").
  olc::ReadOptions wide;
  wide.max_number_digits = 4 * wide.max_number_digits + 4;
  const std::string written = olc::write_instance_json(instance);
  if (olc::write_instance_json(olc::read_instance_string(written, wide)) != written) std::abort();
  return 0;
}
