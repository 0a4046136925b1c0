// The bundled examples (examples/<name>.json) are reviewed fixtures: a test
// compares each with the text its construction writes, and never rewrites it.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace olc::test {

// Expects examples/<name>.json to be exactly `expected`; returns the file's
// text. With OLC_EXAMPLES_OUT=DIR in the environment, `expected` is also
// written to DIR/<name>.json, for scripts/write_examples.sh to show the
// difference to a person (the test still fails on it).
inline std::string check_bundled_example_text(const std::string& name, const std::string& expected) {
  if (const char* out = std::getenv("OLC_EXAMPLES_OUT"))
    std::ofstream(std::string(out) + "/" + name + ".json") << expected;
  const std::string path = std::string(OLC_SOURCE_DIR) + "/examples/" + name + ".json";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path << " is missing (scripts/write_examples.sh writes it, for review)";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected) << path << " differs from its construction (scripts/write_examples.sh shows how)";
  return text.str();
}

}  // namespace olc::test
