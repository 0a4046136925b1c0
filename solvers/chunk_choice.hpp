// Chunk-executed values where some states choose their chunk freely
// (docs/values.md): a semi-MDP in which each covered state keeps its policy's
// options (ties included) and every other state may execute any chunk of A^h
// blind (one chunk per state: deterministic stationary chunk policies, which
// attain the extremes over all chunk-level policies of a semi-MDP). Its max
// and min fixed points bound the true value over every completion. V*_ac is
// the case where every state is free.
//
// Policy iteration; the improvement at a free state searches the chunk prefix
// tree with branch and bound, never enumerating A^h: a prefix's value plus
// gamma^k times the (h-k)-step closed-loop optimum (max or min) with terminal
// V bounds every completion of the prefix, since blind completions are among
// the closed-loop ones.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mdp/mdp.hpp"
#include "mdp/validate.hpp"
#include "mdp/run_control.hpp"
#include "solvers/semi_mdp.hpp"

namespace olc {

// A chunk executed blind from `start`: reward sum_k gamma^k E[r(s_k, a_k)],
// discount gamma^len, law of s_{t+len}. nullopt if some reachable state lacks
// the action the chunk plays there.
template <class S>
std::optional<Option<S>> blind_rollout(const Mdp<S>& mdp, int start, const std::vector<int>& chunk);

template <class S>
struct ChunkChoiceSolution {
  std::vector<S> value;
  std::vector<int> option;                   // at covered states: the option attaining value
  std::vector<std::vector<int>> free_chunk;  // at free states: the chunk attaining value
  std::uint64_t nodes = 0;                   // prefix-tree nodes visited
  // Floating modes: the certified error of the last evaluation plus what the
  // improvement tolerance can leave unimproved, tolerance / (1 - gamma^h).
  S error_bound{0};
};

// fixed[s]: the options of covered state s; empty: s is free.
template <class S>
ChunkChoiceSolution<S> solve_chunk_choice(const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& fixed,
                                          bool maximize, std::uint64_t max_nodes, const char* what);

// Compiled once per scalar in solvers/chunk_choice.cpp.
#define OLC_CHUNK_CHOICE_INSTANTIATIONS(PREFIX, S)                                               \
  PREFIX template std::optional<Option<S>> blind_rollout<S>(const Mdp<S>& mdp, int start,        \
                                                            const std::vector<int>& chunk);      \
  PREFIX template ChunkChoiceSolution<S> solve_chunk_choice<S>(                                  \
      const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& fixed, bool maximize, \
      std::uint64_t max_nodes, const char* what);
OLC_FOR_EACH_SCALAR(OLC_CHUNK_CHOICE_INSTANTIATIONS, extern)

}  // namespace olc
