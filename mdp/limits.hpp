// The limits and resources of one run, in one place: a tool fills them once
// from its options and passes them down; every default is said here only.
#pragma once

#include <cstdint>
#include <limits>

namespace olc {

struct Limits {
  // Supported (s_t, chunk) pairs over all start states (--max-chunks).
  std::uint64_t max_chunks = 1000000;
  // The chunk searches (V_ac, V+_ac, V*_ac) visit at most this many
  // prefix-tree nodes per allowed chunk.
  std::uint64_t prefixes_per_chunk = 50;
  // V+_ac evaluations, one per tied chunk, over the whole instance.
  int max_tie_breaks = 64;
  // A floating-mode verdict left undecided is re-checked in exact arithmetic
  // when the instance has at most this many states and supported chunks.
  int exact_recheck_max_states = 200;
  std::uint64_t exact_recheck_max_chunks = 20000;

  // max_chunks * prefixes_per_chunk, saturating (never wraps).
  constexpr std::uint64_t max_prefix_nodes() const {
    const std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
    if (prefixes_per_chunk != 0 && max_chunks > most / prefixes_per_chunk) return most;
    return max_chunks * prefixes_per_chunk;
  }
};

// The accuracy double value iteration certifies before it stops, relative to
// the value scale max|r| / (1 - gamma) (solvers/semi_mdp.hpp); its error
// bound is then checked a posteriori (docs/verdicts.md).
inline constexpr double value_iteration_target = 1e-11;

// The largest --max-chunks the tools accept (past it, lower h instead).
constexpr std::uint64_t max_chunks_flag = std::uint64_t{1} << 62;

// Memory one exact or MPFR linear solve may hold (the elimination of one
// strongly connected component, solvers/semi_mdp.cpp), in bytes: past it the
// solve stops with LinearSolveLimitError. Set once by a tool
// (--max-solve-memory) before any work starts.
inline constexpr std::uint64_t default_linear_solve_memory = std::uint64_t{2} << 30;
void set_linear_solve_memory(std::uint64_t bytes);
std::uint64_t linear_solve_memory();

// Resident memory the whole process may use, in bytes (olc_check
// --max-memory): run_control() checks it at its ticks and stops the stage
// with MemoryLimitError past it. The default leaves room, under 4 GB, for
// what is allocated between two checks.
inline constexpr std::uint64_t default_process_memory = std::uint64_t{3584} << 20;
// The process's resident set now (Linux /proc/self/statm), in bytes; 0 when
// it cannot be read.
std::uint64_t resident_memory_bytes();

// Worker threads of parallel_map (mdp/parallel.hpp): 0 means the machine's
// cores. Set once by a tool (--threads) before any work starts.
void set_worker_threads(unsigned threads);
unsigned worker_threads();

}  // namespace olc
