#include "mdp/json_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mdp/text.hpp"

namespace olc {
namespace {

using json = nlohmann::json;

// Number literals with a fraction or an exponent keep their source text, so
// "0.1" and 0.1 both mean exactly 1/10. They are stored as binary values of
// this subtype (JSON text never yields binary values), which keeps them apart
// from strings: "h": 2.0 is a number, not the string "2.0".
constexpr std::uint8_t number_text_subtype = 1;

bool is_number_text(const json& j) {
  return j.is_binary() && j.get_binary().has_subtype() && j.get_binary().subtype() == number_text_subtype;
}
std::string number_text(const json& j) {
  const auto& bytes = j.get_binary();
  return std::string(bytes.begin(), bytes.end());
}

// JSON paths as messages show them ("" is the root, shown as "$"); keys are
// escaped and shortened, so a path is one bounded line.
std::string join(const std::string& path, const std::string& key) {
  std::string k = shortened(key, 60);
  return path.empty() ? k : path + "." + k;
}
std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }
std::string root_or(const std::string& path) { return path.empty() ? "$" : path; }

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A value in a few words, bounded and on one line. Never json::dump: it
// recurses (deep input overflows the stack) and echoes the whole value.
std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "the number " + j.dump();
    case json::value_t::binary:
      return "the number " + shortened(number_text(j));
    case json::value_t::string:
      return "the string \"" + shortened(j.get_ref<const std::string&>()) + "\"";
    case json::value_t::array:
      return j.empty() ? "an empty array" : "an array of " + plural(j.size(), "element", "elements");
    case json::value_t::object:
      return j.empty() ? "an empty object" : "an object of " + plural(j.size(), "field", "fields");
    default:
      return j.type_name();
  }
}

std::string shown(const Rational& q) { return shortened(to_text(q)); }

// Said once, after the message that states the limit.
std::string raise_hint(const char* option) { return std::string(" (raise the limit with ") + option + ")"; }

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

// -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)? exactly.
bool is_json_number(std::string_view t) {
  std::size_t i = 0;
  auto digits = [&] {
    std::size_t from = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    return i > from;
  };
  if (i < t.size() && t[i] == '-') ++i;
  if (i < t.size() && t[i] == '0')
    ++i;
  else if (!digits())
    return false;
  if (i < t.size() && t[i] == '.' && (++i, !digits())) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}

// The parser converts non-integer literals (and integers past 64 bits) with
// strtod and fails on 1e999 as an overflow, though the value is finite and
// exact. So each such literal is moved to `literals` and replaced by "0e0"
// padded with spaces to its length: positions in messages stay the same.
std::string mask_number_literals(const std::string& text, std::vector<std::string>& literals) {
  std::string out = text;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (in_string) {
      i += c == '\\' ? 2 : 1;
      in_string = c != '"';
      continue;
    }
    if (c == '"') {
      in_string = true;
      ++i;
      continue;
    }
    if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                 std::string_view("+-.eE").find(text[end]) != std::string_view::npos))
      ++end;
    const std::string_view token(text.data() + i, end - i);
    const bool fractional = token.find_first_of(".eE") != std::string_view::npos;
    if (is_json_number(token) && (fractional || token.size() > 18)) {
      literals.emplace_back(token);
      out.replace(i, token.size(), "0e0" + std::string(token.size() - 3, ' '));
    }
    i = end;
  }
  return out;
}

// SAX handler building the DOM. It stops at a duplicate key and at nesting
// past the limit, naming the JSON path, so no deep DOM is ever built.
class ExactDomBuilder {
 public:
  ExactDomBuilder(int max_depth, std::vector<std::string> literals)
      : max_depth_(max_depth), literals_(std::move(literals)) {}
  json root;
  // A stop by the handler (duplicate key, too deep): where and why.
  std::string error_path, error;
  // Malformed JSON: the parser's message and byte position.
  bool syntax_error = false;
  std::size_t error_position = 0;

  bool null() { return put(json(nullptr)); }
  bool boolean(bool b) { return put(json(b)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t, const std::string& masked) {
    const std::string& text = next_literal_ < literals_.size() ? literals_[next_literal_++] : masked;
    return put(json::binary(json::binary_t::container_type(text.begin(), text.end()), number_text_subtype));
  }
  bool string(std::string& s) { return put(json(std::move(s))); }
  bool binary(json::binary_t&) { return put(json(nullptr)); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool key(std::string& k) {
    if (stack_.back()->contains(k)) return stop(join(container_path(), k), "duplicate key \"" + shortened(k) + "\"");
    keys_.back() = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    syntax_error = true;
    error_position = position;
    error = ex.what();
    return false;
  }

 private:
  bool put(json value) {
    if (stack_.empty()) {
      root = std::move(value);
      last_ = &root;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(value));
      last_ = &stack_.back()->back();
    } else {
      last_ = &((*stack_.back())[keys_.back()] = std::move(value));
    }
    return true;
  }
  bool open(json container) {
    if (static_cast<long long>(stack_.size()) >= max_depth_)
      return stop(next_path(), "nested deeper than " + std::to_string(max_depth_) + " levels of arrays and objects" +
                                   raise_hint("--max-depth"));
    put(std::move(container));
    stack_.push_back(last_);
    keys_.emplace_back();
    return true;
  }
  bool close() {
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }
  bool stop(std::string path, std::string why) {
    error_path = std::move(path);
    error = std::move(why);
    return false;
  }
  // The path of the open container: each level's child is the value under
  // its last key, or its last element.
  std::string container_path() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i)
      path = stack_[i]->is_array() ? at(path, stack_[i]->size() - 1) : join(path, keys_[i]);
    return path;
  }
  // The path of the value about to be added.
  std::string next_path() const {
    if (stack_.empty()) return "";
    return stack_.back()->is_array() ? at(container_path(), stack_.back()->size())
                                     : join(container_path(), keys_.back());
  }
  int max_depth_;
  std::vector<std::string> literals_;  // the masked number literals, in order
  std::size_t next_literal_ = 0;
  std::vector<json*> stack_;
  std::vector<std::string> keys_;  // per open container: its last key
  json* last_ = nullptr;
};

std::string short_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

class Reader {
 public:
  explicit Reader(const ReadOptions& options) : options_(options) {}

  Instance<Rational> read(const json& root) {
    expect_object(root, "");
    allowed_keys(root, "",
                 {"format", "name", "description", "gamma", "h", "n", "states", "actions", "terminal", "transitions",
                  "rewards", "data", "data_star"});
    if (root.contains("format") && root["format"] != "olc-mdp/1")
      throw InputError("format", "unknown format " + describe(root["format"]) + "; this version reads \"olc-mdp/1\"");
    Instance<Rational> instance;
    auto& mdp = instance.mdp;
    mdp.state_names = names(required(root, "states", ""), "states", options_.max_states, "--max-states");
    mdp.action_names = names(required(root, "actions", ""), "actions", options_.max_actions, "--max-actions");
    // T and r are dense over states x actions: refuse before allocating them.
    const std::uint64_t pairs = saturating_product(mdp.state_names.size(), mdp.action_names.size());
    if (pairs > options_.max_state_actions)
      throw InputError("actions", std::to_string(mdp.state_names.size()) + " states x " +
                                      std::to_string(mdp.action_names.size()) + " actions = " + std::to_string(pairs) +
                                      " state-action pairs, more than " + std::to_string(options_.max_state_actions) +
                                      raise_hint("--max-state-actions"));
    for (std::size_t i = 0; i < mdp.state_names.size(); ++i) state_index_[mdp.state_names[i]] = static_cast<int>(i);
    for (std::size_t i = 0; i < mdp.action_names.size(); ++i) action_index_[mdp.action_names[i]] = static_cast<int>(i);
    mdp.gamma = number(required(root, "gamma", ""), "gamma");
    if (mdp.gamma < 0 || mdp.gamma >= 1) throw InputError("gamma", "gamma must be in [0, 1), got " + shown(mdp.gamma));
    instance.h = length(required(root, "h", ""), "h", "the chunk length h", options_.max_h, "--max-h");
    instance.n =
        root.contains("n") ? length(root["n"], "n", "the n-step length n", options_.max_n, "--max-n") : instance.h;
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
  std::unordered_map<std::string, int> state_index_, action_index_;
  int length_ = 1;
  const Mdp<Rational>* mdp_ = nullptr;
  std::uint64_t transitions_ = 0;
  mutable std::uint64_t data_entries_ = 0;  // charged by the const readers of the data

  static void expect_object(const json& j, const std::string& path) {
    if (!j.is_object()) throw InputError(root_or(path), "expected an object, got " + describe(j));
  }
  static void expect_array(const json& j, const std::string& path) {
    if (!j.is_array()) throw InputError(root_or(path), "expected an array, got " + describe(j));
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
        throw InputError(join(path, it.key()),
                         "unknown field \"" + shortened(it.key()) + "\" (expected one of: " + list + ")");
      }
    }
  }

  // Refuses a number whose exact value would be huge before building it
  // (10^999999 alone costs a megabit): the digits of each integer, |exponent|.
  void check_number_size(const std::string& text, const std::string& path) const {
    std::uint64_t digits = 0;
    std::size_t i = 0;
    for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
      if (text[i] == '/') digits = 0;
      if (std::isdigit(static_cast<unsigned char>(text[i])) && ++digits > options_.max_number_digits)
        throw InputError(path, "the number " + shortened(text) + " has more than " +
                                   std::to_string(options_.max_number_digits) + " digits" +
                                   raise_hint("--max-number-digits"));
    }
    std::uint64_t exponent = 0;
    for (; i < text.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(text[i]))) continue;  // the form is parse_rational's to judge
      exponent = exponent > options_.max_exponent ? exponent : exponent * 10 + static_cast<unsigned>(text[i] - '0');
      if (exponent > options_.max_exponent)
        throw InputError(path, "the number " + shortened(text) + " has an exponent beyond +-" +
                                   std::to_string(options_.max_exponent) + raise_hint("--max-exponent"));
    }
  }

  Rational number(const json& j, const std::string& path) const {
    std::string text;
    if (j.is_number_integer())
      text = j.dump();
    else if (is_number_text(j))
      text = number_text(j);
    else if (j.is_string())
      text = j.get<std::string>();
    else
      throw InputError(path, "expected a number (or a string like \"1/3\" or \"0.1\"), got " + describe(j));
    check_number_size(text, path);
    auto q = parse_rational(text);
    if (!q)
      throw InputError(path,
                       "\"" + shortened(text) + "\" is not a finite number (write p/q, a decimal, or an integer)");
    return *q;
  }
  // h and n: a whole number in [1, limit] (2.0 and 2e0 are whole numbers too).
  int length(const json& j, const std::string& path, const std::string& what, std::uint64_t limit,
             const char* option) const {
    if (!j.is_number_integer() && !is_number_text(j))
      throw InputError(path, "expected a whole number, got " + describe(j));
    Rational q = number(j, path);
    if (boost::multiprecision::denominator(q) != 1)
      throw InputError(path, "expected a whole number, got " + describe(j));
    if (q < 1) throw InputError(path, what + " must be at least 1, got " + shown(q));
    limit = std::min<std::uint64_t>(limit, INT_MAX / 2);  // L + 1 and sums of lengths stay ints
    if (q > Rational(limit))
      throw InputError(path, what + " = " + shown(q) + " is above " + std::to_string(limit) + raise_hint(option));
    return static_cast<int>(boost::multiprecision::numerator(q).convert_to<long long>());
  }
  static bool flag(const json& object, const std::string& key, const std::string& path, bool fallback) {
    if (!object.contains(key)) return fallback;
    if (!object[key].is_boolean())
      throw InputError(join(path, key), "expected true or false, got " + describe(object[key]));
    return object[key].get<bool>();
  }

  static std::vector<std::string> names(const json& j, const std::string& path, std::uint64_t limit,
                                        const char* option) {
    expect_array(j, path);
    if (j.empty()) throw InputError(path, "needs at least one name");
    limit = std::min<std::uint64_t>(limit, INT_MAX / 2);  // indices are ints
    if (j.size() > limit)
      throw InputError(path,
                       std::to_string(j.size()) + " names, more than " + std::to_string(limit) + raise_hint(option));
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string() || j[i].get<std::string>().empty())
        throw InputError(at(path, i), "expected a non-empty name, got " + describe(j[i]));
      if (!seen.insert(j[i].get<std::string>()).second)
        throw InputError(at(path, i), "name " + quoted_name(j[i].get<std::string>()) + " appears twice");
      out.push_back(j[i].get<std::string>());
    }
    return out;
  }

  int state(const std::string& name, const std::string& path) const {
    auto it = state_index_.find(name);
    if (it == state_index_.end()) throw InputError(path, "unknown state " + quoted_name(name) + " (not in \"states\")");
    return it->second;
  }
  int action(const std::string& name, const std::string& path) const {
    auto it = action_index_.find(name);
    if (it == action_index_.end())
      throw InputError(path, "unknown action " + quoted_name(name) + " (not in \"actions\")");
    return it->second;
  }
  int state(const json& j, const std::string& path) const {
    if (!j.is_string()) throw InputError(path, "expected a state name, got " + describe(j));
    return state(j.get<std::string>(), path);
  }
  int action(const json& j, const std::string& path) const {
    if (!j.is_string()) throw InputError(path, "expected an action name, got " + describe(j));
    return action(j.get<std::string>(), path);
  }
  std::string state_name(int x) const { return quoted_name(mdp_->state_names[static_cast<std::size_t>(x)]); }
  std::string action_name(int u) const { return quoted_name(mdp_->action_names[static_cast<std::size_t>(u)]); }

  // Counts table entries of the data against --max-data-entries before they are made.
  void charge_data(std::uint64_t entries, const std::string& path, const std::string& what) const {
    if (entries > options_.max_data_entries || data_entries_ > options_.max_data_entries - entries)
      throw InputError(path, what + " take the data past " + std::to_string(options_.max_data_entries) +
                                 " table entries (states per policy step and open-loop component, plus segment "
                                 "states and actions)" +
                                 raise_hint("--max-data-entries"));
    data_entries_ += entries;
  }

  Rational probability(const json& j, const std::string& path) const {
    Rational p = number(j, path);
    if (p < 0) throw InputError(path, "probability " + shown(p) + " is negative");
    if (p > 1) throw InputError(path, "probability " + shown(p) + " is greater than 1");
    return p;
  }
  void check_sum(const Rational& sum, const std::string& path, const std::string& what) const {
    if (abs_value(sum - 1) > options_.sum_tolerance)
      throw InputError(path, what + " sum to " + shown(sum) + " (" + to_text(to_double(sum)) + "), not 1" +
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
      // The entry's path is built only for a message: a bad entry is read
      // again with it (index and probability are pure), so it throws the same
      // error at the same path.
      int i;
      Rational q;
      try {
        i = index(it.key(), path);
        q = probability(it.value(), path);
      } catch (const InputError&) {
        const std::string p = join(path, it.key());
        i = index(it.key(), p);
        q = probability(it.value(), p);
      }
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
        throw InputError(path, "state " + quoted_name(j[i].get<std::string>()) + " is listed twice");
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
        throw InputError(sp, "state " + quoted_name(s.key()) +
                                 " is terminal: it takes no transitions (it is absorbing with reward 0)");
      expect_object(s.value(), sp);
      for (auto a = s.value().begin(); a != s.value().end(); ++a) {
        std::string ap = join(sp, a.key());
        int u = action(a.key(), ap);
        transitions_ += a.value().is_object() ? a.value().size() : 0;
        if (transitions_ > options_.max_transitions)
          throw InputError(ap, "more than " + std::to_string(options_.max_transitions) +
                                   " next-state entries in \"transitions\"" + raise_hint("--max-transitions"));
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
                         "state " + quoted_name(mdp.state_names[static_cast<std::size_t>(x)]) +
                             " has no available action (give it at least one in \"transitions\")");
    }
  }

  void read_rewards(const json& j, Mdp<Rational>& mdp) const {
    expect_object(j, "rewards");
    for (auto s = j.begin(); s != j.end(); ++s) {
      std::string sp = join("rewards", s.key());
      int x = state(s.key(), sp);
      if (mdp.is_terminal(x)) throw InputError(sp, "state " + quoted_name(s.key()) + " is terminal: its reward is 0");
      expect_object(s.value(), sp);
      for (auto a = s.value().begin(); a != s.value().end(); ++a) {
        std::string ap = join(sp, a.key());
        int u = action(a.key(), ap);
        if (!mdp.available(x, u))
          throw InputError(ap, "reward for action " + quoted_name(a.key()) + ", which is unavailable at state " +
                                   quoted_name(s.key()) + " (it has no transitions there)");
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
        throw InputError(
            join(path, mdp_->action_names[static_cast<std::size_t>(u)]),
            "the policy uses action " + action_name(u) + ", which is unavailable at state " + state_name(x));
      out.push_back({u, p});
    }
    return out;
  }

  StepPolicy<Rational> step_policy(const json& j, const std::string& path) const {
    expect_object(j, path);
    charge_data(static_cast<std::uint64_t>(mdp_->num_states()), path, "the policy's table over every state");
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
    if (seg.weight < 0) throw InputError(join(path, "weight"), "weight " + shown(seg.weight) + " is negative");
    if (seg.states.size() != seg.actions.size() + 1)
      throw InputError(path, "has " + std::to_string(seg.states.size()) + " states and " +
                                 std::to_string(seg.actions.size()) + " actions; it needs one state more than actions");
    std::size_t need = static_cast<std::size_t>(length_);
    if (episode ? seg.actions.size() < need : seg.actions.size() != need)
      throw InputError(join(path, "actions"), std::string(episode ? "episode" : "segment") + " has " +
                                                  std::to_string(seg.actions.size()) + " actions; " +
                                                  (episode ? "at least " : "exactly ") + std::to_string(need) +
                                                  " are needed (max(h, n) = " + std::to_string(need) + ")");
    // Each window of an episode is stored whole: L + 1 states and L actions.
    const std::uint64_t windows = episode ? seg.actions.size() - need + 1 : 1;
    charge_data(saturating_product(windows, 2 * need + 1), path,
                episode ? "the episode's " + plural(windows, "window", "windows") : std::string("the segment"));
    for (std::size_t k = 0; k < seg.actions.size(); ++k) {
      int x = seg.states[k], u = seg.actions[k], y = seg.states[k + 1];
      std::string sp = at(join(path, "actions"), k);
      if (!mdp_->available(x, u))
        throw InputError(sp, "action " + action_name(u) + " is unavailable at state " + state_name(x));
      if (mdp_->transition_probability(x, u, y) == 0)
        throw InputError(sp, "step " + std::to_string(k) + " goes " + state_name(x) + " --" +
                                 shortened(mdp_->action_names[static_cast<std::size_t>(u)]) + "--> " + state_name(y) +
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
    charge_data(static_cast<std::uint64_t>(mdp_->num_states()), path, "the chunk table over every state");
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
                         "no chunks for start state " + state_name(x) + ", which the component starts in");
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

// The parser's own words without its prefix, which repeats the position:
// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..." -> "syntax error ...".
std::string parser_detail(const std::string& message) {
  std::string detail = message;
  if (auto pos = detail.find("parse error"); pos != std::string::npos) {
    detail = detail.substr(pos);
    if (auto colon = detail.find(": "); colon != std::string::npos) detail = detail.substr(colon + 2);
  }
  return shortened(detail, 300);
}

InputError too_large(std::uint64_t limit) {
  return InputError("$", "input larger than " + std::to_string(limit) + " bytes" + raise_hint("--max-input-bytes"));
}

// Reads through `read(buffer, size)` (0 at the end) until the end, refusing
// the input as soon as it passes `limit` bytes (/dev/zero never ends).
template <class Read>
std::string read_bounded(Read read, std::uint64_t limit) {
  std::string text;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const std::size_t got = read(buffer.data(), buffer.size());
    if (got == 0) return text;
    if (text.size() + got > limit) throw too_large(limit);
    text.append(buffer.data(), got);
  }
}

}  // namespace

nlohmann::json parse_exact_json(const std::string& text, const ReadOptions& options) {
  if (text.size() > options.max_input_bytes) throw too_large(options.max_input_bytes);
  std::vector<std::string> literals;
  const std::string masked = mask_number_literals(text, literals);
  ExactDomBuilder builder(std::max(options.max_depth, 1), std::move(literals));
  if (!json::sax_parse(masked, &builder)) {
    if (!builder.syntax_error) throw InputError(root_or(builder.error_path), builder.error);
    auto [line, column] = line_and_column(text, builder.error_position);
    throw InputError("$", "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(column) +
                              ": " + parser_detail(builder.error));
  }
  return std::move(builder.root);
}

std::optional<std::string> written_number_text(const nlohmann::json& j) {
  if (j.is_number_integer()) return j.dump();
  if (is_number_text(j)) return number_text(j);
  if (j.is_string()) return j.get<std::string>();
  return std::nullopt;
}

Instance<Rational> read_instance_string(const std::string& text, const ReadOptions& options) {
  Reader reader(options);
  return reader.read(parse_exact_json(text, options));
}

Instance<Rational> read_instance(std::istream& in, const ReadOptions& options) {
  std::string text = read_bounded(
      [&](char* buffer, std::size_t size) {
        in.read(buffer, static_cast<std::streamsize>(size));
        if (in.bad()) throw IoError("", "cannot read the input stream");
        return static_cast<std::size_t>(in.gcount());
      },
      options.max_input_bytes);
  return read_instance_string(text, options);
}

Instance<Rational> read_instance_file(const std::string& path, const ReadOptions& options) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path, std::string("cannot open: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) == 0) {
    if (S_ISDIR(status.st_mode)) throw IoError(path, "is a directory, not a JSON file");
    // A regular file's size is known: refuse it without reading.
    if (S_ISREG(status.st_mode) && static_cast<std::uint64_t>(status.st_size) > options.max_input_bytes)
      throw too_large(options.max_input_bytes);
  }
  std::string text = read_bounded(
      [&](char* buffer, std::size_t size) {
        for (;;) {
          const ssize_t got = ::read(fd, buffer, size);
          if (got >= 0) return static_cast<std::size_t>(got);
          if (errno != EINTR) throw IoError(path, std::string("cannot read: ") + std::strerror(errno));
        }
      },
      options.max_input_bytes);
  return read_instance_string(text, options);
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
