// A finite MDP (S, A, T, r, gamma). An action absent from a state's
// transitions is unavailable there (docs/input-format.md, as in PRISM and Storm).
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mdp/scalar.hpp"
#include "mdp/text.hpp"

namespace olc {

// Bad input: `path` locates the problem in the user's JSON (e.g.
// "data.components[1].policy.X2"), `what()` says what is wrong. Both are
// kept to one bounded line whatever names the input holds.
struct InputError : std::runtime_error {
  std::string path;
  InputError(const std::string& where, const std::string& message)
      : std::runtime_error(shortened(message, 2000)), path(shortened(where, 500)) {}
};

// The input could not be read (a directory, no permission, a read error):
// exit status 1, not 2, since the input itself may be fine. `file` names it;
// `what()` says what failed. An InputError so that a caller not yet telling
// the two apart still reports it as one line.
struct IoError : InputError {
  std::string file;
  IoError(std::string name, const std::string& message) : InputError("$", message), file(std::move(name)) {}
};

// A quantity that does not exist on this instance although the input is
// well formed (P°_D of a chunk that plays an unavailable action blind, an
// n-step fixed point whose s_{t+n} leaves the data, ...): the analysis reports
// it, and the results that need it, as not evaluated (docs/input-format.md).
// Its message is one bounded line, like InputError's (names in it may hold newlines).
struct UndefinedQuantity : std::runtime_error {
  explicit UndefinedQuantity(const std::string& message) : std::runtime_error(shortened(message, 2000)) {}
};

template <class S>
using StateDistribution = std::map<int, S>;

template <class S>
struct Transition {
  int next;
  S probability;
};

// How far a floating model's numbers lie from the exact input they were
// converted from (docs/verdicts.md, "Input rounding"). All zero, and no exact
// gamma, when the model is its own exact data (exact mode, or a model built
// in floating point).
template <class S>
struct InputRounding {
  std::optional<Rational> gamma;  // the input's gamma when Mdp::gamma rounds it
  S reward{0};                    // max over (s, a) of |r - r_input|
  S transition{0};                // max over (s, a) of sum over s' of |T - T_input|
};

template <class S>
struct Mdp {
  std::vector<std::string> state_names, action_names;
  // T and r indexed by state * num_actions() + action; empty row = unavailable.
  std::vector<std::vector<Transition<S>>> transitions;
  std::vector<S> rewards;
  S gamma;
  // Terminal states (docs/input-format.md): absorbing with reward 0 under
  // every action, and covered by definition (their value is 0 whatever the
  // data says). Empty: none.
  std::vector<char> terminal;
  InputRounding<S> rounding;
  // The exact gamma the model stands for: the input's, or gamma's own value.
  Rational exact_gamma() const { return rounding.gamma ? *rounding.gamma : exact_rational(gamma); }
  bool is_terminal(int state) const { return !terminal.empty() && terminal[static_cast<std::size_t>(state)] != 0; }

  int num_states() const { return static_cast<int>(state_names.size()); }
  int num_actions() const { return static_cast<int>(action_names.size()); }
  std::size_t index(int state, int action) const {
    return static_cast<std::size_t>(state) * action_names.size() + static_cast<std::size_t>(action);
  }
  bool available(int state, int action) const { return !transitions[index(state, action)].empty(); }
  const std::vector<Transition<S>>& next(int state, int action) const { return transitions[index(state, action)]; }
  const S& reward(int state, int action) const { return rewards[index(state, action)]; }
  S transition_probability(int state, int action, int next_state) const {
    for (const auto& t : next(state, action))
      if (t.next == next_state) return t.probability;
    return S(0);
  }
};

// Builds an MDP whose names are "0", "1", ...: constructions and random
// instances fill transitions and rewards with set_transition / set_reward.
template <class S>
Mdp<S> make_mdp(std::vector<std::string> states, std::vector<std::string> actions, S gamma) {
  Mdp<S> mdp;
  mdp.state_names = std::move(states);
  mdp.action_names = std::move(actions);
  mdp.transitions.assign(mdp.state_names.size() * mdp.action_names.size(), {});
  mdp.rewards.assign(mdp.state_names.size() * mdp.action_names.size(), S(0));
  mdp.gamma = gamma;
  return mdp;
}

// Adds p to T(next_state | state, action); a zero p adds nothing (the row
// stays empty, i.e. unavailable, until some positive probability is set).
template <class S>
void set_transition(Mdp<S>& mdp, int state, int action, int next_state, const S& p) {
  if (p == S(0)) return;
  auto& row = mdp.transitions[mdp.index(state, action)];
  for (auto& t : row)
    if (t.next == next_state) {
      t.probability += p;
      return;
    }
  row.push_back({next_state, p});
}

template <class S>
void set_reward(Mdp<S>& mdp, int state, int action, const S& r) {
  mdp.rewards[mdp.index(state, action)] = r;
}

template <class To, class From, class Convert>
Mdp<To> convert_mdp(const Mdp<From>& in, Convert convert) {
  Mdp<To> out;
  out.state_names = in.state_names;
  out.action_names = in.action_names;
  out.gamma = convert(in.gamma);
  out.terminal = in.terminal;
  out.rewards.reserve(in.rewards.size());
  for (const auto& r : in.rewards) out.rewards.push_back(convert(r));
  out.transitions.resize(in.transitions.size());
  for (std::size_t i = 0; i < in.transitions.size(); ++i)
    for (const auto& t : in.transitions[i]) out.transitions[i].push_back({t.next, convert(t.probability)});
  if constexpr (std::is_same_v<From, Rational> && !ScalarTraits<To>::exact) {
    // Measured exactly, once: what every floating error bound starts from.
    Rational reward(0), transition(0);
    for (std::size_t i = 0; i < in.rewards.size(); ++i)
      reward = std::max(reward, abs_value(exact_rational(out.rewards[i]) - in.rewards[i]));
    for (std::size_t i = 0; i < in.transitions.size(); ++i) {
      Rational row(0);
      for (std::size_t k = 0; k < in.transitions[i].size(); ++k)
        row += abs_value(exact_rational(out.transitions[i][k].probability) - in.transitions[i][k].probability);
      transition = std::max(transition, row);
    }
    if (exact_rational(out.gamma) != in.gamma) out.rounding.gamma = in.gamma;
    out.rounding.reward = round_up<To>(reward);
    out.rounding.transition = round_up<To>(transition);
  } else if constexpr (std::is_same_v<From, To>) {
    out.rounding = in.rounding;
  }
  return out;
}

}  // namespace olc
