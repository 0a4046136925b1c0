// D*, the data of an optimal policy (corollary:vb, thm:suboptact, thm:optvar):
// which distribution plays it, whether it really is collected by an optimal
// policy, and whether D covers it.
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <string>

#include "mdp/chunk_tree.hpp"
#include "properties/verdict.hpp"
#include "solvers/chunk_values.hpp"
#include "solvers/optimal.hpp"

namespace olc {

template <class S>
struct DataStar {
  DataDistribution<S> data;
  std::string source;  // "data_star", "optimal components" or "default"
};

// D's components flagged `optimal` with positive weight, renormalised: D* of
// thm:optvar and thm:ssf-bound, and D*'s default when no data_star is given.
template <class S>
DataDistribution<S> flagged_optimal_components(const DataDistribution<S>& data);

// data_star when given; else D's components flagged optimal; else the
// documented default: the optimal policy (lowest-index greedy action at each
// state) started from P_D(s_t).
template <class S>
DataStar<S> resolve_data_star(const Instance<S>& instance, const OptimalValues<S>& opt);

// "Collected by an optimal policy": every action the data plays, at every
// state where it plays it within a segment, attains V* there. In the floating
// modes an action is certainly optimal only where the candidates within
// rounding are indistinguishable (OptimalValues::greedy_certain), and
// certainly not optimal where it is outside them.
struct OptimalityCheck {
  Truth optimal = Truth::yes;
  std::string witness;  // the first offending (state, action), or the first one undecided
};

template <class S>
OptimalityCheck collected_optimally(const Mdp<S>& mdp, const DataDistribution<S>& data, int length,
                                    const OptimalValues<S>& opt);

// The certain failures of collected_optimally, as a witness (exact callers).
template <class S>
std::optional<std::string> not_optimal_witness(const Mdp<S>& mdp, const DataDistribution<S>& data, int length,
                                               const OptimalValues<S>& opt);

// supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h})) (thm:suboptact).
// Returns the first (s_t, chunk) of D* that D lacks, or nullopt. D's chunks
// are enumerated unless `data_chunks` lists them (chunked_fixed_point's
// ChunkedFixedPoint::chunks for the same D and h): one walk of D less.
template <class S>
std::optional<std::string> chunk_support_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                             const DataDistribution<S>& star, int h,
                                             const std::map<int, std::vector<ChunkEntry<S>>>* data_chunks = nullptr);

// supp(P_D*(s_t)) contains every s_{t+h} of D*'s own segments that is not
// terminal, the hypothesis corollary:vb and thm:suboptact need
// (reports/errata.md): the first state outside it, with the start it is
// reached from.
template <class S>
std::optional<std::string> star_closure_gap(const Mdp<S>& mdp, const DataDistribution<S>& star, int h);

// supp(P_D(s_t)) contains supp(P_D*(s_t)) (thm:compare).
template <class S>
std::optional<std::string> state_support_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                             const DataDistribution<S>& star);

// Starting from supp(P_D*(s_t)), the first state outside it that closed-loop
// execution of pi-bullet can step to (every tie; any available action where
// pi-bullet is undefined), and, with `data`, that an s_{t+h} of D's segments
// reaches; nullopt when there is none.
// - Without `data`: the scope of thm:suboptdqc as corrected
//   (reports/errata/thm_suboptdqc.md): execution stays in supp(P_D*(s_t)).
// - With `data`: the coverage the proof of thm:optvar uses without stating it
//   (reports/errata/thm_optvar.md).
template <class S>
std::optional<int> star_coverage_gap(const Mdp<S>& mdp, const DataDistribution<S>* data,
                                     const DataDistribution<S>& star, int h,
                                     const std::map<int, std::vector<int>>& bullet);

template <class S>
std::optional<int> star_coverage_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                     const DataDistribution<S>& star, int h,
                                     const std::map<int, std::vector<int>>& bullet);

// Compiled once per scalar in properties/data_star.cpp.
#define OLC_DATA_STAR_INSTANTIATIONS(PREFIX, S)                                                                       \
  PREFIX template DataDistribution<S> flagged_optimal_components<S>(const DataDistribution<S>& data);                 \
  PREFIX template DataStar<S> resolve_data_star<S>(const Instance<S>& instance, const OptimalValues<S>& opt);         \
  PREFIX template OptimalityCheck collected_optimally<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,          \
                                                         int length, const OptimalValues<S>& opt);                    \
  PREFIX template std::optional<std::string> not_optimal_witness<S>(                                                  \
      const Mdp<S>& mdp, const DataDistribution<S>& data, int length, const OptimalValues<S>& opt);                   \
  PREFIX template std::optional<std::string> chunk_support_gap<S>(                                                    \
      const Mdp<S>& mdp, const DataDistribution<S>& data, const DataDistribution<S>& star, int h,                     \
      const std::map<int, std::vector<ChunkEntry<S>>>* data_chunks);                                                  \
  PREFIX template std::optional<std::string> star_closure_gap<S>(const Mdp<S>& mdp, const DataDistribution<S>& star,  \
                                                                 int h);                                              \
  PREFIX template std::optional<std::string> state_support_gap<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, \
                                                                  const DataDistribution<S>& star);                   \
  PREFIX template std::optional<int> star_coverage_gap<S>(const Mdp<S>& mdp, const DataDistribution<S>* data,         \
                                                          const DataDistribution<S>& star, int h,                     \
                                                          const std::map<int, std::vector<int>>& bullet);             \
  PREFIX template std::optional<int> star_coverage_gap<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,         \
                                                          const DataDistribution<S>& star, int h,                     \
                                                          const std::map<int, std::vector<int>>& bullet);
OLC_FOR_EACH_SCALAR(OLC_DATA_STAR_INSTANTIATIONS, extern)

}  // namespace olc
