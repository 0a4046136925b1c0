// libFuzzer harness for the whole pipeline on small inputs: the reader, then
// everything olc_check computes (analyse_instance, and in the floating modes
// the conversion, the representability check and the exact re-check of
// undecided rows), in the scalar chosen by the input's length modulo 3
// (exact, mpfr, double; append spaces to an input to try another). Every
// input must end in a result or in one of the exceptions the tools report
// as one line (docs/testing.md): InputError, ChunkLimitError, a solver's
// non-convergence. In the floating modes no reported number is inf or nan.
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "cli/check_report.hpp"
#include "mdp/json_io.hpp"
#include "mdp/representable.hpp"
#include "properties/analysis.hpp"

namespace {

using namespace olc;

// Tight limits: the harness is for crashes and stray exceptions, not for
// the run time of large inputs (the tools' limits and timeouts bound that).
ReadOptions tight_limits() {
  ReadOptions o;
  o.max_input_bytes = 8192;
  o.max_depth = 16;
  o.max_number_digits = 64;
  o.max_exponent = 64;
  o.max_h = 4;
  o.max_n = 4;
  o.max_states = 12;
  o.max_actions = 4;
  o.max_state_actions = 48;
  o.max_transitions = 200;
  o.max_data_entries = 400;
  return o;
}

// Value iteration needs about log(eps) / log(gamma) sweeps: near 1 that is
// the run time class a timeout bounds, so the harness stays below it.
const Rational max_gamma(99, 100);

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "fuzz_pipeline: " << what << "\n";
  std::abort();
}

void check_one_line(const std::string& line) {
  if (line.find_first_of("\n\r") != std::string::npos) fail("a message of several lines: " + line);
  if (line.size() > 4000) fail("a message of " + std::to_string(line.size()) + " characters");
}

bool finite(double x) { return std::isfinite(x); }
bool finite(const Mpfr& x) { return boost::multiprecision::isfinite(x); }
bool finite(const Rational&) { return true; }

template <class S>
void check_finite(const S& x, const std::string& what) {
  if (!finite(x)) fail(what + " is not finite");
}

// What the report prints of the panel and of V*: finite in every mode.
template <class S>
void check_result(const Analysis<S>& a) {
  for (const auto& v : a.optimal.V) check_finite(v, "V*");
  for (const auto& row : a.theorems) {
    for (const auto& h : row.hypotheses) {
      if (h.constant) check_finite(*h.constant, row.label + " hypothesis " + h.name);
      check_finite(h.error, row.label + " hypothesis error " + h.name);
    }
    for (const auto& c : row.checks) {
      check_finite(c.bound, row.label + " bound");
      check_finite(c.actual.lo, row.label + " actual");
      check_finite(c.actual.hi, row.label + " actual");
      check_finite(c.margin, row.label + " margin");
      check_finite(c.bound_error, row.label + " bound error");
      check_finite(c.actual_error, row.label + " actual error");
    }
    check_one_line(row.label + (row.not_evaluated ? *row.not_evaluated : std::string()));
  }
  for (const auto& [quantity, why] : a.not_evaluated) check_one_line(quantity + ": " + why);
}

template <class S>
void analyse(const Instance<S>& instance, const Instance<Rational>* exact) {
  // olc_check's own analysis (cli/check_report.hpp): the states the data
  // reaches, then the exact re-check of undecided rows.
  CheckSettings settings;
  settings.max_chunks = 5000;
  check_result(check_analysis(instance, settings, exact).analysis);
}

void run(const std::string& text) {
  const ReadOptions limits = tight_limits();
  const int scalar = static_cast<int>(text.size() % 3);
  ReadOptions loose = limits;
  if (scalar != 0) loose.sum_tolerance = Rational(1, 1000000000);
  const Instance<Rational> exact = read_instance_string(text, loose);
  if (exact.mdp.gamma > max_gamma) return;
  if (scalar == 0) return analyse(exact, nullptr);
  // As olc_check: the re-check needs the sums exactly 1.
  std::optional<Instance<Rational>> strict;
  try {
    strict = read_instance_string(text, limits);
  } catch (const InputError&) {
  }
  const Instance<Rational>* recheck = strict ? &*strict : nullptr;
  if (scalar == 1) {
    Mpfr::default_precision(50);
    return analyse(convert_instance<Mpfr>(exact), recheck);
  }
  require_double(exact);
  analyse(convert_instance<double>(exact), recheck);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    run(text);
  } catch (const InputError& e) {
    check_one_line(e.path + ": " + e.what());
  } catch (const ChunkLimitError& e) {
    check_one_line(e.what());
  } catch (const std::runtime_error& e) {
    // The solvers' iteration caps (olc_check: one line, exit 2).
    if (!std::strstr(e.what(), "did not converge")) fail(std::string("an unexpected exception: ") + e.what());
    check_one_line(e.what());
  }
  // Anything else (std::logic_error, std::out_of_range, a GMP division by
  // zero, ...) escapes: libFuzzer reports the uncaught exception as a crash.
  return 0;
}
