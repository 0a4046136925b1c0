#include "mdp/import_gymnasium.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "mdp/json_io.hpp"

namespace olc {
namespace {

using json = nlohmann::json;

struct Entry {
  WrittenNumber p, reward;
  std::string next;
  bool terminated = false;
};

WrittenNumber number(const json& j, const std::string& where, const char* what) {
  if (auto text = written_number_text(j)) {
    if (auto n = parse_written_number(*text)) return *n;
    throw InputError(where, std::string(what) + " \"" + *text + "\" is not a finite number");
  }
  throw InputError(where, std::string(what) + " must be a number, got " + j.type_name());
}

}  // namespace

ImportedModel import_gymnasium(const std::string& text, const std::string& file, const Rational& gamma,
                               const NumberRules& rules) {
  const std::string name = display_name(file);
  json root;
  try {
    root = parse_exact_json(text);
  } catch (const InputError& e) {
    throw InputError(name, e.what());
  }
  if (!root.is_object() || root.empty())
    throw InputError(name + ": P", "expected a non-empty object {state: {action: [[p, next, reward, terminated]]}}");
  // Parse everything first: terminal states are known only once every entry is read.
  std::map<std::string, std::map<std::string, std::vector<Entry>>> table;
  std::set<std::string> action_set;
  std::map<std::string, std::string> entered_terminal, entered_running;  // state -> where
  for (auto s = root.begin(); s != root.end(); ++s) {
    std::string sp = name + ": P." + s.key();
    if (!s.value().is_object()) throw InputError(sp, "expected an object {action: [transitions]}");
    auto& row = table[s.key()];
    for (auto a = s.value().begin(); a != s.value().end(); ++a) {
      std::string ap = sp + "." + a.key();
      action_set.insert(a.key());
      if (!a.value().is_array()) throw InputError(ap, "expected an array of [p, next_state, reward, terminated]");
      auto& entries = row[a.key()];
      for (std::size_t i = 0; i < a.value().size(); ++i) {
        std::string ep = ap + "[" + std::to_string(i) + "]";
        const json& t = a.value()[i];
        if (!t.is_array() || t.size() < 3 || t.size() > 4)
          throw InputError(ep, "expected [p, next_state, reward, terminated], got " + t.dump());
        Entry e;
        e.p = number(t[0], ep, "probability");
        if (!t[1].is_string() && !t[1].is_number_integer() && !written_number_text(t[1]))
          throw InputError(ep, "next state must be a state key, got " + t[1].dump());
        e.next = key_text(t[1]);
        e.reward = number(t[2], ep, "reward");
        if (t.size() == 4) {
          if (!t[3].is_boolean()) throw InputError(ep, "terminated must be true or false, got " + t[3].dump());
          e.terminated = t[3].get<bool>();
        }
        if (e.p.value > 0) (e.terminated ? entered_terminal : entered_running).emplace(e.next, ep);
        entries.push_back(std::move(e));
      }
    }
  }
  for (const auto& [s, where] : entered_terminal)
    if (auto it = entered_running.find(s); it != entered_running.end())
      throw InputError(it->second,
                       "state '" + s + "' is entered here with terminated = false but at " + where +
                           " with terminated = true; olc cannot make it absorbing for one and not the other");
  std::set<std::string> state_set;
  for (const auto& [s, row] : table) state_set.insert(s);
  for (const auto& [s, where] : entered_running)
    if (!state_set.count(s)) throw InputError(where, "next state '" + s + "' has no entry in P");
  for (const auto& [s, where] : entered_terminal) state_set.insert(s);

  ImportedModel model;
  auto& mdp = model.mdp;
  mdp = make_mdp(ordered_names(state_set), ordered_names(action_set), gamma);
  auto state_index = [&](const std::string& s) { return find_by_name_or_index(mdp.state_names, s); };
  for (int x = 0; x < mdp.num_states(); ++x) {
    const std::string& s = mdp.state_names[static_cast<std::size_t>(x)];
    if (entered_terminal.count(s)) {  // absorbing: a self-loop on every action, reward 0
      for (int u = 0; u < mdp.num_actions(); ++u) set_transition(mdp, x, u, x, Rational(1));
      continue;
    }
    bool any = false;
    for (int u = 0; u < mdp.num_actions(); ++u) {
      const std::string& a = mdp.action_names[static_cast<std::size_t>(u)];
      auto it = table[s].find(a);
      if (it == table[s].end() || it->second.empty()) continue;  // unavailable here
      std::vector<WrittenNumber> written;
      for (const auto& e : it->second) written.push_back(e.p);
      auto p = exact_distribution(written, rules, name + ": P." + s + "." + a);
      Rational reward(0);
      for (std::size_t i = 0; i < p.size(); ++i) {
        reward += p[i] * it->second[i].reward.value;
        set_transition(mdp, x, u, state_index(it->second[i].next), p[i]);
      }
      set_reward(mdp, x, u, reward);
      any = any || mdp.available(x, u);
    }
    if (!any) throw InputError(name + ": P." + s, "state '" + s + "' has no action with a transition");
  }
  return model;
}

}  // namespace olc
