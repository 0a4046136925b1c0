// PRISM explicit files for an MDP, as written by `prism -exportmodel` (and
// Storm's explicit dialect: a first line "mdp" and an MRMC labelling): .tra
// with choices, optional .sta, .lab, .srew, .trew. Mapping in docs/importers.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mdp/import_common.hpp"
#include "mdp/import_mdptoolbox.hpp"

namespace olc {

struct PrismFiles {
  NamedText tra;  // required
  std::optional<NamedText> sta{}, lab{}, srew{}, trew{};
};

ImportedModel import_prism(const PrismFiles& files, const Rational& gamma, const NumberRules& rules = {});

// The MDP as PRISM explicit text: every available action a choice labelled
// by its name, r(s, a) as a transition reward on each successor, `initial`
// as the "init" label. `sta` is empty when the states are named 0..N-1 in
// order, `trew` when every reward is 0. Throws std::invalid_argument for
// names the format cannot carry (whitespace; for states also ( ) :).
struct PrismText {
  std::string tra, lab, sta, trew;
};
PrismText write_prism(const Mdp<Rational>& mdp, const std::vector<int>& initial);

// Writes PREFIX.tra, PREFIX.lab and, when not empty, PREFIX.sta and
// PREFIX.trew; returns the paths written. Throws std::runtime_error when a
// file cannot be written.
std::vector<std::string> write_prism_files(const PrismText& text, const std::string& prefix);

}  // namespace olc
