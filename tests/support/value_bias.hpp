// Helpers for the value-bias and lottery suites (thm:bcvbias,
// corollary:vb, thm:lottery, thm:ddyn-con, prop:comparetight): hypotheses
// computed on an instance, and the bookkeeping of bound-versus-actual runs.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "mdp/distributions.hpp"
#include "mdp/json_io.hpp"

namespace olc::test {

template <class S>
bool rewards_in_unit_interval(const Mdp<S>& mdp) {
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (mdp.available(s, a) && (mdp.reward(s, a) < S(0) || mdp.reward(s, a) > S(1))) return false;
  return true;
}

// "D is collected by an optimal policy": every action the data plays at a
// state it reaches, at any step k < length of a segment, is one of V*'s
// greedy actions there. Empty string when it holds, else the first offence.
template <class S>
std::string optimality_violation(const Mdp<S>& mdp, const DataDistribution<S>& data, int length,
                                 const std::vector<std::vector<int>>& greedy) {
  for (int s : support_states(data)) {
    auto m = data_marginals(mdp, data, s, length);
    for (int k = 0; k < length; ++k)
      for (const auto& [xa, p] : m.state_action[static_cast<std::size_t>(k)]) {
        if (p == S(0)) continue;
        const auto& g = greedy[static_cast<std::size_t>(xa.first)];
        if (std::find(g.begin(), g.end(), xa.second) == g.end())
          return "from " + mdp.state_names[static_cast<std::size_t>(s)] + " at step " + std::to_string(k) + ": " +
                 mdp.action_names[static_cast<std::size_t>(xa.second)] + " at " +
                 mdp.state_names[static_cast<std::size_t>(xa.first)] + " is not optimal";
      }
  }
  return "";
}

template <class S>
std::set<std::vector<int>> supported_chunks(const Mdp<S>& mdp, const DataDistribution<S>& data, int s, int h) {
  std::set<std::vector<int>> out;
  for_each_supported_chunk(mdp, data, s, h, [&](const ChunkLeaf<S>& leaf) { out.insert(leaf.actions); });
  return out;
}

// supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h})).
template <class S>
bool chunk_support_contains(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataDistribution<S>& star,
                            int h) {
  auto starts = start_distribution(data);
  for (int s : support_states(star)) {
    if (!starts.count(s)) return false;
    auto big = supported_chunks(mdp, data, s, h);
    for (const auto& c : supported_chunks(mdp, star, s, h))
      if (!big.count(c)) return false;
  }
  return true;
}

template <class S>
std::set<std::pair<int, int>> supported_pairs(const Mdp<S>& mdp, const DataDistribution<S>& data) {
  std::set<std::pair<int, int>> out;
  for (int s : support_states(data)) {
    auto m = data_marginals(mdp, data, s, 1);
    for (const auto& [xa, p] : m.state_action[0])
      if (p != S(0)) out.insert(xa);
  }
  return out;
}

// supp(P_D(s_t, a_t)) contains supp(P_D*(s_t, a_t)).
template <class S>
bool pair_support_contains(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataDistribution<S>& star) {
  auto big = supported_pairs(mdp, data);
  for (const auto& p : supported_pairs(mdp, star))
    if (!big.count(p)) return false;
  return true;
}

// examples/<name>.json must be write_instance_json(instance) (so the bundled
// example cannot drift from its construction). With OLC_WRITE_EXAMPLES set in
// the environment the file is (re)written instead. Returns the file's text.
inline std::string check_bundled_example(const std::string& name, const Instance<Rational>& instance) {
  const std::string path = std::string(OLC_SOURCE_DIR) + "/examples/" + name + ".json";
  const std::string expected = write_instance_json(instance);
  if (std::getenv("OLC_WRITE_EXAMPLES")) {
    std::ofstream(path) << expected;
    return expected;
  }
  std::ifstream in(path);
  EXPECT_TRUE(in) << path << " is missing (run with OLC_WRITE_EXAMPLES=1 to write it)";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected) << path << " differs from its construction";
  return text.str();
}

// Bookkeeping for a bound checked on many instances: how many were in scope
// and the largest actual/bound ratio (with the instance that attained it).
struct RatioRecord {
  std::string name;
  int seen = 0, in_scope = 0;
  double max_ratio = 0;
  std::string argmax{};  // defaulted, so RatioRecord{"name"} initializes every member
  void add(double ratio, const std::string& where) {
    if (ratio > max_ratio || argmax.empty()) max_ratio = std::max(max_ratio, ratio), argmax = where;
  }
  void report() const {
    std::ostringstream line;
    line << name << ": " << in_scope << " of " << seen << " instances in scope, largest actual/bound " << max_ratio
         << " (" << argmax << ")";
    std::cout << "[ ratio    ] " << line.str() << std::endl;
    ::testing::Test::RecordProperty(name + "_in_scope", in_scope);
    ::testing::Test::RecordProperty(name + "_max_ratio", std::to_string(max_ratio));
  }
};

}  // namespace olc::test
