#include "mdp/import_prism.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace olc {
namespace {

struct Line {
  int number;
  std::vector<std::string> fields;
};

// The lines that carry data: blank lines and '#' comments dropped.
std::vector<Line> data_lines(const NamedText& file) {
  std::vector<Line> out;
  for (auto& l : split_lines(file.second, false))
    if (!l.fields.empty() && l.fields[0][0] != '#') out.push_back({l.number, std::move(l.fields)});
  return out;
}

long long whole(const NamedText& file, const Line& line, std::size_t k, const char* what) {
  const std::string& f = line.fields[k];
  bool digits = !f.empty() && f.size() <= 12;
  for (char c : f) digits = digits && c >= '0' && c <= '9';
  if (!digits)
    throw InputError(at_field(file.first, line.number, k), std::string(what) + " \"" + f + "\" is not a whole number");
  return std::stoll(f);
}

int state_index(const NamedText& file, const Line& line, std::size_t k, long long states) {
  long long s = whole(file, line, k, "state");
  if (states >= 0 && s >= states)
    throw InputError(at_field(file.first, line.number, k),
                     "state " + std::to_string(s) + " is out of range (the model has " + std::to_string(states) +
                         " states, 0.." + std::to_string(states - 1) + ")");
  return static_cast<int>(s);
}

WrittenNumber value(const NamedText& file, const Line& line, std::size_t k, const char* what) {
  auto n = parse_written_number(line.fields[k]);
  if (!n)
    throw InputError(at_field(file.first, line.number, k),
                     std::string(what) + " \"" + line.fields[k] + "\" is not a finite number");
  return *n;
}

struct Successor {
  int next;
  WrittenNumber p;
  int line;
};

struct Choice {
  std::vector<Successor> successors;
  std::optional<std::string> label;
  int line = 0;
};

}  // namespace

ImportedModel import_prism(const PrismFiles& files, const Rational& gamma, const NumberRules& rules) {
  const NamedText& tra = files.tra;
  auto lines = data_lines(tra);
  if (lines.empty()) throw InputError(display_name(tra.first), "empty transitions file");
  // Header: PRISM's "states choices transitions", or Storm's "mdp".
  const Line& head = lines.front();
  bool storm = false;
  long long states = -1, header_choices = -1, header_transitions = -1;
  if (head.fields.size() == 1 && !head.fields[0].empty() &&
      !std::isdigit(static_cast<unsigned char>(head.fields[0][0]))) {
    if (head.fields[0] != "mdp")
      throw InputError(at_line(tra.first, head.number),
                       "a '" + head.fields[0] + "' model; olc_import reads MDPs (first line \"mdp\" or \"S C T\")");
    storm = true;
  } else if (head.fields.size() == 3) {
    states = whole(tra, head, 0, "number of states");
    header_choices = whole(tra, head, 1, "number of choices");
    header_transitions = whole(tra, head, 2, "number of transitions");
    if (states == 0) throw InputError(at_line(tra.first, head.number), "the model has no states");
  } else if (head.fields.size() == 2) {
    throw InputError(at_line(tra.first, head.number),
                     "a Markov chain header \"states transitions\"; olc_import reads MDPs "
                     "(\"states choices transitions\")");
  } else {
    throw InputError(at_line(tra.first, head.number),
                     "expected the header \"states choices transitions\" (PRISM) or "
                     "\"mdp\" (Storm)");
  }
  std::map<std::pair<int, int>, Choice> choices;
  std::vector<int> initial_from_tra;
  long long transitions = 0;
  int max_state = -1;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (l.fields[0] == "-") {  // an initial-state line of newer PRISM exports
      if (l.fields.size() < 3) throw InputError(at_line(tra.first, l.number), "initial-state line needs a state");
      initial_from_tra.push_back(state_index(tra, l, 2, states));
      continue;
    }
    if (l.fields.size() < 4 || l.fields.size() > 5)
      throw InputError(at_line(tra.first, l.number), "expected \"state choice next_state probability [action]\", got " +
                                                         std::to_string(l.fields.size()) + " fields");
    int s = state_index(tra, l, 0, states);
    int c = static_cast<int>(whole(tra, l, 1, "choice"));
    int y = state_index(tra, l, 2, states);
    max_state = std::max({max_state, s, y});
    Choice& choice = choices[{s, c}];
    std::optional<std::string> label;
    if (l.fields.size() == 5) label = l.fields[4];
    if (choice.successors.empty()) {
      choice.label = label;
      choice.line = l.number;
    } else if (choice.label != label) {
      throw InputError(at_field(tra.first, l.number, 4),
                       "choice " + std::to_string(c) + " of state " + std::to_string(s) + " is labelled '" +
                           choice.label.value_or("") + "' at line " + std::to_string(choice.line) + " but '" +
                           label.value_or("") + "' here");
    }
    choice.successors.push_back({y, value(tra, l, 3, "probability"), l.number});
    ++transitions;
  }
  if (storm) states = max_state + 1;
  if (states <= 0) throw InputError(display_name(tra.first), "no transitions: the model has no states");
  if (!storm && (static_cast<long long>(choices.size()) != header_choices || transitions != header_transitions))
    throw InputError(at_line(tra.first, head.number),
                     "the header says " + std::to_string(header_choices) + " choices and " +
                         std::to_string(header_transitions) + " transitions; the file has " +
                         std::to_string(choices.size()) + " and " + std::to_string(transitions));

  // State names: the .sta valuation without its parentheses, else the number.
  std::vector<std::string> state_names;
  for (long long s = 0; s < states; ++s) state_names.push_back(std::to_string(s));
  if (files.sta) {
    const NamedText& sta = *files.sta;
    auto sl = data_lines(sta);
    if (sl.empty() || sl[0].fields[0].front() != '(')
      throw InputError(display_name(sta.first), "expected a first line \"(variable,...)\"");
    std::vector<bool> named(static_cast<std::size_t>(states), false);
    std::set<std::string> seen;
    for (std::size_t i = 1; i < sl.size(); ++i) {
      std::string text;
      for (const auto& f : sl[i].fields) text += f;
      auto colon = text.find(':');
      if (colon == std::string::npos || text.size() < colon + 3 || text[colon + 1] != '(' || text.back() != ')')
        throw InputError(at_line(sta.first, sl[i].number), "expected \"state:(value,...)\"");
      Line index{sl[i].number, {text.substr(0, colon)}};
      int s = state_index(sta, index, 0, states);
      std::string name = text.substr(colon + 2, text.size() - colon - 3);
      if (named[static_cast<std::size_t>(s)])
        throw InputError(at_line(sta.first, sl[i].number), "state " + std::to_string(s) + " is listed twice");
      if (name.empty() || !seen.insert(name).second)
        throw InputError(at_line(sta.first, sl[i].number), "valuation (" + name + ") is empty or not unique");
      named[static_cast<std::size_t>(s)] = true;
      state_names[static_cast<std::size_t>(s)] = name;
    }
    for (long long s = 0; s < states; ++s)
      if (!named[static_cast<std::size_t>(s)])
        throw InputError(display_name(sta.first), "state " + std::to_string(s) + " has no valuation");
  }

  // Action names: the label, else the choice index; a name two choices of one
  // state share becomes name@choice for both.
  std::vector<std::vector<std::pair<int, std::string>>> named_choices(static_cast<std::size_t>(states));
  for (const auto& [key, choice] : choices)
    named_choices[static_cast<std::size_t>(key.first)].push_back(
        {key.second, choice.label.value_or(std::to_string(key.second))});
  std::vector<std::string> action_names;
  std::map<std::string, int> action_index;
  bool deadlocks = false;
  for (auto& list : named_choices) {
    if (list.empty()) deadlocks = true;
    std::map<std::string, int> count;
    for (const auto& [c, name] : list) ++count[name];
    for (auto& [c, name] : list)
      if (count[name] > 1) name.append("@").append(std::to_string(c));
    for (const auto& [c, name] : list)
      if (action_index.emplace(name, static_cast<int>(action_names.size())).second) action_names.push_back(name);
  }
  if (deadlocks && action_index.emplace("0", static_cast<int>(action_names.size())).second) action_names.push_back("0");

  ImportedModel model;
  auto& mdp = model.mdp;
  mdp = make_mdp(state_names, action_names, gamma);
  std::map<std::pair<int, int>, int> action_of;  // (state, choice) -> olc action
  for (int s = 0; s < states; ++s) {
    const auto& list = named_choices[static_cast<std::size_t>(s)];
    if (list.empty()) {  // a deadlock: PRISM's fix, a self-loop
      set_transition(mdp, s, action_index.at("0"), s, Rational(1));
      continue;
    }
    for (const auto& [c, name] : list) {
      const Choice& choice = choices.at({s, c});
      int u = action_index.at(name);
      action_of[{s, c}] = u;
      std::vector<WrittenNumber> written;
      for (const auto& t : choice.successors) written.push_back(t.p);
      auto p = exact_distribution(
          written, rules,
          at_line(tra.first, choice.line) + " (choice " + std::to_string(c) + " of state " + std::to_string(s) + ")");
      for (std::size_t i = 0; i < p.size(); ++i) set_transition(mdp, s, u, choice.successors[i].next, p[i]);
    }
  }

  // Initial states: the "init" label, else the .tra's initial lines, else state 0 (as PRISM).
  if (files.lab) {
    const NamedText& lab = *files.lab;
    auto ll = data_lines(lab);
    auto raw = split_lines(lab.second, false);
    std::size_t first = 0;
    while (first < raw.size() && raw[first].fields.empty()) ++first;
    bool mrmc = first < raw.size() && raw[first].fields[0] == "#DECLARATION";
    std::set<int> init;
    if (mrmc) {  // #DECLARATION names #END, then "state label ..."
      std::size_t i = first + 1;
      while (i < raw.size() && (raw[i].fields.empty() || raw[i].fields[0] != "#END")) ++i;
      if (i == raw.size()) throw InputError(display_name(lab.first), "#DECLARATION without #END");
      for (++i; i < raw.size(); ++i) {
        if (raw[i].fields.empty()) continue;
        Line l{raw[i].number, raw[i].fields};
        int s = state_index(lab, l, 0, states);
        for (std::size_t k = 1; k < l.fields.size(); ++k)
          if (l.fields[k] == "init") init.insert(s);
      }
    } else {  // 0="init" 1="deadlock" ..., then "state: index ..."
      if (ll.empty()) throw InputError(display_name(lab.first), "empty labels file");
      int init_index = -1;
      for (std::size_t k = 0; k < ll[0].fields.size(); ++k) {
        const std::string& f = ll[0].fields[k];
        auto eq = f.find('=');
        if (eq == std::string::npos || f.size() < eq + 3 || f[eq + 1] != '"' || f.back() != '"')
          throw InputError(at_field(lab.first, ll[0].number, k), "expected index=\"label\", got \"" + f + "\"");
        Line index = ll[0];  // the index part in place, so messages give its field
        index.fields[k] = f.substr(0, eq);
        if (f.substr(eq + 2, f.size() - eq - 3) == "init")
          init_index = static_cast<int>(whole(lab, index, k, "label index"));
      }
      for (std::size_t i = 1; i < ll.size(); ++i) {
        Line l = ll[i];
        std::string& s_text = l.fields[0];
        if (s_text.empty() || s_text.back() != ':')
          throw InputError(at_line(lab.first, l.number), "expected \"state: label_index ...\"");
        s_text.pop_back();
        int s = state_index(lab, l, 0, states);
        for (std::size_t k = 1; k < l.fields.size(); ++k)
          if (whole(lab, l, k, "label index") == init_index) init.insert(s);
      }
    }
    model.initial.assign(init.begin(), init.end());
  } else if (!initial_from_tra.empty()) {
    std::set<int> init(initial_from_tra.begin(), initial_from_tra.end());
    model.initial.assign(init.begin(), init.end());
  } else {
    model.initial = {0};
  }

  // Rewards: r(s, a) = state reward + expected transition reward. PRISM's
  // files have a header line after any comments; Storm's have none.
  std::vector<Rational> state_reward(static_cast<std::size_t>(states), Rational(0));
  if (files.srew) {
    const NamedText& srew = *files.srew;
    auto rl = data_lines(srew);
    std::size_t i = 0;
    if (!storm) {
      if (rl.empty() || rl[0].fields.size() != 2)
        throw InputError(display_name(srew.first), "expected the header \"states nonzero\"");
      if (whole(srew, rl[0], 0, "number of states") != states)
        throw InputError(at_field(srew.first, rl[0].number, 0), "the number of states differs from the .tra's");
      i = 1;
    }
    std::vector<bool> seen(static_cast<std::size_t>(states), false);
    for (; i < rl.size(); ++i) {
      if (rl[i].fields.size() != 2) throw InputError(at_line(srew.first, rl[i].number), "expected \"state reward\"");
      int s = state_index(srew, rl[i], 0, states);
      if (seen[static_cast<std::size_t>(s)])
        throw InputError(at_line(srew.first, rl[i].number), "a second reward for state " + std::to_string(s));
      seen[static_cast<std::size_t>(s)] = true;
      state_reward[static_cast<std::size_t>(s)] = value(srew, rl[i], 1, "reward").value;
    }
  }
  for (int s = 0; s < states; ++s)
    for (int u = 0; u < mdp.num_actions(); ++u)
      if (mdp.available(s, u)) set_reward(mdp, s, u, state_reward[static_cast<std::size_t>(s)]);
  if (files.trew) {
    const NamedText& trew = *files.trew;
    auto rl = data_lines(trew);
    std::size_t i = 0;
    if (!storm) {
      if (rl.empty() || rl[0].fields.size() != 3)
        throw InputError(display_name(trew.first), "expected the header \"states choices nonzero\"");
      if (whole(trew, rl[0], 0, "number of states") != states)
        throw InputError(at_field(trew.first, rl[0].number, 0), "the number of states differs from the .tra's");
      i = 1;
    }
    std::set<std::tuple<int, int, int>> seen;
    for (; i < rl.size(); ++i) {
      const Line& l = rl[i];
      if (l.fields.size() != 4)
        throw InputError(at_line(trew.first, l.number), "expected \"state choice next_state reward\"");
      int s = state_index(trew, l, 0, states);
      int c = static_cast<int>(whole(trew, l, 1, "choice"));
      int y = state_index(trew, l, 2, states);
      auto it = action_of.find({s, c});
      if (it == action_of.end())
        throw InputError(at_line(trew.first, l.number),
                         "state " + std::to_string(s) + " has no choice " + std::to_string(c) + " in the .tra");
      Rational p = mdp.transition_probability(s, it->second, y);
      if (p == 0)
        throw InputError(at_line(trew.first, l.number), "no transition " + std::to_string(s) + " --" +
                                                            std::to_string(c) + "--> " + std::to_string(y) +
                                                            " in the .tra");
      if (!seen.insert({s, c, y}).second)
        throw InputError(at_line(trew.first, l.number), "a second reward for this transition");
      set_reward(mdp, s, it->second, mdp.reward(s, it->second) + p * value(trew, l, 3, "reward").value);
    }
  }
  return model;
}

namespace {

// Exact text PRISM can read: a decimal when finite, else p/q.
std::string exact_number(const Rational& x) {
  using boost::multiprecision::mpz_int;
  mpz_int d = boost::multiprecision::denominator(x);
  int twos = 0, fives = 0;
  while (d % 2 == 0) d /= 2, ++twos;
  while (d % 5 == 0) d /= 5, ++fives;
  if (d != 1) return to_text(x);
  int digits = std::max(twos, fives);
  if (digits == 0) return to_text(x);
  mpz_int scaled = boost::multiprecision::numerator(x) * boost::multiprecision::pow(mpz_int(10), digits) /
                   boost::multiprecision::denominator(x);
  bool negative = scaled < 0;
  std::string text = (negative ? mpz_int(-scaled) : scaled).str();
  const auto places = static_cast<std::size_t>(digits);
  if (text.size() <= places) text.insert(std::size_t{0}, places + 1 - text.size(), '0');
  std::string out = negative ? "-" : "";
  out.append(text, 0, text.size() - places).append(".").append(text, text.size() - places, places);
  return out;
}

bool has_any(const std::string& s, const char* chars) { return s.find_first_of(chars) != std::string::npos; }

}  // namespace

PrismText write_prism(const Mdp<Rational>& mdp, const std::vector<int>& initial) {
  for (const auto& a : mdp.action_names)
    if (has_any(a, " \t\r\n"))
      throw std::invalid_argument("action name '" + a + "' has whitespace, which a PRISM action label cannot");
  bool numbered = true;
  for (int s = 0; s < mdp.num_states(); ++s)
    numbered = numbered && mdp.state_names[static_cast<std::size_t>(s)] == std::to_string(s);
  PrismText out;
  if (!numbered) {
    // One .sta variable per comma-separated part, so names "x,y" come back as they were.
    auto parts = [](const std::string& name) {
      return static_cast<std::size_t>(std::count(name.begin(), name.end(), ',')) + 1;
    };
    const std::size_t k = parts(mdp.state_names.front());
    std::ostringstream sta;
    sta << "(";
    for (std::size_t i = 0; i < k; ++i) sta << (i ? "," : "") << "v" << i;
    sta << ")\n";
    for (int s = 0; s < mdp.num_states(); ++s) {
      const std::string& name = mdp.state_names[static_cast<std::size_t>(s)];
      if (has_any(name, " \t\r\n():") || parts(name) != k || name.find(",,") != std::string::npos ||
          name.front() == ',' || name.back() == ',')
        throw std::invalid_argument("state name '" + name +
                                    "' cannot be a .sta valuation (no whitespace, ( ) :, and the same number of "
                                    "comma-separated parts as every other state)");
      sta << s << ":(" << name << ")\n";
    }
    out.sta = sta.str();
  }
  std::ostringstream tra, trew;
  std::size_t choices = 0, transitions = 0, rewarded = 0;
  for (int s = 0; s < mdp.num_states(); ++s) {
    int c = 0;
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      auto next = mdp.next(s, a);
      std::sort(next.begin(), next.end(), [](const auto& x, const auto& y) { return x.next < y.next; });
      for (const auto& t : next) {
        tra << s << " " << c << " " << t.next << " " << exact_number(t.probability) << " "
            << mdp.action_names[static_cast<std::size_t>(a)] << "\n";
        ++transitions;
        if (mdp.reward(s, a) != 0) {
          trew << s << " " << c << " " << t.next << " " << exact_number(mdp.reward(s, a)) << "\n";
          ++rewarded;
        }
      }
      ++choices, ++c;
    }
  }
  out.tra = std::to_string(mdp.num_states()) + " " + std::to_string(choices) + " " + std::to_string(transitions) +
            "\n" + tra.str();
  if (rewarded)
    out.trew = std::to_string(mdp.num_states()) + " " + std::to_string(choices) + " " + std::to_string(rewarded) +
               "\n" + trew.str();
  std::ostringstream lab;
  lab << "0=\"init\" 1=\"deadlock\"\n";
  for (int s : initial) lab << s << ": 0\n";
  out.lab = lab.str();
  return out;
}

std::vector<std::string> write_prism_files(const PrismText& text, const std::string& prefix) {
  std::vector<std::string> written;
  auto write = [&](const std::string& extension, const std::string& contents) {
    if (contents.empty()) return;
    std::string path = prefix + extension;
    auto parent = std::filesystem::path(path).parent_path();
    std::error_code ignored;
    if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
    std::ofstream out(path, std::ios::binary);
    out << contents;
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    written.push_back(path);
  };
  write(".tra", text.tra);
  write(".lab", text.lab);
  write(".sta", text.sta);
  write(".trew", text.trew);
  return written;
}

}  // namespace olc
