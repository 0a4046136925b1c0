// The facts of one instance that the paper's results speak of, each computed
// once: values, the data's properties, D*, and the certified error bound of
// every quantity in the floating modes (docs/verdicts.md). The result modules
// (properties/results/) read their hypotheses, bounds and actual quantities
// from here; properties/analysis.hpp assembles the theorem panel.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdp/limits.hpp"
#include "mdp/run_control.hpp"
#include "mdp/validate.hpp"
#include "properties/bounds.hpp"
#include "properties/data_dynamics.hpp"
#include "properties/data_star.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "properties/open_loop_mix.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "properties/variability.hpp"
#include "properties/verdict.hpp"
#include "solvers/chunk_values.hpp"

namespace olc {

// The paper assumes r in [0, 1]. Other rewards are mapped by
// r' = (r - offset) / range; every value difference then scales by `range`,
// so each bound is evaluated on the rescaled constants and multiplied back.
template <class S>
struct RewardScale {
  S offset{0}, range{1};
  bool rescaled = false;
};

template <class S>
RewardScale<S> reward_scale(const Mdp<S>& mdp);

// Error bounds of the floating modes (docs/verdicts.md), all 0 in exact mode.
// A probability the kernel computes goes through at most L + 2 rounds of
// products and sums (L the segment length), each sum of at most `fan_in`
// terms, so its relative error is at most rho = u (L + 2)(fan_in + 3).
// A value inherits the error of its solver's options: those of the model as
// given (V*, the closed-loop values), those rolled out blind over the model
// (V*_ac, V+_ac: sums over the model's own fan-in and states only) and those
// built from the data's laws (rho), each a relative error r of the options'
// laws, rewards and discounts, so the value moves by at most
// r Vmax (1 + 2 / (1 - gamma)).
enum class ValueSource { model, rollout, data };

// The source of each value the analysis computes, by its report name: V* and
// the closed-loop values on the model's own options, V*_ac and V+_ac on blind
// roll-outs, the rest on the data's laws.
inline ValueSource value_source(std::string_view value) {
  if (value == "V*" || value == "V-bullet" || value == "V+_n") return ValueSource::model;
  if (value == "V*_ac" || value == "V+_ac") return ValueSource::rollout;
  if (value == "Vhat_ac" || value == "V_ac" || value == "V~_ac" || value == "Vhat+_ac" || value == "Vhat+_n")
    return ValueSource::data;
  throw std::logic_error("value_source: no value named " + std::string(value));
}

template <class S>
struct ErrorModel {
  S rho{0};                  // relative error of a computed probability of the data
  S probability{0};          // absolute error of a computed TV, mass or share (eps_h, alpha, beta, determinism)
  S value_input{0};          // error a data-built value inherits from its options: rho Vmax (1 + 2 / (1 - gamma))
  S value_input_rollout{0};  // the same for options rolled out blind over the model
  S value_input_model{0};    // the same for the model's own options: its measured input rounding
  S value_scale{0};          // max |V*| + max |r|: the size of value-type constants
  // A value computed by a solver with certified error `solver`.
  S value(const S& solver, ValueSource source = ValueSource::data) const {
    switch (source) {
      case ValueSource::model:
        return solver + value_input_model;
      case ValueSource::rollout:
        return solver + value_input_rollout;
      case ValueSource::data:
        break;
    }
    return solver + value_input;
  }
  // A value-type constant (theta_L, theta_G, delta_n, theta_h): a difference
  // of two expectations of values with error `v_error`, under computed laws.
  S value_constant(const S& v_error) const { return S(2) * v_error + S(4) * rho * value_scale; }
};

template <class S>
ErrorModel<S> error_model(const Instance<S>& instance, std::uint64_t supported_chunks);

struct AnalysisOptions {
  bool chunks = true;  // everything that enumerates chunks
  Limits limits;
  // How V_ac, V~_ac and V+_ac go on at uncovered states (docs/values.md).
  Completion uncovered = Completion::chunk;
};

template <class S>
struct ResultRow;

template <class S>
struct Analysis {
  const Instance<S>* instance = nullptr;
  RewardScale<S> scale;
  ErrorModel<S> errors;
  std::vector<int> support;
  std::uint64_t supported_chunks = 0;
  // The size of D's index: prefix nodes of its chunk walk and the entries of
  // their distributions (the work measure W; 0 without chunks).
  std::uint64_t index_nodes = 0, index_entries = 0;
  OlcResult<S> olc;
  OptimalValues<S> optimal;
  std::map<int, S> vhat_ac;
  S vhat_ac_error{0};  // certified solver error of Vhat_ac
  ExecutedValue<S> v_ac;
  DataDynamics<S> dynamics, dynamics_star;  // assumption:data for D and D*
  DataStar<S> data_star;
  OptimalityCheck data_star_optimal;
  std::optional<std::string> data_star_not_optimal;  // the certain failure of data_star_optimal
  std::optional<std::string> chunk_support_gap, state_support_gap;
  std::optional<std::string> star_closure_gap;  // D*'s segments leave supp(P_D*(s_t))
  OlcResult<S> olc_star;
  ExecutedValue<S> v_tilde_ac;  // D*'s cloned chunk policy
  DataDistribution<S> flagged;  // D's components flagged optimal (D* of thm:optvar)
  OptimalityCheck flagged_optimal;
  bool have_chunks = false;
  ChunkedFixedPoint<S> fixed_point;
  ExecutedValue<S> v_plus_ac, v_bullet;
  // Where pi+_ac ties at s: V+_ac(s) when s plays each tied chunk (the other
  // states still free among their ties), as [lo, hi]; at most
  // Limits::max_tie_breaks evaluations in all. Only the report shows them:
  // evaluate_tie_breaks fills them (analyse_instance calls it), compute_facts
  // leaves them empty.
  std::map<int, std::vector<std::pair<std::vector<int>, ValueRange<S>>>> v_plus_ac_by_tie;
  S v_plus_ac_by_tie_error{0};  // the largest certified solver error among them
  OptimalChunkValues<S> v_star_ac;
  NStepFixedPoint<S> nstep;
  ExecutedValue<S> v_plus_n;
  Determinism<S> determinism;
  Suboptimality<S> suboptimality;           // delta_n, delta~_n of D for n = instance.n
  LocalVariability<S> local_variability;    // theta_L (def:opt-var given s_t, a_t, per component)
  GlobalVariability<S> global_variability;  // theta_G (given s_t, a_{t:t+h}, the mixture)
  Shortcuts<S> shortcuts;                   // def:ss with gamma^h on V*(s_{t+h}) (reports/errata.md)
  OpenLoopMix<S> open_loop_mix;             // alpha of Open-loop Data Mix
  OlcResult<S> olc_open_loop;               // D°'s OLC
  // The reading of uncovered states taken by V_ac, V~_ac and V+_ac, and each
  // of them under the other reading, kept where it differs at some state
  // (keys "V_ac", "V~_ac", "V+_ac").
  Completion uncovered = Completion::chunk;
  std::map<std::string, ExecutedValue<S>> other_uncovered;
  std::vector<ResultRow<S>> theorems;
  // Quantities that do not exist on this instance, with the reason (keys:
  // "olc", "Vhat_ac", "V_ac", "olc_star", "V~_ac", "Vhat+_n", "V+_n",
  // "Vhat+_ac", "V+_ac", "V-bullet", "V*_ac", "theta_G", "open_loop_mix", "chunk_support").
  std::map<std::string, std::string> not_evaluated;
  bool has(const std::string& quantity) const { return !not_evaluated.count(quantity); }
  // The first of `quantities` that is missing, with its reason.
  std::optional<std::string> missing(std::initializer_list<const char*> quantities) const {
    for (const char* q : quantities)
      if (auto it = not_evaluated.find(q); it != not_evaluated.end()) return std::string(q) + ": " + it->second;
    return std::nullopt;
  }
};

// Runs one stage of the analysis; a quantity that does not exist on this
// instance (UndefinedQuantity) is recorded as not evaluated, with the reason,
// and the rest of the analysis goes on.
template <class S, class Stage>
bool attempt(Analysis<S>& a, const char* quantity, Stage stage) {
  try {
    run_control().begin(quantity);
    stage();
    return true;
  } catch (const UndefinedQuantity& e) {
    a.not_evaluated.emplace(quantity, e.what());
    return false;
  }
}

template <class S>
Analysis<S> compute_facts(const Instance<S>& instance, const AnalysisOptions& options = {});

// Fills a.v_plus_ac_by_tie (V+_ac per tied chunk of pi+_ac); a tie-break that
// does not exist marks V+_ac not evaluated, as V+_ac itself would.
template <class S>
void evaluate_tie_breaks(Analysis<S>& a, const AnalysisOptions& options = {});

// Compiled once per scalar in properties/facts.cpp.
#define OLC_FACTS_INSTANTIATIONS(PREFIX, S)                                                                  \
  PREFIX template RewardScale<S> reward_scale<S>(const Mdp<S>& mdp);                                         \
  PREFIX template ErrorModel<S> error_model<S>(const Instance<S>& instance, std::uint64_t supported_chunks); \
  PREFIX template Analysis<S> compute_facts<S>(const Instance<S>& instance, const AnalysisOptions& options); \
  PREFIX template void evaluate_tie_breaks<S>(Analysis<S> & a, const AnalysisOptions& options);
OLC_FOR_EACH_SCALAR(OLC_FACTS_INSTANTIATIONS, extern)

}  // namespace olc
