// The limit on the number of supported (s_t, chunk) pairs, checked before any
// stage enumerates chunks (docs/input-format.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "mdp/limits.hpp"

namespace olc {

// How a user of a tool raises the limit `e` reached: "; raise it with
// OPTION N", "; lower h (no OPTION reaches it)", or "; lower h" when the
// tool has no such option (`option` empty). Appended to e.what() where the
// error is printed, since the option is the tool's.
std::string chunk_limit_advice(const ChunkLimitError& e, const std::string& option);

// Total supported (s_t, chunk) pairs; throws ChunkLimitError past the limit.
template <class S>
std::uint64_t check_chunk_limit(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, std::uint64_t max_chunks);

// The same from counts already made: counts[i] = |supp(P_D(a_{t:t+h} | s_t = support[i]))|.
std::uint64_t require_chunk_limit(const std::vector<std::string>& state_names, const std::vector<int>& support,
                                  const std::vector<std::uint64_t>& counts, std::uint64_t max_chunks);

// Compiled once per scalar in mdp/chunk_limit.cpp.
#define OLC_CHUNK_LIMIT_INSTANTIATIONS(PREFIX, S)                                                               \
  PREFIX template std::uint64_t check_chunk_limit<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, \
                                                     std::uint64_t max_chunks);
OLC_FOR_EACH_SCALAR(OLC_CHUNK_LIMIT_INSTANTIATIONS, extern)

}  // namespace olc
