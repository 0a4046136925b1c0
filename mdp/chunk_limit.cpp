// The bodies of mdp/chunk_limit.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/chunk_limit.hpp"

#include <limits>
#include <string>

#include "mdp/distributions.hpp"
#include "mdp/run_control.hpp"

namespace olc {

std::uint64_t require_chunk_limit(const std::vector<std::string>& state_names, const std::vector<int>& support,
                                  const std::vector<std::uint64_t>& counts, std::uint64_t max_chunks) {
  std::uint64_t total = 0, largest = 0;
  int largest_state = -1;
  const std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();
  for (std::size_t i = 0; i < support.size(); ++i) {
    const std::uint64_t n = counts[i];
    total = n > saturated - total ? saturated : total + n;
    if (n > largest) largest = n, largest_state = support[i];
  }
  if (total > max_chunks) {
    auto count = [&](std::uint64_t n) { return n == saturated ? std::string("more than 1.8e19") : std::to_string(n); };
    throw ChunkLimitError("the data supports " + count(total) + " (s_t, chunk) pairs (the most, " + count(largest) +
                              ", at state " + quoted_name(state_names[static_cast<std::size_t>(largest_state)]) +
                              "), more than the limit of " + std::to_string(max_chunks),
                          total);
  }
  return total;
}

template <class S>
std::uint64_t check_chunk_limit(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, std::uint64_t max_chunks) {
  const auto support = support_states(data);
  std::vector<std::uint64_t> counts;
  for (int s : support) {
    run_control().check();
    counts.push_back(count_supported_chunks(mdp, data, s, h));
  }
  return require_chunk_limit(mdp.state_names, support, counts, max_chunks);
}

std::string chunk_limit_advice(const ChunkLimitError& e, const std::string& option) {
  if (option.empty()) return "; lower h";
  if (!e.needed) return "; raise " + option + " or lower h";
  if (*e.needed > max_chunks_flag) return "; lower h (no " + option + " reaches it)";
  return "; raise it with " + option + " " + std::to_string(*e.needed);
}

OLC_FOR_EACH_SCALAR(OLC_CHUNK_LIMIT_INSTANTIATIONS, )

}  // namespace olc
