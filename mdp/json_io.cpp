#include "mdp/json_io.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace olc {
namespace {

using json = nlohmann::json;

// SAX handler building a DOM in which every non-integer number keeps its
// source text (as a string), so "0.1" and 0.1 both mean exactly 1/10.
class ExactDomBuilder {
 public:
  json root;
  std::string error;

  bool null() { return put(json(nullptr)); }
  bool boolean(bool b) { return put(json(b)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t, const std::string& text) { return put(json(text)); }
  bool string(std::string& s) { return put(json(s)); }
  bool binary(json::binary_t&) { return put(json(nullptr)); }
  bool start_object(std::size_t) {
    if (!put(json::object())) return false;
    stack_.push_back(last_);
    return true;
  }
  bool key(std::string& k) {
    json* object = stack_.back();
    if (object->contains(k)) {
      error = "duplicate key \"" + k + "\"";
      return false;
    }
    key_ = k;
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    if (!put(json::array())) return false;
    stack_.push_back(last_);
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    error_position = position;
    error = ex.what();
    return false;
  }
  std::size_t error_position = 0;

 private:
  bool put(json value) {
    if (stack_.empty()) {
      root = std::move(value);
      last_ = &root;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(value));
      last_ = &stack_.back()->back();
    } else {
      last_ = &((*stack_.back())[key_] = std::move(value));
    }
    return true;
  }
  std::vector<json*> stack_;
  json* last_ = nullptr;
  std::string key_;
};

std::string short_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

class Reader {
 public:
  explicit Reader(const ReadOptions& options) : options_(options) {}

  Instance<Rational> read(const json& root) {
    expect_object(root, "$");
    allowed_keys(root, "",
                 {"format", "name", "description", "gamma", "h", "n", "states", "actions", "terminal", "transitions",
                  "rewards", "data", "data_star"});
    if (root.contains("format") && root["format"] != "olc-mdp/1")
      throw InputError("format", "unknown format " + root["format"].dump() + "; this version reads \"olc-mdp/1\"");
    Instance<Rational> instance;
    auto& mdp = instance.mdp;
    mdp.state_names = names(required(root, "states", ""), "states");
    mdp.action_names = names(required(root, "actions", ""), "actions");
    for (std::size_t i = 0; i < mdp.state_names.size(); ++i) state_index_[mdp.state_names[i]] = static_cast<int>(i);
    for (std::size_t i = 0; i < mdp.action_names.size(); ++i) action_index_[mdp.action_names[i]] = static_cast<int>(i);
    mdp.gamma = number(required(root, "gamma", ""), "gamma");
    if (mdp.gamma < 0 || mdp.gamma >= 1)
      throw InputError("gamma", "gamma must be in [0, 1), got " + to_text(mdp.gamma));
    instance.h = whole_number(required(root, "h", ""), "h");
    if (instance.h < 1)
      throw InputError("h", "the chunk length h must be at least 1, got " + std::to_string(instance.h));
    instance.n = root.contains("n") ? whole_number(root["n"], "n") : instance.h;
    if (instance.n < 1)
      throw InputError("n", "the n-step length n must be at least 1, got " + std::to_string(instance.n));
    length_ = instance.segment_length();
    if (root.contains("terminal")) read_terminal(root["terminal"], mdp);
    read_transitions(required(root, "transitions", ""), mdp);
    if (root.contains("rewards")) read_rewards(root["rewards"], mdp);
    mdp_ = &mdp;
    instance.data = read_data(required(root, "data", ""), "data");
    if (root.contains("data_star")) instance.data_star = read_data(root["data_star"], "data_star");
    return instance;
  }

 private:
  const ReadOptions& options_;
  std::map<std::string, int> state_index_, action_index_;
  int length_ = 1;
  const Mdp<Rational>* mdp_ = nullptr;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

  static void expect_object(const json& j, const std::string& path) {
    if (!j.is_object()) throw InputError(path, "expected an object, got " + std::string(j.type_name()));
  }
  static void expect_array(const json& j, const std::string& path) {
    if (!j.is_array()) throw InputError(path, "expected an array, got " + std::string(j.type_name()));
  }
  static const json& required(const json& object, const std::string& key, const std::string& path) {
    if (!object.contains(key)) throw InputError(join(path, key), "missing required field \"" + key + "\"");
    return object[key];
  }
  static void allowed_keys(const json& object, const std::string& path, std::initializer_list<const char*> keys) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        throw InputError(join(path, it.key()), "unknown field \"" + it.key() + "\" (expected one of: " + list + ")");
      }
    }
  }

  static Rational number(const json& j, const std::string& path) {
    std::string text;
    if (j.is_number_integer())
      text = j.dump();
    else if (j.is_string())
      text = j.get<std::string>();
    else
      throw InputError(path,
                       "expected a number (or a string like \"1/3\" or \"0.1\"), got " + std::string(j.type_name()));
    auto q = parse_rational(text);
    if (!q) throw InputError(path, "\"" + text + "\" is not a finite number (write p/q, a decimal, or an integer)");
    return *q;
  }
  static int whole_number(const json& j, const std::string& path) {
    if (!j.is_number_integer()) throw InputError(path, "expected a whole number, got " + j.dump());
    auto v = j.get<long long>();
    if (v > 1000000 || v < -1000000) throw InputError(path, "whole number " + j.dump() + " is out of range");
    return static_cast<int>(v);
  }
  static bool flag(const json& object, const std::string& key, const std::string& path, bool fallback) {
    if (!object.contains(key)) return fallback;
    if (!object[key].is_boolean())
      throw InputError(join(path, key), "expected true or false, got " + object[key].dump());
    return object[key].get<bool>();
  }

  static std::vector<std::string> names(const json& j, const std::string& path) {
    expect_array(j, path);
    if (j.empty()) throw InputError(path, "needs at least one name");
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string() || j[i].get<std::string>().empty())
        throw InputError(at(path, i), "expected a non-empty name, got " + j[i].dump());
      if (!seen.insert(j[i].get<std::string>()).second)
        throw InputError(at(path, i), "name " + j[i].dump() + " appears twice");
      out.push_back(j[i].get<std::string>());
    }
    return out;
  }

  int state(const std::string& name, const std::string& path) const {
    auto it = state_index_.find(name);
    if (it == state_index_.end()) throw InputError(path, "unknown state " + in_quotes(name) + " (not in \"states\")");
    return it->second;
  }
  int action(const std::string& name, const std::string& path) const {
    auto it = action_index_.find(name);
    if (it == action_index_.end())
      throw InputError(path, "unknown action " + in_quotes(name) + " (not in \"actions\")");
    return it->second;
  }
  int state(const json& j, const std::string& path) const {
    if (!j.is_string()) throw InputError(path, "expected a state name, got " + j.dump());
    return state(j.get<std::string>(), path);
  }
  int action(const json& j, const std::string& path) const {
    if (!j.is_string()) throw InputError(path, "expected an action name, got " + j.dump());
    return action(j.get<std::string>(), path);
  }

  Rational probability(const json& j, const std::string& path) const {
    Rational p = number(j, path);
    if (p < 0) throw InputError(path, "probability " + to_text(p) + " is negative");
    if (p > 1) throw InputError(path, "probability " + to_text(p) + " is greater than 1");
    return p;
  }
  void check_sum(const Rational& sum, const std::string& path, const std::string& what) const {
    if (abs_value(sum - 1) > options_.sum_tolerance)
      throw InputError(path, what + " sum to " + to_text(sum) + " (" + to_text(to_double(sum)) + "), not 1" +
                                 (options_.sum_tolerance == 0
                                      ? std::string(" (exact mode: sums must be exactly 1)")
                                      : " (tolerance " + short_number(to_double(options_.sum_tolerance)) + ")"));
  }

  // {name: probability}, summing to 1.
  template <class Index>
  std::map<int, Rational> distribution(const json& j, const std::string& path, Index index,
                                       const std::string& what) const {
    expect_object(j, path);
    std::map<int, Rational> out;
    Rational sum(0);
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string p = join(path, it.key());
      int i = index(it.key(), p);
      Rational q = probability(it.value(), p);
      sum += q;
      if (q != 0) out[i] = q;
    }
    check_sum(sum, path, what);
    return out;
  }

  // "terminal": [state, ...]: absorbing with reward 0 under every action.
  void read_terminal(const json& j, Mdp<Rational>& mdp) {
    expect_array(j, "terminal");
    mdp.terminal.assign(mdp.state_names.size(), 0);
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string path = at("terminal", i);
      if (!j[i].is_string()) throw InputError(path, "must be a state name");
      const int x = state(j[i].get<std::string>(), path);
      if (mdp.terminal[static_cast<std::size_t>(x)])
        throw InputError(path, "state " + in_quotes(j[i].get<std::string>()) + " is listed twice");
      mdp.terminal[static_cast<std::size_t>(x)] = 1;
    }
  }

  void read_transitions(const json& j, Mdp<Rational>& mdp) {
    expect_object(j, "transitions");
    mdp.transitions.assign(mdp.state_names.size() * mdp.action_names.size(), {});
    mdp.rewards.assign(mdp.transitions.size(), Rational(0));
    for (int x = 0; x < mdp.num_states(); ++x)
      if (mdp.is_terminal(x))
        for (int u = 0; u < mdp.num_actions(); ++u) mdp.transitions[mdp.index(x, u)].push_back({x, Rational(1)});
    for (auto s = j.begin(); s != j.end(); ++s) {
      std::string sp = join("transitions", s.key());
      int x = state(s.key(), sp);
      if (mdp.is_terminal(x))
        throw InputError(sp, "state " + in_quotes(s.key()) +
                                 " is terminal: it takes no transitions (it is absorbing with reward 0)");
      expect_object(s.value(), sp);
      for (auto a = s.value().begin(); a != s.value().end(); ++a) {
        std::string ap = join(sp, a.key());
        int u = action(a.key(), ap);
        auto next = distribution(
            a.value(), ap, [&](const std::string& name, const std::string& p) { return state(name, p); },
            "next-state probabilities");
        for (const auto& [y, p] : next) mdp.transitions[mdp.index(x, u)].push_back({y, p});
      }
    }
    for (int x = 0; x < mdp.num_states(); ++x) {
      bool any = false;
      for (int u = 0; u < mdp.num_actions(); ++u) any = any || mdp.available(x, u);
      if (!any)
        throw InputError(join("transitions", mdp.state_names[static_cast<std::size_t>(x)]),
                         "state " + in_quotes(mdp.state_names[static_cast<std::size_t>(x)]) +
                             " has no available action (give it at least one in \"transitions\")");
    }
  }

  void read_rewards(const json& j, Mdp<Rational>& mdp) const {
    expect_object(j, "rewards");
    for (auto s = j.begin(); s != j.end(); ++s) {
      std::string sp = join("rewards", s.key());
      int x = state(s.key(), sp);
      if (mdp.is_terminal(x)) throw InputError(sp, "state " + in_quotes(s.key()) + " is terminal: its reward is 0");
      expect_object(s.value(), sp);
      for (auto a = s.value().begin(); a != s.value().end(); ++a) {
        std::string ap = join(sp, a.key());
        int u = action(a.key(), ap);
        if (!mdp.available(x, u))
          throw InputError(ap, "reward for action " + in_quotes(a.key()) + ", which is unavailable at state " +
                                   in_quotes(s.key()) + " (it has no transitions there)");
        mdp.rewards[mdp.index(x, u)] = number(a.value(), ap);
      }
    }
  }

  ActionDistribution<Rational> action_distribution(const json& j, const std::string& path, int x) const {
    auto d = distribution(
        j, path, [&](const std::string& name, const std::string& p) { return action(name, p); },
        "action probabilities");
    ActionDistribution<Rational> out;
    for (const auto& [u, p] : d) {
      if (!mdp_->available(x, u))
        throw InputError(join(path, mdp_->action_names[static_cast<std::size_t>(u)]),
                         "the policy uses action " + in_quotes(mdp_->action_names[static_cast<std::size_t>(u)]) +
                             ", which is unavailable at state " +
                             in_quotes(mdp_->state_names[static_cast<std::size_t>(x)]));
      out.push_back({u, p});
    }
    return out;
  }

  StepPolicy<Rational> step_policy(const json& j, const std::string& path) const {
    expect_object(j, path);
    StepPolicy<Rational> policy;
    policy.at_state.resize(static_cast<std::size_t>(mdp_->num_states()));
    for (auto s = j.begin(); s != j.end(); ++s) {
      std::string sp = join(path, s.key());
      int x = state(s.key(), sp);
      policy.at_state[static_cast<std::size_t>(x)] = action_distribution(s.value(), sp, x);
    }
    return policy;
  }

  std::vector<int> action_sequence(const json& j, const std::string& path) const {
    expect_array(j, path);
    std::vector<int> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(action(j[i], at(path, i)));
    return out;
  }

  // A state/action sequence whose every step is possible under T (assumption:data).
  Segment<Rational> sequence(const json& j, const std::string& path, bool episode) const {
    expect_object(j, path);
    allowed_keys(j, path, {"states", "actions", "weight"});
    Segment<Rational> seg;
    const json& states = required(j, "states", path);
    expect_array(states, join(path, "states"));
    for (std::size_t i = 0; i < states.size(); ++i) seg.states.push_back(state(states[i], at(join(path, "states"), i)));
    seg.actions = action_sequence(required(j, "actions", path), join(path, "actions"));
    seg.weight = j.contains("weight") ? number(j["weight"], join(path, "weight")) : Rational(1);
    if (seg.weight < 0) throw InputError(join(path, "weight"), "weight " + to_text(seg.weight) + " is negative");
    if (seg.states.size() != seg.actions.size() + 1)
      throw InputError(path, "has " + std::to_string(seg.states.size()) + " states and " +
                                 std::to_string(seg.actions.size()) + " actions; it needs one state more than actions");
    std::size_t need = static_cast<std::size_t>(length_);
    if (episode ? seg.actions.size() < need : seg.actions.size() != need)
      throw InputError(join(path, "actions"), std::string(episode ? "episode" : "segment") + " has " +
                                                  std::to_string(seg.actions.size()) + " actions; " +
                                                  (episode ? "at least " : "exactly ") + std::to_string(need) +
                                                  " are needed (max(h, n) = " + std::to_string(need) + ")");
    for (std::size_t k = 0; k < seg.actions.size(); ++k) {
      int x = seg.states[k], u = seg.actions[k], y = seg.states[k + 1];
      std::string sp = at(join(path, "actions"), k);
      if (!mdp_->available(x, u))
        throw InputError(sp, "action " + in_quotes(mdp_->action_names[static_cast<std::size_t>(u)]) +
                                 " is unavailable at state " +
                                 in_quotes(mdp_->state_names[static_cast<std::size_t>(x)]));
      if (mdp_->transition_probability(x, u, y) == 0)
        throw InputError(sp, "step " + std::to_string(k) + " goes " +
                                 in_quotes(mdp_->state_names[static_cast<std::size_t>(x)]) + " --" +
                                 mdp_->action_names[static_cast<std::size_t>(u)] + "--> " +
                                 in_quotes(mdp_->state_names[static_cast<std::size_t>(y)]) +
                                 ", which has probability 0 under T (assumption:data: data obeys the dynamics)");
    }
    return seg;
  }

  Component<Rational> empirical_component(std::vector<Segment<Rational>> segments, const std::string& path,
                                          const std::string& name) const {
    Component<Rational> c;
    c.name = name;
    c.json_path = path;
    c.weight = 1;
    Rational total(0);
    for (const auto& seg : segments) total += seg.weight;
    if (total == 0) throw InputError(path, "the weights add up to 0: no data");
    for (const auto& seg : segments)
      if (seg.weight != 0) add_start(c.start, seg.states[0], seg.weight / total);
    EmpiricalBehaviour<Rational> b;
    b.segments = std::move(segments);
    b.index_by_start();
    c.behaviour = std::move(b);
    return c;
  }
  static void add_start(std::map<int, Rational>& d, int s, const Rational& p) { d[s] += p; }

  DataDistribution<Rational> read_data(const json& j, const std::string& path) const {
    expect_object(j, path);
    allowed_keys(j, path, {"components", "segments", "episodes"});
    if (j.size() != 1) throw InputError(path, "needs exactly one of \"components\", \"segments\", \"episodes\"");
    DataDistribution<Rational> data;
    data.json_path = path;
    if (j.contains("segments") || j.contains("episodes")) {
      bool episodes = j.contains("episodes");
      std::string list_path = join(path, episodes ? "episodes" : "segments");
      const json& list = j[episodes ? "episodes" : "segments"];
      expect_array(list, list_path);
      if (list.empty()) throw InputError(list_path, "is empty: no data");
      std::vector<Segment<Rational>> segments;
      for (std::size_t i = 0; i < list.size(); ++i) {
        auto seq = sequence(list[i], at(list_path, i), episodes);
        if (!episodes) {
          segments.push_back(std::move(seq));
          continue;
        }
        // Sliding window: every start t with t + L <= length of the episode.
        for (std::size_t t = 0; t + static_cast<std::size_t>(length_) <= seq.actions.size(); ++t) {
          Segment<Rational> cut;
          cut.states.assign(seq.states.begin() + static_cast<long>(t),
                            seq.states.begin() + static_cast<long>(t) + length_ + 1);
          cut.actions.assign(seq.actions.begin() + static_cast<long>(t),
                             seq.actions.begin() + static_cast<long>(t) + length_);
          cut.weight = seq.weight;
          segments.push_back(std::move(cut));
        }
      }
      data.components.push_back(
          empirical_component(std::move(segments), list_path, episodes ? "episodes" : "segments"));
      return data;
    }
    const json& list = j["components"];
    std::string list_path = join(path, "components");
    expect_array(list, list_path);
    if (list.empty()) throw InputError(list_path, "is empty: no data");
    Rational total(0);
    for (std::size_t i = 0; i < list.size(); ++i) {
      data.components.push_back(component(list[i], at(list_path, i), i));
      total += data.components.back().weight;
    }
    check_sum(total, list_path, "component weights");
    return data;
  }

  Component<Rational> component(const json& j, const std::string& path, std::size_t index) const {
    expect_object(j, path);
    allowed_keys(j, path, {"name", "weight", "start", "optimal", "open_loop", "policy", "policy_steps", "chunks"});
    Component<Rational> c;
    c.json_path = path;
    c.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>()
                                                         : "component " + std::to_string(index);
    c.weight = probability(required(j, "weight", path), join(path, "weight"));
    c.start = distribution(
        required(j, "start", path), join(path, "start"),
        [&](const std::string& name, const std::string& p) { return state(name, p); }, "start probabilities");
    c.optimal = flag(j, "optimal", path, false);
    int kinds = static_cast<int>(j.contains("policy")) + static_cast<int>(j.contains("policy_steps")) +
                static_cast<int>(j.contains("chunks"));
    if (kinds != 1)
      throw InputError(path,
                       "a component needs exactly one of \"policy\" (stationary), \"policy_steps\" (indexed by "
                       "the step in the segment) or \"chunks\" (open-loop)");
    if (j.contains("chunks")) {
      c.open_loop = flag(j, "open_loop", path, true);
      if (!c.open_loop)
        throw InputError(join(path, "open_loop"),
                         "a component given by \"chunks\" is open-loop; drop \"open_loop\": false");
      c.behaviour = open_loop_behaviour(j["chunks"], join(path, "chunks"), c.start);
    } else {
      c.open_loop = flag(j, "open_loop", path, false);
      if (c.open_loop)
        throw InputError(join(path, "open_loop"),
                         "\"open_loop\": true needs the behaviour given as \"chunks\" (a distribution over whole "
                         "action sequences per start state)");
      MarkovBehaviour<Rational> b;
      if (j.contains("policy")) {
        b.steps.push_back(step_policy(j["policy"], join(path, "policy")));
      } else {
        const json& steps = j["policy_steps"];
        std::string sp = join(path, "policy_steps");
        expect_array(steps, sp);
        if (steps.empty()) throw InputError(sp, "needs at least one step");
        for (std::size_t k = 0; k < steps.size(); ++k) b.steps.push_back(step_policy(steps[k], at(sp, k)));
      }
      c.behaviour = std::move(b);
    }
    return c;
  }

  OpenLoopBehaviour<Rational> open_loop_behaviour(const json& j, const std::string& path,
                                                  const std::map<int, Rational>& start) const {
    expect_object(j, path);
    OpenLoopBehaviour<Rational> b;
    b.chunks_at.resize(static_cast<std::size_t>(mdp_->num_states()));
    for (auto s = j.begin(); s != j.end(); ++s) {
      std::string sp = join(path, s.key());
      int x = state(s.key(), sp);
      expect_array(s.value(), sp);
      Rational sum(0);
      for (std::size_t i = 0; i < s.value().size(); ++i) {
        std::string cp = at(sp, i);
        const json& chunk = s.value()[i];
        expect_object(chunk, cp);
        allowed_keys(chunk, cp, {"actions", "p"});
        WeightedChunk<Rational> wc;
        wc.actions = action_sequence(required(chunk, "actions", cp), join(cp, "actions"));
        if (wc.actions.size() != static_cast<std::size_t>(length_))
          throw InputError(join(cp, "actions"), "chunk has " + std::to_string(wc.actions.size()) +
                                                    " actions; exactly max(h, n) = " + std::to_string(length_) +
                                                    " are needed");
        wc.probability = probability(required(chunk, "p", cp), join(cp, "p"));
        sum += wc.probability;
        b.chunks_at[static_cast<std::size_t>(x)].push_back(std::move(wc));
      }
      check_sum(sum, sp, "chunk probabilities");
    }
    for (const auto& [x, p] : start)
      if (b.chunks_at[static_cast<std::size_t>(x)].empty())
        throw InputError(join(path, mdp_->state_names[static_cast<std::size_t>(x)]),
                         "no chunks for start state " + in_quotes(mdp_->state_names[static_cast<std::size_t>(x)]) +
                             ", which the component starts in");
    return b;
  }
};

std::pair<int, int> line_and_column(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return {line, column};
}

}  // namespace

nlohmann::json parse_exact_json(const std::string& text) {
  ExactDomBuilder builder;
  bool ok = json::sax_parse(text, &builder);
  if (!ok) {
    auto [line, column] = line_and_column(text, builder.error_position);
    std::string message = builder.error;
    if (auto pos = message.find("parse error"); pos != std::string::npos) message = message.substr(pos);
    throw InputError(
        "$", "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + message);
  }
  return std::move(builder.root);
}

Instance<Rational> read_instance_string(const std::string& text, const ReadOptions& options) {
  Reader reader(options);
  return reader.read(parse_exact_json(text));
}

Instance<Rational> read_instance(std::istream& in, const ReadOptions& options) {
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_instance_string(text, options);
}

Instance<Rational> read_instance_file(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("$", "cannot open file '" + path + "'");
  return read_instance(in, options);
}

}  // namespace olc

namespace olc {
namespace {

nlohmann::ordered_json data_json(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data) {
  using ojson = nlohmann::ordered_json;
  auto state = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto action = [&](int a) { return mdp.action_names[static_cast<std::size_t>(a)]; };
  auto actions = [&](const std::vector<int>& seq) {
    ojson out = ojson::array();
    for (int a : seq) out.push_back(action(a));
    return out;
  };
  if (data.components.size() == 1 &&
      std::holds_alternative<EmpiricalBehaviour<Rational>>(data.components[0].behaviour)) {
    ojson segments = ojson::array();
    for (const auto& seg : std::get<EmpiricalBehaviour<Rational>>(data.components[0].behaviour).segments) {
      ojson states = ojson::array();
      for (int s : seg.states) states.push_back(state(s));
      segments.push_back({{"states", states}, {"actions", actions(seg.actions)}, {"weight", to_text(seg.weight)}});
    }
    return {{"segments", segments}};
  }
  ojson components = ojson::array();
  for (const auto& c : data.components) {
    ojson out;
    out["name"] = c.name;
    out["weight"] = to_text(c.weight);
    ojson start = ojson::object();
    for (const auto& [s, p] : c.start) start[state(s)] = to_text(p);
    out["start"] = start;
    if (c.optimal) out["optimal"] = true;
    auto policy_json = [&](const StepPolicy<Rational>& policy) {
      ojson p = ojson::object();
      for (std::size_t s = 0; s < policy.at_state.size(); ++s) {
        if (policy.at_state[s].empty()) continue;
        ojson row = ojson::object();
        for (const auto& [a, q] : policy.at_state[s]) row[action(a)] = to_text(q);
        p[state(static_cast<int>(s))] = row;
      }
      return p;
    };
    if (const auto* m = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour)) {
      if (m->steps.size() == 1) {
        out["policy"] = policy_json(m->steps[0]);
      } else {
        ojson steps = ojson::array();
        for (const auto& step : m->steps) steps.push_back(policy_json(step));
        out["policy_steps"] = steps;
      }
    } else if (const auto* o = std::get_if<OpenLoopBehaviour<Rational>>(&c.behaviour)) {
      out["open_loop"] = true;
      ojson chunks = ojson::object();
      for (std::size_t s = 0; s < o->chunks_at.size(); ++s) {
        if (o->chunks_at[s].empty()) continue;
        ojson list = ojson::array();
        for (const auto& chunk : o->chunks_at[s])
          list.push_back({{"actions", actions(chunk.actions)}, {"p", to_text(chunk.probability)}});
        chunks[state(static_cast<int>(s))] = list;
      }
      out["chunks"] = chunks;
    } else {
      throw std::invalid_argument("explicit segments mixed with other components cannot be written in olc-mdp/1");
    }
    components.push_back(out);
  }
  return {{"components", components}};
}

}  // namespace

std::string write_instance_json(const Instance<Rational>& instance) {
  using ojson = nlohmann::ordered_json;
  const auto& mdp = instance.mdp;
  ojson out;
  out["format"] = "olc-mdp/1";
  out["gamma"] = to_text(mdp.gamma);
  out["h"] = instance.h;
  out["n"] = instance.n;
  out["states"] = mdp.state_names;
  out["actions"] = mdp.action_names;
  ojson terminal = ojson::array();
  for (int s = 0; s < mdp.num_states(); ++s)
    if (mdp.is_terminal(s)) terminal.push_back(mdp.state_names[static_cast<std::size_t>(s)]);
  if (!terminal.empty()) out["terminal"] = terminal;
  ojson transitions = ojson::object(), rewards = ojson::object();
  for (int s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    ojson row = ojson::object(), reward_row = ojson::object();
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      ojson next = ojson::object();
      for (const auto& t : mdp.next(s, a))
        next[mdp.state_names[static_cast<std::size_t>(t.next)]] = to_text(t.probability);
      row[mdp.action_names[static_cast<std::size_t>(a)]] = next;
      if (mdp.reward(s, a) != 0) reward_row[mdp.action_names[static_cast<std::size_t>(a)]] = to_text(mdp.reward(s, a));
    }
    transitions[mdp.state_names[static_cast<std::size_t>(s)]] = row;
    if (!reward_row.empty()) rewards[mdp.state_names[static_cast<std::size_t>(s)]] = reward_row;
  }
  out["transitions"] = transitions;
  out["rewards"] = rewards;
  out["data"] = data_json(mdp, instance.data);
  if (instance.data_star) out["data_star"] = data_json(mdp, *instance.data_star);
  return out.dump(2) + "\n";
}

}  // namespace olc
