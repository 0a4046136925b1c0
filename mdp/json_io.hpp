// Reading an instance from the olc-mdp/1 JSON format (docs/input-format.md).
#pragma once

#include <istream>
#include <nlohmann/json.hpp>
#include <string>

#include "mdp/data.hpp"

namespace olc {

// Parses JSON keeping every non-integer number as its source text (a string),
// so that 0.1 means exactly 1/10; duplicate keys are errors. Throws
// InputError("$", "malformed JSON at line L, column C: ...").
nlohmann::json parse_exact_json(const std::string& text);

struct ReadOptions {
  // Probabilities must sum to 1 exactly in exact mode; the floating modes
  // accept |sum - 1| <= this (inputs written with a few printed digits).
  Rational sum_tolerance{0};
};

// Parses and validates everything that needs only the text and T: names,
// numbers, distributions, availability, segment steps possible under T.
// Throws InputError (JSON path + message) on any bad input.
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
