// olc_check: the analysis of one MDP and its data (issue: the first olc_check).
#include "mdp/json_io.hpp"
#include "mdp/validate.hpp"
#include "properties/olc.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

namespace {

using namespace olc;
using json = nlohmann::ordered_json;

struct Options {
  std::string file;
  std::string scalar = "exact";
  int digits = 50;
  std::uint64_t max_chunks = 1000000;
  bool json_output = false;
  bool strong = true;
};

// Exact values as "p/q" strings, MPFR as digit strings, doubles as numbers.
json value(const Rational& x) { return to_text(x); }
json value(const Mpfr& x) { return to_text(x); }
json value(double x) { return x; }

template <class S> std::string show(const S& x) {
  if constexpr (is_exact<S>()) {
    std::string exact = to_text(x);
    return exact.find('/') == std::string::npos ? exact : exact + " (" + to_text(to_double(x)) + ")";
  } else {
    return to_text(x);
  }
}

std::string chunk_text(const Mdp<Rational>& names, const std::vector<int>& chunk) {
  std::string out = "(";
  for (std::size_t i = 0; i < chunk.size(); ++i)
    out += (i ? ", " : "") + names.action_names[static_cast<std::size_t>(chunk[i])];
  return out + ")";
}

template <class S> int analyse(const Instance<Rational>& exact_instance, const Options& options) {
  Instance<S> instance = convert_instance<S>(exact_instance);
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  // Everything is computed before anything is printed: a bad input found
  // late still prints nothing but the error.
  check_support_closed(mdp, instance.data, h);
  OlcOptions olc_options{options.strong, options.max_chunks};
  std::uint64_t chunks = options.strong ? check_chunk_limit(mdp, instance.data, h, options.max_chunks) : 0;
  auto olc = open_loop_consistency(mdp, instance.data, h, olc_options);
  auto support = support_states(instance.data);
  std::size_t transitions = 0;
  for (const auto& row : mdp.transitions) transitions += row.size();
  auto name = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto chunk_names = [&](const std::vector<int>& c) {
    json out = json::array();
    for (int a : c) out.push_back(mdp.action_names[static_cast<std::size_t>(a)]);
    return out;
  };

  if (options.json_output) {
    json out;
    out["format"] = "olc-report/1";
    out["scalar"] = options.scalar;
    out["gamma"] = value(mdp.gamma);
    out["h"] = h;
    out["n"] = instance.n;
    out["num_states"] = mdp.num_states();
    out["num_actions"] = mdp.num_actions();
    out["num_transitions"] = transitions;
    json sup = json::array();
    for (int s : support) sup.push_back(name(s));
    out["support"] = sup;
    if (options.strong) out["supported_chunks"] = chunks;
    out["weak_eps"] = value(olc.weak_eps);
    out["weak_witness"] = {{"state", name(olc.weak_state)}, {"h_prime", olc.per_state.at(olc.weak_state).weak_step}};
    if (options.strong) {
      const auto& w = olc.per_state.at(olc.strong_state);
      out["strong_eps"] = value(olc.strong_eps);
      out["strong_witness"] = {{"state", name(olc.strong_state)}, {"h_prime", w.strong_step}};
      if (!w.strong_chunk.empty()) out["strong_witness"]["chunk"] = chunk_names(w.strong_chunk);
    } else {
      out["strong_eps"] = nullptr;
    }
    json per_state = json::object();
    for (const auto& [s, at] : olc.per_state) {
      json entry;
      entry["weak_eps"] = value(at.weak_eps);
      entry["weak_h_prime"] = at.weak_step;
      if (options.strong) {
        entry["strong_eps"] = value(at.strong_eps);
        entry["strong_h_prime"] = at.strong_step;
        if (!at.strong_chunk.empty()) entry["strong_chunk"] = chunk_names(at.strong_chunk);
      } else {
        entry["strong_eps"] = nullptr;
      }
      per_state[name(s)] = entry;
    }
    out["per_state"] = per_state;
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::ostringstream text;
  text << "olc_check " << options.file << "\n";
  text << "  scalar: " << options.scalar
       << (options.scalar == "mpfr" ? " (" + std::to_string(options.digits) + " digits)" : std::string()) << "\n";
  text << "  MDP: " << mdp.num_states() << " states, " << mdp.num_actions() << " actions, " << transitions
       << " transitions, gamma = " << show(mdp.gamma) << "\n";
  text << "  chunk length h = " << h << ", n-step length n = " << instance.n << "\n";
  text << "  data: " << instance.data.components.size() << " component(s); supp(P_D(s_t)) = {";
  for (std::size_t i = 0; i < support.size(); ++i) text << (i ? ", " : "") << name(support[i]);
  text << "}\n";
  if (options.strong) text << "  supported (s_t, chunk) pairs: " << chunks << "\n";
  text << "\nOpen-loop consistency (def:olc)\n";
  text << "  weak   eps_h = " << show(olc.weak_eps) << "   attained at s_t = " << name(olc.weak_state)
       << ", h' = " << olc.per_state.at(olc.weak_state).weak_step << "\n";
  if (options.strong) {
    const auto& w = olc.per_state.at(olc.strong_state);
    text << "  strong eps_h = " << show(olc.strong_eps) << "   attained at s_t = " << name(olc.strong_state)
         << ", h' = " << w.strong_step;
    if (!w.strong_chunk.empty()) text << ", chunk " << chunk_text(exact_instance.mdp, w.strong_chunk);
    text << "\n";
  } else {
    text << "  strong eps_h: not computed (--no-strong)\n";
  }
  text << "\n  per start state:\n";
  for (const auto& [s, at] : olc.per_state) {
    text << "    " << name(s) << ": weak " << show(at.weak_eps);
    if (options.strong) text << ", strong " << show(at.strong_eps);
    text << "\n";
  }
  std::cout << text.str();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"olc_check: exact open-loop consistency analysis of a tabular MDP and its offline data "
               "(the theory of \"Decoupled Q-Chunking\").\nExit codes: 0 success, 2 bad input or a limit exceeded."};
  Options options;
  app.add_option("file", options.file, "instance in the olc-mdp/1 JSON format (docs/input-format.md)")->required();
  app.add_option("--scalar", options.scalar,
                 "arithmetic: exact (rationals on GMP; decimals in the input are read exactly), mpfr "
                 "(MPFR floats of --digits decimal digits) or double")
      ->check(CLI::IsMember({"exact", "mpfr", "double"}))
      ->capture_default_str();
  app.add_option("--digits", options.digits, "decimal digits of precision for --scalar mpfr (at least 50)")
      ->check(CLI::Range(50, 100000))
      ->capture_default_str();
  app.add_option("--max-chunks", options.max_chunks,
                 "most supported (s_t, chunk) pairs to enumerate (strong OLC); past it olc_check stops and says "
                 "how many it would need")
      ->capture_default_str();
  app.add_flag("--no-strong", [&](std::int64_t) { options.strong = false; },
               "skip everything that enumerates chunks (strong OLC)");
  app.add_flag("--json", options.json_output, "print one JSON object instead of the readable report");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    ReadOptions read_options;
    if (options.scalar != "exact") read_options.sum_tolerance = Rational(1, 1000000000);
    auto instance = read_instance_file(options.file, read_options);
    if (options.scalar == "exact") return analyse<Rational>(instance, options);
    if (options.scalar == "mpfr") {
      // digits -> bits, as mpfr_float::default_precision takes decimal digits.
      Mpfr::default_precision(static_cast<unsigned>(options.digits));
      return analyse<Mpfr>(instance, options);
    }
    return analyse<double>(instance, options);
  } catch (const InputError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.path << ": " << e.what() << "\n";
    return 2;
  } catch (const ChunkLimitError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what() << "\n";
    return 2;
  }
}
