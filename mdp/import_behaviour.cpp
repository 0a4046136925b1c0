#include "mdp/import_behaviour.hpp"

#include <deque>
#include <set>

#include "mdp/json_io.hpp"
#include "mdp/validate.hpp"

namespace olc {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;
using Policy = std::vector<std::vector<std::pair<int, Rational>>>;  // per state; empty: silent

// The instance through the olc-mdp/1 reader, so that it checks the data
// exactly as olc_check will (the MDP goes in as write_instance_json writes it).
Instance<Rational> assemble(const Mdp<Rational>& mdp, const DataOptions& options, const ojson& data) {
  Instance<Rational> shell;
  shell.mdp = mdp;
  shell.h = options.h;
  shell.n = options.n > 0 ? options.n : options.h;
  auto j = ojson::parse(write_instance_json(shell));
  j["data"] = data;
  try {
    return read_instance_string(j.dump());
  } catch (const InputError& e) {
    throw InputError("the imported instance: " + e.path, e.what());
  }
}

std::vector<int> initial_states(const ImportedModel& model, const DataOptions& options) {
  const auto& names = model.mdp.state_names;
  std::vector<int> out;
  for (const auto& key : options.initial) {
    int s = find_by_name_or_index(names, key);
    if (s < 0) throw InputError("--init", "unknown state '" + key + "'");
    out.push_back(s);
  }
  if (out.empty()) out = model.initial;
  if (out.empty())
    for (int s = 0; s < model.mdp.num_states(); ++s) out.push_back(s);
  return out;
}

int lowest_action(const Mdp<Rational>& mdp, int s) {
  for (int a = 0; a < mdp.num_actions(); ++a)
    if (mdp.available(s, a)) return a;
  return -1;
}

// The states the policy reaches from `initial` (those included); names the
// first reached state where the policy is silent.
std::vector<int> reachable(const Mdp<Rational>& mdp, const Policy& policy, const std::vector<int>& initial,
                           const std::string& file) {
  std::vector<bool> seen(static_cast<std::size_t>(mdp.num_states()), false);
  std::deque<int> queue;
  for (int s : initial)
    if (!seen[static_cast<std::size_t>(s)]) seen[static_cast<std::size_t>(s)] = true, queue.push_back(s);
  std::vector<int> out;
  while (!queue.empty()) {
    int s = queue.front();
    queue.pop_front();
    out.push_back(s);
    const auto& row = policy[static_cast<std::size_t>(s)];
    if (row.empty())
      throw InputError(display_name(file), "the policy says nothing at state '" +
                                               mdp.state_names[static_cast<std::size_t>(s)] +
                                               "', which it reaches from the initial states");
    for (const auto& [a, p] : row)
      for (const auto& t : mdp.next(s, a))
        if (!seen[static_cast<std::size_t>(t.next)])
          seen[static_cast<std::size_t>(t.next)] = true, queue.push_back(t.next);
  }
  std::sort(out.begin(), out.end());
  return out;
}

ojson policy_data(const Mdp<Rational>& mdp, const Policy& policy, const std::vector<int>& starts) {
  ojson start = ojson::object(), table = ojson::object();
  Rational share(1, static_cast<long>(starts.size()));
  for (int s : starts) start[mdp.state_names[static_cast<std::size_t>(s)]] = to_text(share);
  for (int s = 0; s < mdp.num_states(); ++s) {
    if (policy[static_cast<std::size_t>(s)].empty()) continue;
    ojson row = ojson::object();
    for (const auto& [a, p] : policy[static_cast<std::size_t>(s)])
      row[mdp.action_names[static_cast<std::size_t>(a)]] = to_text(p);
    table[mdp.state_names[static_cast<std::size_t>(s)]] = row;
  }
  return {{"components", ojson::array({{{"name", "behaviour"}, {"weight", 1}, {"start", start}, {"policy", table}}})}};
}

json parse_file(const std::string& text, const std::string& file) {
  try {
    return parse_exact_json(text);
  } catch (const InputError& e) {
    throw InputError(display_name(file), e.what());
  }
}

WrittenNumber number(const json& j, const std::string& where) {
  if (auto text = written_number_text(j))
    if (auto n = parse_written_number(*text)) return *n;
  throw InputError(where, std::string("expected a finite number, got ") + j.type_name());
}

int lookup(const std::vector<std::string>& names, const json& j, const std::string& where, const char* what) {
  if (!j.is_string() && !j.is_number_integer())
    throw InputError(where, std::string("expected a ") + what + " name or index, got " + j.dump());
  int i = find_by_name_or_index(names, key_text(j));
  if (i < 0) throw InputError(where, std::string("unknown ") + what + " '" + key_text(j) + "'");
  return i;
}

// One state's action distribution from (action, written p) pairs.
std::vector<std::pair<int, Rational>> action_row(const Mdp<Rational>& mdp, int s,
                                                 const std::vector<std::pair<int, WrittenNumber>>& written,
                                                 const std::vector<std::string>& wheres, const std::string& where,
                                                 const NumberRules& rules) {
  std::vector<WrittenNumber> ps;
  for (const auto& [a, p] : written) ps.push_back(p);
  auto exact = exact_distribution(ps, rules, where);
  std::vector<std::pair<int, Rational>> row;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    if (exact[i] == 0) continue;
    int a = written[i].first;
    if (!mdp.available(s, a))
      throw InputError(wheres[i], "the policy plays action '" + mdp.action_names[static_cast<std::size_t>(a)] +
                                      "', which is unavailable at state '" +
                                      mdp.state_names[static_cast<std::size_t>(s)] + "'");
    bool merged = false;
    for (auto& [b, q] : row)
      if (b == a) q += exact[i], merged = true;
    if (!merged) row.push_back({a, exact[i]});
  }
  return row;
}

}  // namespace

Instance<Rational> with_uniform_behaviour(const ImportedModel& model, const DataOptions& options) {
  const auto& mdp = model.mdp;
  Policy policy(static_cast<std::size_t>(mdp.num_states()));
  for (int s = 0; s < mdp.num_states(); ++s) {
    if (is_absorbing(mdp, s)) {
      policy[static_cast<std::size_t>(s)] = {{lowest_action(mdp, s), Rational(1)}};
      continue;
    }
    std::vector<int> available;
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (mdp.available(s, a)) available.push_back(a);
    for (int a : available)
      policy[static_cast<std::size_t>(s)].push_back({a, Rational(1, static_cast<long>(available.size()))});
  }
  auto starts = reachable(mdp, policy, initial_states(model, options), "the uniform behaviour");
  return assemble(mdp, options, policy_data(mdp, policy, starts));
}

Instance<Rational> with_policy(const ImportedModel& model, const std::string& text, const std::string& file,
                               const DataOptions& options) {
  const auto& mdp = model.mdp;
  const std::string name = display_name(file);
  json root = parse_file(text, file);
  Policy policy(static_cast<std::size_t>(mdp.num_states()));
  std::vector<bool> given(static_cast<std::size_t>(mdp.num_states()), false);
  auto add_row = [&](int s, const std::vector<std::pair<int, WrittenNumber>>& written,
                     const std::vector<std::string>& wheres, const std::string& where) {
    if (given[static_cast<std::size_t>(s)]) throw InputError(where, "a second entry for this state");
    given[static_cast<std::size_t>(s)] = true;
    policy[static_cast<std::size_t>(s)] = action_row(mdp, s, written, wheres, where, options.rules);
  };
  if (root.is_object()) {  // {state: {action: p}}
    for (auto s = root.begin(); s != root.end(); ++s) {
      std::string sp = name + ": " + s.key();
      int x = lookup(mdp.state_names, json(s.key()), sp, "state");
      if (!s.value().is_object()) throw InputError(sp, "expected {action: probability}");
      std::vector<std::pair<int, WrittenNumber>> written;
      std::vector<std::string> wheres;
      for (auto a = s.value().begin(); a != s.value().end(); ++a) {
        std::string ap = sp + "." + a.key();
        written.push_back({lookup(mdp.action_names, json(a.key()), ap, "action"), number(a.value(), ap)});
        wheres.push_back(ap);
      }
      add_row(x, written, wheres, sp);
    }
  } else if (root.is_array()) {  // pi[S][A]
    if (root.size() != static_cast<std::size_t>(mdp.num_states()))
      throw InputError(name, "pi[S][A] has " + std::to_string(root.size()) + " rows for " +
                                 std::to_string(mdp.num_states()) + " states");
    for (std::size_t s = 0; s < root.size(); ++s) {
      std::string sp = name + ": [" + std::to_string(s) + "]";
      if (!root[s].is_array() || root[s].size() != static_cast<std::size_t>(mdp.num_actions()))
        throw InputError(sp, "expected " + std::to_string(mdp.num_actions()) + " probabilities (one per action)");
      std::vector<std::pair<int, WrittenNumber>> written;
      std::vector<std::string> wheres;
      for (std::size_t a = 0; a < root[s].size(); ++a) {
        std::string ap = sp + "[" + std::to_string(a) + "]";
        written.push_back({static_cast<int>(a), number(root[s][a], ap)});
        wheres.push_back(ap);
      }
      add_row(static_cast<int>(s), written, wheres, sp);
    }
  } else {
    throw InputError(name, "expected a policy table {state: {action: p}} or pi[S][A]");
  }
  for (int s = 0; s < mdp.num_states(); ++s)
    if (policy[static_cast<std::size_t>(s)].empty() && is_absorbing(mdp, s))
      policy[static_cast<std::size_t>(s)] = {{lowest_action(mdp, s), Rational(1)}};
  auto starts = reachable(mdp, policy, initial_states(model, options), file);
  return assemble(mdp, options, policy_data(mdp, policy, starts));
}

Instance<Rational> with_episodes(const ImportedModel& model, const std::string& text, const std::string& file,
                                 const DataOptions& options) {
  const auto& mdp = model.mdp;
  const std::string name = display_name(file);
  const int length = std::max(options.h, options.n > 0 ? options.n : options.h);
  json root = parse_file(text, file);
  std::string list_path = name + ": ";
  if (root.is_object() && root.contains("episodes") && root.size() == 1) {
    root = root["episodes"];
    list_path += "episodes";
  }
  if (!root.is_array() || root.empty()) throw InputError(name, "expected a non-empty array of episodes");
  ojson episodes = ojson::array();
  for (std::size_t e = 0; e < root.size(); ++e) {
    std::string ep = list_path + "[" + std::to_string(e) + "]";
    const json& j = root[e];
    std::vector<int> states, actions;
    std::vector<std::string> step_where;  // where step k was written
    Rational weight(1);
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "states" && it.key() != "actions" && it.key() != "weight")
          throw InputError(ep + "." + it.key(), "unknown field (expected states, actions, weight)");
      if (!j.contains("states") || !j["states"].is_array() || !j.contains("actions") || !j["actions"].is_array())
        throw InputError(ep, "an episode needs \"states\" and \"actions\" arrays");
      for (std::size_t k = 0; k < j["states"].size(); ++k)
        states.push_back(lookup(mdp.state_names, j["states"][k], ep + ".states[" + std::to_string(k) + "]", "state"));
      for (std::size_t k = 0; k < j["actions"].size(); ++k) {
        step_where.push_back(ep + ".actions[" + std::to_string(k) + "]");
        actions.push_back(lookup(mdp.action_names, j["actions"][k], step_where.back(), "action"));
      }
      if (states.size() != actions.size() + 1)
        throw InputError(ep, std::to_string(states.size()) + " states and " + std::to_string(actions.size()) +
                                 " actions; an episode has one state more than actions");
      if (j.contains("weight")) weight = number(j["weight"], ep + ".weight").value;
      if (weight < 0) throw InputError(ep + ".weight", "weight is negative");
    } else if (j.is_array()) {  // Gymnasium step tuples (state, action, reward, next_state, ...)
      if (j.empty()) throw InputError(ep, "an episode needs at least one step");
      for (std::size_t k = 0; k < j.size(); ++k) {
        std::string sp = ep + "[" + std::to_string(k) + "]";
        if (!j[k].is_array() || j[k].size() < 4)
          throw InputError(sp, "expected a step [state, action, reward, next_state, ...], got " + j[k].dump());
        int s = lookup(mdp.state_names, j[k][0], sp + "[0]", "state");
        if (k == 0) states.push_back(s);
        if (s != states.back())
          throw InputError(sp + "[0]", "the step starts in '" + mdp.state_names[static_cast<std::size_t>(s)] +
                                           "' but the previous step ended in '" +
                                           mdp.state_names[static_cast<std::size_t>(states.back())] + "'");
        step_where.push_back(sp);
        actions.push_back(lookup(mdp.action_names, j[k][1], sp + "[1]", "action"));
        states.push_back(lookup(mdp.state_names, j[k][3], sp + "[3]", "state"));
      }
    } else {
      throw InputError(ep, "expected an episode {states, actions} or an array of steps");
    }
    for (std::size_t k = 0; k < actions.size(); ++k) {
      int x = states[k], u = actions[k], y = states[k + 1];
      if (mdp.transition_probability(x, u, y) == 0)
        throw InputError(step_where[k],
                         "step " + std::to_string(k) + " goes '" + mdp.state_names[static_cast<std::size_t>(x)] +
                             "' --" + mdp.action_names[static_cast<std::size_t>(u)] + "--> '" +
                             mdp.state_names[static_cast<std::size_t>(y)] + "', which the imported MDP does not allow");
    }
    if (is_absorbing(mdp, states.back()))  // padded so that the terminal state is a start state too
      for (int k = 0; k < length; ++k) {
        actions.push_back(lowest_action(mdp, states.back()));
        states.push_back(states.back());
      }
    if (static_cast<int>(actions.size()) < length)
      throw InputError(ep, "the episode has " + std::to_string(actions.size()) +
                               " steps; at least max(h, n) = " + std::to_string(length) + " are needed");
    ojson out_states = ojson::array(), out_actions = ojson::array();
    for (int s : states) out_states.push_back(mdp.state_names[static_cast<std::size_t>(s)]);
    for (int a : actions) out_actions.push_back(mdp.action_names[static_cast<std::size_t>(a)]);
    episodes.push_back({{"states", out_states}, {"actions", out_actions}, {"weight", to_text(weight)}});
  }
  return assemble(mdp, options, {{"episodes", episodes}});
}

}  // namespace olc
