// The tests use the product's generator (mdp/random_instances.hpp).
#pragma once

#include "mdp/random_instances.hpp"

namespace olc::test {
using random::random_distribution;
using random::random_instance;
using random::RandomInstanceOptions;
using random::range;
}  // namespace olc::test
