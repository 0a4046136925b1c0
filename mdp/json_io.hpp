// Reading an instance from the olc-mdp/1 JSON format (docs/input-format.md).
#pragma once

#include "mdp/data.hpp"

#include <istream>
#include <string>

namespace olc {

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
