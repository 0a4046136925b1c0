// What every importer shares (docs/importers.md): the model it produces, the
// rule that turns printed floats into exact probabilities, and text input.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mdp/mdp.hpp"
#include "mdp/scalar.hpp"

namespace olc {

// An imported MDP before it has data: `initial` are the states the source
// names as initial (empty: it names none).
struct ImportedModel {
  Mdp<Rational> mdp;
  std::vector<int> initial;
};

struct NumberRules {
  // A probability written as a decimal is replaced by the simplest fraction
  // within `snap` of it when that makes its distribution sum to exactly 1
  // (0.3333333333333333 -> 1/3); 0 turns snapping off.
  Rational snap{1, 1000000000000};
  // Otherwise a distribution within this of 1 is renormalised exactly.
  Rational sum_tolerance{1, 1000000000};
};

// A number as written: its exact value and whether it was a decimal (with a
// point or an exponent), which is all that snapping may change.
struct WrittenNumber {
  Rational value;
  bool decimal = false;
};

// "3", "-2/7", "0.1", "1.5e-3" (read exactly by parse_rational); nullopt otherwise.
std::optional<WrittenNumber> parse_written_number(const std::string& text);

// The fraction with the smallest denominator in [x - eps, x + eps].
Rational simplest_within(const Rational& x, const Rational& eps);

// One distribution's probabilities (in source order, duplicates allowed) made
// exact by the rule above; throws InputError(where, ...) for a negative
// entry or a sum farther than the tolerance from 1.
std::vector<Rational> exact_distribution(const std::vector<WrittenNumber>& row, const NumberRules& rules,
                                         const std::string& where);

// The contents of a file; "-" is standard input. Throws InputError naming it.
std::string read_text_file(const std::string& path);
// How messages name a file ("-" is "<stdin>").
std::string display_name(const std::string& path);

// A line of a whitespace- (and, if asked, comma-) separated text file.
struct TextLine {
  int number = 0;  // 1-based
  std::vector<std::string> fields;
};
std::vector<TextLine> split_lines(const std::string& text, bool commas);

// "FILE: line N" and "FILE: line N, field K" for messages.
std::string at_line(const std::string& file, int line);
std::string at_field(const std::string& file, int line, std::size_t field);

// True when every available action at s returns to s with probability 1:
// the importers' terminal states, where the data plays the lowest action.
bool is_absorbing(const Mdp<Rational>& mdp, int s);

// Names in numeric order when all are whole numbers ("2" before "10"), else sorted.
std::vector<std::string> ordered_names(const std::set<std::string>& names);

// A state or action named by `key`: its name, else (when `key` is a whole
// number) its index; -1 when neither.
int find_by_name_or_index(const std::vector<std::string>& names, const std::string& key);

// A JSON key or value as the text that names a state or action: a string as
// it is, anything else (a number) as JSON writes it.
std::string key_text(const nlohmann::json& j);

}  // namespace olc
