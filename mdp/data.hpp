// The offline data distribution D over segments (s_t, a_t, ..., s_{t+L}),
// L = max(h, n) (assumption:data): a mixture of behaviour components.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mdp/mdp.hpp"
#include "mdp/scalar.hpp"

namespace olc {

template <class S>
using ActionDistribution = std::vector<std::pair<int, S>>;

// A Markov policy for one step: per state the action distribution; an empty
// entry means the policy says nothing there.
template <class S>
struct StepPolicy {
  std::vector<ActionDistribution<S>> at_state;
};

// Stationary (one step) or indexed by the step k within the segment; step k
// uses steps[k % steps.size()] (the paper's cycling policies).
template <class S>
struct MarkovBehaviour {
  std::vector<StepPolicy<S>> steps;
  const StepPolicy<S>& at_step(int k) const { return steps[static_cast<std::size_t>(k) % steps.size()]; }
};

template <class S>
struct WeightedChunk {
  std::vector<int> actions;
  S probability;
};

// Open-loop: per start state a distribution over whole action sequences of
// length L, executed blind in T.
template <class S>
struct OpenLoopBehaviour {
  std::vector<std::vector<WeightedChunk<S>>> chunks_at;  // indexed by state
};

template <class S>
struct Segment {
  std::vector<int> states;   // L + 1 states
  std::vector<int> actions;  // L actions
  S weight;
};

// Explicit weighted segments (also what episodes are cut into).
template <class S>
struct EmpiricalBehaviour {
  std::vector<Segment<S>> segments;
  std::map<int, std::vector<int>> by_start;  // segment indices by first state
  void index_by_start() {
    by_start.clear();
    for (std::size_t i = 0; i < segments.size(); ++i) by_start[segments[i].states[0]].push_back(static_cast<int>(i));
  }
};

template <class S>
using Behaviour = std::variant<MarkovBehaviour<S>, OpenLoopBehaviour<S>, EmpiricalBehaviour<S>>;

template <class S>
struct Component {
  std::string name;
  std::string json_path;  // where it came from, for error messages
  S weight;
  StateDistribution<S> start;
  bool optimal = false;    // part of D* (thm:optvar, thm:ssf-bound)
  bool open_loop = false;  // part of D° (Open-loop Data Mix)
  Behaviour<S> behaviour;
};

template <class S>
struct DataDistribution {
  std::vector<Component<S>> components;
  std::string json_path = "data";
};

// An MDP together with its data: what olc_check analyses.
template <class S>
struct Instance {
  Mdp<S> mdp;
  int h = 1;  // critic chunk length
  int n = 1;  // n-step backup length
  DataDistribution<S> data;
  std::optional<DataDistribution<S>> data_star;
  int segment_length() const { return h > n ? h : n; }
};

template <class To, class From, class Convert>
DataDistribution<To> convert_data(const DataDistribution<From>& in, Convert convert) {
  DataDistribution<To> out;
  out.json_path = in.json_path;
  for (const auto& c : in.components) {
    Component<To> d;
    d.name = c.name;
    d.json_path = c.json_path;
    d.weight = convert(c.weight);
    for (const auto& [s, p] : c.start) d.start[s] = convert(p);
    d.optimal = c.optimal;
    d.open_loop = c.open_loop;
    std::visit(
        [&](const auto& b) {
          using B = std::decay_t<decltype(b)>;
          if constexpr (std::is_same_v<B, MarkovBehaviour<From>>) {
            MarkovBehaviour<To> m;
            for (const auto& step : b.steps) {
              StepPolicy<To> sp;
              sp.at_state.resize(step.at_state.size());
              for (std::size_t s = 0; s < step.at_state.size(); ++s)
                for (const auto& [a, p] : step.at_state[s]) sp.at_state[s].push_back({a, convert(p)});
              m.steps.push_back(std::move(sp));
            }
            d.behaviour = std::move(m);
          } else if constexpr (std::is_same_v<B, OpenLoopBehaviour<From>>) {
            OpenLoopBehaviour<To> o;
            o.chunks_at.resize(b.chunks_at.size());
            for (std::size_t s = 0; s < b.chunks_at.size(); ++s)
              for (const auto& ch : b.chunks_at[s]) o.chunks_at[s].push_back({ch.actions, convert(ch.probability)});
            d.behaviour = std::move(o);
          } else {
            EmpiricalBehaviour<To> e;
            for (const auto& seg : b.segments) e.segments.push_back({seg.states, seg.actions, convert(seg.weight)});
            e.by_start = b.by_start;
            d.behaviour = std::move(e);
          }
        },
        c.behaviour);
    out.components.push_back(std::move(d));
  }
  return out;
}

template <class To, class From>
Instance<To> convert_instance(const Instance<From>& in) {
  auto convert = [](const From& x) { return from_rational<To>(x); };
  Instance<To> out;
  out.mdp = convert_mdp<To>(in.mdp, convert);
  out.h = in.h;
  out.n = in.n;
  out.data = convert_data<To>(in.data, convert);
  if (in.data_star) out.data_star = convert_data<To>(*in.data_star, convert);
  return out;
}

}  // namespace olc
