// One imported instance from the command-line description of its source
// (docs/importers.md): the format, its files and the importers' options.
// olc_import writes it as olc-mdp/1; olc_check --from analyses it directly.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdp/data.hpp"

namespace olc {

struct ImportRequest {
  std::string format;              // gymnasium, mdptoolbox or prism
  std::vector<std::string> files;  // '-' is standard input
  std::string gamma;               // required: the formats carry no discount
  std::string snap = "1e-12";
  int h = 1, n = 0;  // n = 0: n = h
  std::string behaviour, episodes;
  std::vector<std::string> init, rewards;
};

// The imported MDP with its data (the uniform behaviour, a policy table or
// episodes). Throws InputError naming the file and line, or the option.
Instance<Rational> import_instance(const ImportRequest& request);
// The same with some files already in memory: `texts` maps a name in
// request.files, request.behaviour or request.episodes to its contents (the
// Python module's arrays); a model given so is JSON.
Instance<Rational> import_instance(const ImportRequest& request, const std::map<std::string, std::string>& texts);

}  // namespace olc
