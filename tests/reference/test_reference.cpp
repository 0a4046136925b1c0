// The product's core quantities against a brute-force reference
// (tests/reference/brute_force.hpp), exactly, on many small random
// instances of every data representation: P_D and P°_D, weak and strong
// eps_h with their witnesses, the supported chunks, Qhat+_ac and its ties
// pi+_ac, V+_ac, V-bullet, V*_ac, Vhat_ac, V_ac, Qhat+_n, Vhat+_n and V+_n,
// and for a separate D* its P_D*, P°_D*, OLC and V~_ac.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "tests/reference/brute_force.hpp"
#include "tests/reference/recorded.hpp"
#include "tests/support/representations.hpp"

using namespace olc;
using reference::Q;

namespace test_reference {
namespace {

// --- Printing, for the messages of a mismatch ---

std::string show(const Q& x) { return to_text(x); }
std::string show(int x) { return std::to_string(x); }
// Built by appending: GCC 12 warns falsely (-Wrestrict) on a literal + std::string&&.
std::string show(const std::pair<int, int>& x) {
  std::string out = "(";
  out += show(x.first);
  out += ',';
  out += show(x.second);
  return out += ')';
}
template <class T>
std::string show(const std::vector<T>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += show(v[i]);
  }
  return out += ']';
}
template <class K, class V>
std::string show(const std::map<K, V>& m) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    if (!first) out += ", ";
    out += show(k);
    out += ": ";
    out += show(v);
    first = false;
  }
  return out += '}';
}

// Collects the differences of one instance.
struct Comparison {
  std::vector<std::string> errors;
  template <class A, class B>
  void equal(const A& product, const B& reference, const std::string& what) {
    if (!(product == reference))
      errors.push_back(what + ": product " + show(product) + ", reference " + show(reference));
  }
  void fail(const std::string& what) { errors.push_back(what); }
  // The product's `compute` must throw UndefinedQuantity exactly when the
  // reference says the quantity does not exist; where both compute it,
  // `compare` gets the product's value.
  template <class Compute, class Compare>
  bool attempt(const std::string& what, bool defined, Compute compute, Compare compare) {
    std::optional<decltype(compute())> value;
    try {
      value.emplace(compute());
    } catch (const UndefinedQuantity& e) {
      if (defined) fail(what + ": the product says undefined (" + e.what() + "), the reference computes it");
      return false;
    }
    if (!defined) {
      fail(what + ": the product computes it, the reference says it is undefined");
      return false;
    }
    compare(*value);
    return true;
  }
};

template <class K>
std::map<K, Q> nonzero(const std::map<K, Q>& d) {
  return reference::without_zeros(d);
}

template <class M>
void compare_marginals(Comparison& c, const M& product, const reference::Marginals& ref, int length,
                       const std::string& what) {
  if (static_cast<int>(product.state_action.size()) != length || static_cast<int>(product.state.size()) != length + 1) {
    c.fail(what + ": wrong number of steps");
    return;
  }
  for (int k = 0; k < length; ++k)
    c.equal(nonzero(product.state_action[static_cast<std::size_t>(k)]), ref.state_action[static_cast<std::size_t>(k)],
            what + " (s_k, a_k), k = " + std::to_string(k));
  for (int k = 0; k <= length; ++k)
    c.equal(nonzero(product.state[static_cast<std::size_t>(k)]), ref.state[static_cast<std::size_t>(k)],
            what + " s_k, k = " + std::to_string(k));
}

void compare_executed(Comparison& c, const ExecutedValue<Q>& product, const reference::Executed& ref,
                      const std::string& what) {
  c.equal(product.lo, ref.lo, what + " lo");
  c.equal(product.hi, ref.hi, what + " hi");
  c.equal(product.uncovered, ref.uncovered, what + " uncovered states");
}

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// What an instance exercised, for the per-representation counts.
struct Tally {
  int compared = 0, skipped = 0, closed = 0, open_loop_undefined = 0, chunked_without_open_loop = 0, uncovered = 0,
      ties = 0, olc_positive = 0, failed = 0;
  void print(const std::string& name) const {
    std::cout << "[reference] " << name << ": " << compared << " compared (" << closed << " closed, " << olc_positive
              << " with weak eps_h > 0, " << ties << " with tied pi+_ac, " << uncovered << " with uncovered states, "
              << open_loop_undefined << " with P°_D undefined, " << chunked_without_open_loop
              << " of them with Qhat+_ac compared), " << skipped << " skipped\n";
  }
};

// P_D, P°_D and def:olc of `data` against the reference's `ref`.
void compare_data(Comparison& c, const Mdp<Q>& mdp, const DataDistribution<Q>& data, const reference::Reference& ref,
                  int h, int L, const std::string& name) {
  c.equal(nonzero(start_distribution(data)), ref.start, name + " P(s_t)");
  for (const auto& [s, p] : ref.start) {
    const std::string at = name + " from s_t = " + std::to_string(s);
    compare_marginals(c, data_marginals(mdp, data, s, h), ref.data_h.at(s), h, at + " P_D over h");
    compare_marginals(c, data_marginals(mdp, data, s, L), ref.data_full.at(s), L, at + " P_D over L");
    const auto& open = ref.open_loop.at(s);
    c.attempt(
        // The start by value: clang 14 cannot capture a structured binding.
        at + " P°_D", open.has_value(), [&, start = s] { return open_loop_marginals(mdp, data, start, h); },
        [&](const SegmentMarginals<Q>& m) { compare_marginals(c, m, *open, h, at + " P°_D"); });
  }
  c.attempt(
      name + " OLC", ref.open_loop_defined, [&] { return open_loop_consistency(mdp, data, h); },
      [&](const OlcResult<Q>& olc) {
        std::vector<int> states;
        for (const auto& [s, at] : olc.per_state) states.push_back(s);
        std::vector<int> expected;
        for (const auto& [s, p] : ref.start) expected.push_back(s);
        c.equal(states, expected, name + " OLC states");
        if (states != expected) return;
        Q weak(0), strong(0);
        for (const auto& [s, at] : olc.per_state) {
          const auto& terms = ref.olc.at(s);
          const std::string where = name + " OLC at s_t = " + std::to_string(s);
          c.equal(at.weak_eps, terms.weak_eps, where + " weak eps_h");
          c.equal(at.strong_eps, terms.strong_eps, where + " strong eps_h");
          // The witnesses attain the value: h' for weak; h' and, for a chunk term, the chunk for strong.
          if (at.weak_step == 0) {
            if (terms.weak_eps != 0)
              c.fail(where + ": weak witness h' = 0 but the reference's eps is " + show(terms.weak_eps));
          } else if (at.weak_step < 1 || at.weak_step > h) {
            c.fail(where + ": weak witness h' = " + std::to_string(at.weak_step) + " out of range");
          } else if (terms.weak[static_cast<std::size_t>(at.weak_step)] != terms.weak_eps) {
            c.fail(where + ": at the product's weak witness h' = " + std::to_string(at.weak_step) +
                   " the reference's term is " + show(terms.weak[static_cast<std::size_t>(at.weak_step)]) +
                   ", not eps = " + show(terms.weak_eps));
          }
          if (at.strong_chunk.empty()) {
            c.equal(at.strong_eps, at.weak_eps, where + " strong witness is the weak term but eps");
            c.equal(at.strong_step, at.weak_step, where + " strong witness h'");
          } else if (!terms.strong.count(at.strong_chunk) || at.strong_step < 1 || at.strong_step > h) {
            c.fail(where + ": strong witness " + show(at.strong_chunk) + ", h' = " + std::to_string(at.strong_step) +
                   " is not a supported chunk and step");
          } else if (terms.strong.at(at.strong_chunk)[static_cast<std::size_t>(at.strong_step)] != terms.strong_eps) {
            c.fail(where + ": at the product's strong witness " + show(at.strong_chunk) +
                   ", h' = " + std::to_string(at.strong_step) + " the reference's term is " +
                   show(terms.strong.at(at.strong_chunk)[static_cast<std::size_t>(at.strong_step)]) +
                   ", not eps = " + show(terms.strong_eps));
          }
          weak = std::max(weak, terms.weak_eps), strong = std::max(strong, terms.strong_eps);
        }
        c.equal(olc.weak_eps, weak, name + " weak eps_h");
        c.equal(olc.strong_eps, strong, name + " strong eps_h");
        if (olc.per_state.count(olc.weak_state))
          c.equal(olc.per_state.at(olc.weak_state).weak_eps, weak, name + " weak eps_h at its witness state");
        else
          c.fail(name + ": weak witness state outside the support");
        if (olc.per_state.count(olc.strong_state))
          c.equal(olc.per_state.at(olc.strong_state).strong_eps, strong, name + " strong eps_h at its witness state");
        else
          c.fail(name + ": strong witness state outside the support");
      });
}

// Everything of one instance; `law` is the reference's reading of the data,
// `own` its MDP (the product's by default).
void compare_instance(Comparison& c, Tally& tally, const Instance<Q>& instance, const reference::DataLaw& law,
                      const Mdp<Q>* own = nullptr) {
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n, L = instance.segment_length();
  const auto ref = reference::compute(own ? *own : mdp, law, h, n);
  ++tally.compared;
  if (ref.chunked_defined) ++tally.closed;
  if (!ref.open_loop_defined) ++tally.open_loop_undefined;
  for (const auto& [s, terms] : ref.olc)
    if (terms.weak_eps > 0) {
      ++tally.olc_positive;
      break;
    }
  compare_data(c, mdp, instance.data, ref, h, L, "D");

  // The supported chunks and their count.
  for (const auto& [s, p] : ref.start)
    c.equal(static_cast<int>(count_supported_chunks(mdp, instance.data, s, h)),
            static_cast<int>(ref.chunks.at(s).size()), "supported chunks at " + std::to_string(s));

  // Qhat+_ac, pi+_ac, V+_ac, V-bullet (eq:acp, thm:suboptdqc). Qhat+_ac
  // needs P_D alone, so it exists where P°_D does not (counted).
  const bool chunked = c.attempt(
      "Qhat+_ac", ref.chunked_defined, [&] { return chunked_fixed_point(mdp, instance.data, h); },
      [&](ChunkedFixedPoint<Q>& fp) {
        for (const auto& [s, rows] : ref.chunks) {
          const std::string at = " at s_t = " + std::to_string(s);
          std::map<std::vector<int>, Q> probability, expected_probability, expected_q;
          for (const auto& e : fp.chunks[s]) probability[e.actions] = e.probability;
          for (const auto& [chunk, row] : rows)
            expected_probability[chunk] = row.probability, expected_q[chunk] = row.q;
          c.equal(probability, expected_probability, "P_D(chunk | s_t)" + at);
          c.equal(qhat_by_chunk(fp, s), expected_q, "Qhat+_ac" + at);
          c.equal(fp.V[s], ref.vhat_plus_ac.at(s), "Vhat+_ac" + at);
          c.equal(sorted(fp.best[s]), ref.pi_plus_ac.at(s), "pi+_ac" + at);
          if (ref.pi_plus_ac.at(s).size() > 1) ++tally.ties;
        }
        c.equal(static_cast<int>(fp.chunks.size()), static_cast<int>(ref.chunks.size()), "Qhat+_ac states");
        const bool v_plus_defined = ref.v_plus_ac && ref.v_plus_ac->defined;
        c.attempt(
            "V+_ac", v_plus_defined, [&] { return chunk_policy_value(mdp, fp.best, h); },
            [&](const ExecutedValue<Q>& v) {
              compare_executed(c, v, *ref.v_plus_ac, "V+_ac");
              if (!ref.v_plus_ac->uncovered.empty()) ++tally.uncovered;
            });
        compare_executed(c, closed_loop_value(mdp, first_actions(fp.best)), *ref.v_bullet, "V-bullet");
      });
  if (chunked && !ref.open_loop_defined) ++tally.chunked_without_open_loop;

  // V*_ac, unpruned over every chunk of A^h (corollary:vb).
  c.attempt(
      "V*_ac", ref.v_star_ac.defined, [&] { return optimal_chunk_value(mdp, h); },
      [&](const OptimalChunkValues<Q>& v) { c.equal(v.V, ref.v_star_ac.hi, "V*_ac"); });

  // Qhat+_n, pi+_n, Vhat+_n and V+_n (eq:nsp).
  c.attempt(
      "Qhat+_n", ref.nstep_defined, [&] { return nstep_fixed_point(mdp, instance.data, n); },
      [&](const NStepFixedPoint<Q>& nstep) {
        c.equal(nstep.Q, ref.q_plus_n, "Qhat+_n");
        c.equal(nstep.V, ref.vhat_plus_n, "Vhat+_n");
        std::map<int, std::vector<int>> best;
        for (const auto& [s, list] : nstep.best) best[s] = sorted(list);
        c.equal(best, ref.pi_plus_n, "pi+_n");
        compare_executed(c, closed_loop_value(mdp, nstep.best), ref.v_plus_n, "V+_n");
      });

  // Vhat_ac and V_ac (thm:bcvbias).
  c.attempt(
      "Vhat_ac", ref.vhat_ac_defined, [&] { return behaviour_chunk_value(mdp, instance.data, h); },
      [&](const std::map<int, Q>& v) { c.equal(v, ref.vhat_ac, "Vhat_ac"); });
  c.attempt(
      "V_ac", ref.v_ac && ref.v_ac->defined, [&] { return cloned_chunk_policy_value(mdp, instance.data, h); },
      [&](const ExecutedValue<Q>& v) { compare_executed(c, v, *ref.v_ac, "V_ac"); });

  // A separate D*: its own P_D*, P°_D*, OLC and V~_ac (it need not be closed).
  if (instance.data_star) {
    const auto star =
        reference::compute(own ? *own : mdp, reference::law_of(own ? *own : mdp, *instance.data_star), h, n);
    compare_data(c, mdp, *instance.data_star, star, h, L, "D*");
    c.attempt(
        "V~_ac", star.v_ac && star.v_ac->defined,
        [&] { return cloned_chunk_policy_value(mdp, *instance.data_star, h); },
        [&](const ExecutedValue<Q>& v) { compare_executed(c, v, *star.v_ac, "V~_ac"); });
  }
}

void report(Comparison& c, Tally& tally, const std::string& where) {
  if (c.errors.empty()) return;
  ++tally.failed;
  if (tally.failed > 5) return;  // the first few instances say enough
  std::string text = where + ": " + std::to_string(c.errors.size()) + " differences";
  for (std::size_t i = 0; i < c.errors.size() && i < 8; ++i) text += "\n  " + c.errors[i];
  ADD_FAILURE() << text;
}

// Small sizes: 2-4 states, 2 actions, h <= 3, so that enumeration is cheap.
random::RandomInstanceOptions small() {
  random::RandomInstanceOptions o;
  o.min_states = 2, o.max_states = 4;
  o.min_actions = 2, o.max_actions = 2;
  o.min_h = 1, o.max_h = 3;
  o.max_components = 3;
  return o;
}

bool all_markov(const DataDistribution<Q>& data) {
  for (const auto& c : data.components)
    if (!std::holds_alternative<MarkovBehaviour<Q>>(c.behaviour)) return false;
  return true;
}

constexpr int kMinimum = 300;

// min_olc: instances with some weak eps_h > 0 (none for a single open-loop
// component: blind execution is what its data does).
void run_representation(test::Representation kind, std::uint64_t seeds, int min_olc = kMinimum / 10) {
  Tally tally;
  const std::string name = test::representation_name(kind);
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    Instance<Q> instance;
    try {
      instance = test::random_instance_of(kind, seed, small());
    } catch (const InputError&) {
      ++tally.skipped;
      continue;
    }
    // n != h too: any n <= L keeps the segments as they are; Markov data
    // rolls out any length.
    const int L = instance.segment_length();
    instance.n = 1 + static_cast<int>(seed % static_cast<std::uint64_t>(all_markov(instance.data) ? 3 : L));
    Comparison c;
    try {
      compare_instance(c, tally, instance, reference::law_of(instance.mdp, instance.data));
    } catch (const reference::Unsupported&) {
      ++tally.skipped;
      continue;
    }
    report(c, tally, name + " seed " + std::to_string(seed));
  }
  tally.print(name);
  EXPECT_EQ(tally.failed, 0) << name;
  EXPECT_GE(tally.compared, kMinimum) << name;
  EXPECT_GE(tally.olc_positive, min_olc) << name;
}

}  // namespace

TEST(Reference, Stationary) { run_representation(test::Representation::stationary, 300); }
TEST(Reference, StepIndexed) { run_representation(test::Representation::step_indexed, 300); }
TEST(Reference, OpenLoop) { run_representation(test::Representation::open_loop, 300, 0); }
TEST(Reference, Mixture) { run_representation(test::Representation::mixture, 300); }
TEST(Reference, Segments) { run_representation(test::Representation::segments, 300); }
TEST(Reference, Episodes) { run_representation(test::Representation::episodes, 400); }
TEST(Reference, DataStar) { run_representation(test::Representation::data_star, 300); }
TEST(Reference, FlaggedMix) { run_representation(test::Representation::flagged_mix, 300); }

// Instances written as JSON with unavailable actions, terminal states,
// uncovered states, undefined P°_D and n != h; recorded data is read by the
// reference from the JSON's own windows.
TEST(Reference, SparseRecordedAndComponents) {
  for (auto kind :
       {reference::RecordedKind::episodes, reference::RecordedKind::segments, reference::RecordedKind::components}) {
    Tally tally;
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
      auto recorded = reference::random_recorded(kind, seed);
      Instance<Q> instance;
      try {
        instance = read_instance_string(recorded.json);
      } catch (const InputError&) {
        ++tally.skipped;
        continue;
      }
      Comparison c;
      c.equal(instance.h, recorded.h, "h as read");
      c.equal(instance.n, recorded.n, "n as read");
      try {
        const auto law = kind == reference::RecordedKind::components ? reference::law_of(recorded.mdp, instance.data)
                                                                     : reference::windows_law(recorded.windows);
        compare_instance(c, tally, instance, law, &recorded.mdp);
      } catch (const reference::Unsupported&) {
        ++tally.skipped;
        continue;
      }
      report(c, tally, std::string(reference::recorded_name(kind)) + " seed " + std::to_string(seed));
    }
    tally.print(reference::recorded_name(kind));
    EXPECT_EQ(tally.failed, 0) << reference::recorded_name(kind);
    EXPECT_GE(tally.compared, kMinimum) << reference::recorded_name(kind);
    EXPECT_GE(tally.closed, kMinimum * 3 / 4) << reference::recorded_name(kind);
    EXPECT_GE(tally.open_loop_undefined, 20) << reference::recorded_name(kind);
    EXPECT_GE(tally.chunked_without_open_loop, 50) << reference::recorded_name(kind);
    EXPECT_GE(tally.ties, 20) << reference::recorded_name(kind);
    if (kind != reference::RecordedKind::components) {
      EXPECT_GE(tally.uncovered, 10) << reference::recorded_name(kind);
      EXPECT_GE(tally.olc_positive, kMinimum / 2) << reference::recorded_name(kind);
    }
  }
}

}  // namespace test_reference
