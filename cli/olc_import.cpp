// olc_import: converts a Gymnasium transition table, pymdptoolbox arrays or
// PRISM explicit files into an olc-mdp/1 instance (docs/importers.md), and
// writes an instance's MDP as PRISM explicit files.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "mdp/distributions.hpp"
#include "mdp/import_behaviour.hpp"
#include "mdp/import_instance.hpp"
#include "mdp/import_prism.hpp"
#include "mdp/json_io.hpp"
#include "mdp/text.hpp"
#include "properties/admissible.hpp"

namespace {

using namespace olc;

constexpr int exit_bad_input = 2, exit_write_failed = 1;

struct Options {
  std::string format;
  std::vector<std::string> files;
  std::string output = "-";
  std::string gamma;
  int h = 1, n = 0;
  std::string behaviour, episodes, export_prism, snap = "1e-12";
  std::vector<std::string> init, rewards;
  bool check = true;
};

int run(const Options& o) {
  Instance<Rational> instance;
  if (o.format == "olc") {
    if (!o.gamma.empty() || !o.behaviour.empty() || !o.episodes.empty() || !o.init.empty() || !o.rewards.empty())
      throw InputError("olc",
                       "an olc-mdp/1 instance is taken as it is: --gamma, --behaviour, --episodes, --init and "
                       "--rewards do not apply");
    if (o.files.size() != 1) throw InputError("olc", "takes one olc-mdp/1 file");
    try {
      instance = read_instance_string(read_text_file(o.files[0]));
    } catch (const InputError& e) {
      throw InputError(display_name(o.files[0]) + (e.path == "$" ? "" : ": " + e.path), e.what());
    }
  } else {
    ImportRequest request;
    request.format = o.format;
    request.files = o.files;
    request.gamma = o.gamma;
    request.snap = o.snap;
    request.h = o.h;
    request.n = o.n;
    request.behaviour = o.behaviour;
    request.episodes = o.episodes;
    request.init = o.init;
    request.rewards = o.rewards;
    instance = import_instance(request);
  }
  if (o.check) check_imported(instance);
  if (!o.export_prism.empty()) {
    std::vector<int> initial;
    for (const auto& [s, p] : start_distribution(instance.data)) initial.push_back(s);
    PrismText text;
    try {
      text = write_prism(instance.mdp, initial);
    } catch (const std::invalid_argument& e) {
      throw InputError("--export-prism", e.what());
    }
    for (const auto& path : write_prism_files(text, o.export_prism)) std::cerr << "olc_import: wrote " << path << "\n";
  }
  if (o.export_prism.empty() || o.output != "-") {
    auto j = nlohmann::ordered_json::parse(write_instance_json(instance));
    nlohmann::ordered_json out;
    out["format"] = j["format"];
    std::string sources;
    for (const auto& f : o.files) sources += (sources.empty() ? "" : ", ") + display_name(f);
    out["description"] = "imported by olc_import (" + o.format + ") from " + sources;
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "format") out[it.key()] = it.value();
    std::string text = out.dump(2) + "\n";
    if (o.output == "-") {
      std::cout << text;
    } else {
      std::ofstream file(o.output, std::ios::binary);
      file << text;
      if (!file) throw std::runtime_error("cannot write '" + o.output + "'");
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "olc_import: converts a model into the olc-mdp/1 input of olc_check (docs/importers.md).\n"
      "  olc_import gymnasium P.json --gamma 0.99 --h 2 -o frozenlake.json\n"
      "  olc_import mdptoolbox model.json --gamma 0.9     (or P0.csv P1.csv ... --rewards R.csv)\n"
      "  olc_import prism model.tra model.lab model.srew model.trew --gamma 0.9\n"
      "  olc_import olc instance.json --export-prism out/model\n"
      "Probabilities printed as floats become exact fractions: each decimal is replaced by the simplest fraction "
      "within --snap of it when that makes its distribution sum to exactly 1; otherwise a sum within 1e-9 of 1 is "
      "renormalised exactly. Without --behaviour or --episodes the data is the uniform policy over available "
      "actions, started at every state it reaches from the initial states.\n"
      "Exit codes: 0 success; 2 bad input or options (one line on stderr naming the file and line or field); 1 an "
      "output file cannot be written."};
  Options o;
  app.add_option("format", o.format, "input format: gymnasium, mdptoolbox, prism, or olc (an olc-mdp/1 file)")
      ->required()
      ->check(CLI::IsMember({"gymnasium", "mdptoolbox", "prism", "olc"}));
  app.add_option("files", o.files,
                 "input files ('-' for standard input): gymnasium one JSON of env.P; mdptoolbox one JSON "
                 "{\"P\", \"R\"} or one CSV per action matrix P[a]; prism the .tra and any of .sta, .lab, .srew, "
                 ".trew")
      ->required();
  app.add_option("-o,--output", o.output, "where to write the olc-mdp/1 JSON ('-': standard output)")
      ->capture_default_str();
  app.add_option("--gamma", o.gamma,
                 "discount in [0, 1), read exactly (0.9 is 9/10, or write 9/10); required "
                 "except for olc");
  app.add_option("--h", o.h, "critic chunk length h")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--n", o.n, "n-step backup length n (default: h)")->check(CLI::Range(1, 1000000));
  auto* behaviour = app.add_option("--behaviour", o.behaviour,
                                   "behaviour policy table as JSON, {state: {action: p}} or pi[S][A]; started at "
                                   "every state it reaches from the initial states");
  auto* episodes = app.add_option("--episodes", o.episodes,
                                  "recorded episodes as JSON, [{\"states\": [...], \"actions\": [...], \"weight\": "
                                  "w}] or lists of step tuples [state, action, reward, next_state, ...]");
  behaviour->excludes(episodes);
  app.add_option("--init", o.init,
                 "initial states, names or indices, comma-separated (default: PRISM's init label, else every state)")
      ->delimiter(',');
  app.add_option("--rewards", o.rewards,
                 "mdptoolbox CSV rewards: one file R[S][A] (S rows of A numbers) or R[S] (one column), or one S x S "
                 "file per action R[a] (repeat the option, in action order)");
  app.add_option("--snap", o.snap,
                 "largest change that may make a printed probability exact (the simplest fraction within it); 0 "
                 "reads decimals exactly as written")
      ->capture_default_str();
  app.add_option("--export-prism", o.export_prism,
                 "also write the instance's MDP as PRISM explicit files PREFIX.tra, .lab (init: the data's start "
                 "states), .trew and .sta where needed; the JSON is then written only with -o FILE");
  app.add_flag(
      "--no-check", [&](std::int64_t) { o.check = false; },
      "skip the checks olc_check makes on the data before analysing (closed support of D and D*, blind "
      "execution of the chunks)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);                                 // --help, --version
    std::cerr << "olc_import: " << shortened(e.what(), 2000) << " (see --help)\n";  // one line, like every error
    return exit_bad_input;
  }
  try {
    return run(o);
  } catch (const InputError& e) {
    std::cerr << "olc_import: " << e.path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {  // a file that cannot be written
    std::cerr << "olc_import: " << e.what() << "\n";
    return exit_write_failed;
  }
}
