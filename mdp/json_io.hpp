// Reading an instance from the olc-mdp/1 JSON format (docs/input-format.md).
#pragma once

#include <cstdint>
#include <istream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mdp/data.hpp"

namespace olc {

struct ReadOptions {
  // Probabilities must sum to 1 exactly in exact mode; the floating modes
  // accept |sum - 1| <= this (inputs written with a few printed digits).
  Rational sum_tolerance{0};

  // Limits, each checked before the work or memory it bounds; a message
  // past one names its option (the olc_check flag of the same name).
  std::uint64_t max_input_bytes = 64u << 20;  // --max-input-bytes: the file or stream
  int max_depth = 64;                         // --max-depth: nesting of arrays and objects
  std::uint64_t max_number_digits = 1000;     // --max-number-digits: of each integer in a number (p, q of "p/q")
  std::uint64_t max_exponent = 1000;          // --max-exponent: |e| in "1.5e-3"
  std::uint64_t max_h = 10000;                // --max-h: the chunk length h
  std::uint64_t max_n = 10000;                // --max-n: the n-step length n
  std::uint64_t max_states = 1000000;         // --max-states
  std::uint64_t max_actions = 100000;         // --max-actions
  // --max-state-actions: states x actions as declared; T and r are dense in it.
  std::uint64_t max_state_actions = 4000000;
  std::uint64_t max_transitions = 10000000;  // --max-transitions: next-state entries in "transitions"
  // --max-data-entries: states x (policy steps + open-loop components), plus
  // the states and actions of every segment (episodes after their windows).
  std::uint64_t max_data_entries = 10000000;
};

// Parses JSON keeping every non-integer number as its source text (a string),
// so that 0.1 means exactly 1/10; duplicate keys are errors; the input size
// and nesting limits of `options` apply. Throws InputError("$", "malformed
// JSON at line L, column C: ...").
nlohmann::json parse_exact_json(const std::string& text, const ReadOptions& options = {});

// The written text of a number in a parse_exact_json DOM (an integer, or a
// literal with a fraction or an exponent, kept as its source text), or of a
// string such as "1/3"; nullopt for anything else.
std::optional<std::string> written_number_text(const nlohmann::json& j);

// Parses and validates everything that needs only the text and T: names,
// numbers, distributions, availability, segment steps possible under T.
// Throws InputError (JSON path + message, one line) on any bad input or a
// limit of ReadOptions exceeded, IoError (an InputError) when the file
// cannot be read. std::bad_alloc passes through.
Instance<Rational> read_instance(std::istream& in, const ReadOptions& options = {});
Instance<Rational> read_instance_file(const std::string& path, const ReadOptions& options = {});
Instance<Rational> read_instance_string(const std::string& text, const ReadOptions& options = {});

}  // namespace olc

namespace olc {

// The instance in the olc-mdp/1 format, exact numbers as "p/q" strings (so
// constructions can be bundled under examples/ and read back unchanged).
// Throws std::invalid_argument for data the format cannot hold (explicit
// segments mixed with other components).
std::string write_instance_json(const Instance<Rational>& instance);

}  // namespace olc
