#include "mdp/import_mdptoolbox.hpp"

#include <set>

#include "mdp/json_io.hpp"

namespace olc {
namespace {

using json = nlohmann::json;

struct Cell {
  WrittenNumber number;
  std::string where;
};
using Matrix = std::vector<std::vector<Cell>>;

// The rewards in whichever of pymdptoolbox's shapes was given.
struct Rewards {
  enum Kind { none, per_state, per_state_action, per_transition } kind = none;
  std::vector<Cell> per_state_values;  // R[S]
  Matrix state_action;                 // R[S][A]
  std::vector<Matrix> transition;      // R[A][S][S']
  std::string where;                   // the whole rewards input, for shape errors
};

WrittenNumber parse_cell(const std::string& text, const std::string& where) {
  if (text.empty()) throw InputError(where, "empty field (expected a number)");
  auto n = parse_written_number(text);
  if (!n) throw InputError(where, "\"" + text + "\" is not a finite number");
  return *n;
}

ImportedModel build(const std::vector<Matrix>& P, const Rewards& R, std::vector<std::string> states,
                    std::vector<std::string> actions, const std::string& p_where, const Rational& gamma,
                    const NumberRules& rules) {
  if (P.empty()) throw InputError(p_where, "needs at least one action matrix P[a]");
  const std::size_t S = P[0].size(), A = P.size();
  if (S == 0) throw InputError(p_where, "P[0] has no rows: no states");
  for (std::size_t a = 0; a < A; ++a) {
    if (P[a].size() != S)
      throw InputError(p_where, "P[" + std::to_string(a) + "] has " + std::to_string(P[a].size()) + " rows, P[0] has " +
                                    std::to_string(S) + " (every P[a] is S x S)");
    for (std::size_t s = 0; s < S; ++s)
      if (P[a][s].size() != S) {
        std::string where = P[a][s].empty() ? p_where : P[a][s].front().where;
        throw InputError(where, "row " + std::to_string(s) + " of P[" + std::to_string(a) + "] has " +
                                    std::to_string(P[a][s].size()) +
                                    " entries; every P[a] is S x S with S = " + std::to_string(S));
      }
  }
  auto index_names = [](std::size_t n) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(std::to_string(i));
    return out;
  };
  if (states.empty()) states = index_names(S);
  if (actions.empty()) actions = index_names(A);
  if (states.size() != S)
    throw InputError(p_where, std::to_string(states.size()) + " state names for " + std::to_string(S) + " states");
  if (actions.size() != A)
    throw InputError(p_where, std::to_string(actions.size()) + " action names for " + std::to_string(A) + " actions");
  // Shapes of R against S and A.
  auto shape_error = [&](const std::string& what) {
    throw InputError(R.where, what + " (S = " + std::to_string(S) + ", A = " + std::to_string(A) +
                                  "; R is R[S][A], R[S] or R[A][S][S'])");
  };
  if (R.kind == Rewards::per_state && R.per_state_values.size() != S)
    shape_error("R[S] has " + std::to_string(R.per_state_values.size()) + " entries");
  if (R.kind == Rewards::per_state_action) {
    if (R.state_action.size() != S) shape_error("R has " + std::to_string(R.state_action.size()) + " rows");
    for (const auto& row : R.state_action)
      if (row.size() != A) shape_error("a row of R[S][A] has " + std::to_string(row.size()) + " entries");
  }
  if (R.kind == Rewards::per_transition) {
    if (R.transition.size() != A) shape_error("R[A][S][S'] has " + std::to_string(R.transition.size()) + " matrices");
    for (const auto& m : R.transition) {
      if (m.size() != S) shape_error("a matrix of R[A][S][S'] has " + std::to_string(m.size()) + " rows");
      for (const auto& row : m)
        if (row.size() != S) shape_error("a row of R[A][S][S'] has " + std::to_string(row.size()) + " entries");
    }
  }

  ImportedModel model;
  auto& mdp = model.mdp;
  mdp = make_mdp(states, actions, gamma);
  for (std::size_t s = 0; s < S; ++s) {
    bool any = false;
    for (std::size_t a = 0; a < A; ++a) {
      const auto& row = P[a][s];
      std::vector<WrittenNumber> written;
      bool all_zero = true;
      for (const auto& c : row) {
        written.push_back(c.number);
        all_zero = all_zero && c.number.value == 0;
      }
      const int x = static_cast<int>(s), u = static_cast<int>(a);
      const Cell* reward_cell = R.kind == Rewards::per_state_action ? &R.state_action[s][a] : nullptr;
      if (all_zero) {  // an all-zero row: the action is unavailable at s
        if (reward_cell && reward_cell->number.value != 0)
          throw InputError(reward_cell->where, "reward for action " + actions[a] + " at state " + states[s] +
                                                   ", which is unavailable there (its row of P is all zero)");
        continue;
      }
      auto p = exact_distribution(
          written, rules, row.front().where + " (row " + std::to_string(s) + " of P[" + std::to_string(a) + "])");
      Rational reward(0);
      if (reward_cell) reward = reward_cell->number.value;
      if (R.kind == Rewards::per_state) reward = R.per_state_values[s].number.value;
      for (std::size_t y = 0; y < S; ++y) {
        set_transition(mdp, x, u, static_cast<int>(y), p[y]);
        if (R.kind == Rewards::per_transition) reward += p[y] * R.transition[a][s][y].number.value;
      }
      set_reward(mdp, x, u, reward);
      any = true;
    }
    if (!any)
      throw InputError(p_where, "state " + states[s] + " has no available action (its row is all zero in every P[a])");
  }
  return model;
}

void expect_array(const json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where, "expected an array, got " + std::string(j.type_name()));
}

Cell json_cell(const json& j, const std::string& where) {
  auto text = written_number_text(j);
  if (!text) throw InputError(where, "expected a number, got " + std::string(j.type_name()));
  return {parse_cell(*text, where), where};
}

std::vector<Cell> json_vector(const json& j, const std::string& where) {
  expect_array(j, where);
  std::vector<Cell> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(json_cell(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

Matrix json_matrix(const json& j, const std::string& where) {
  expect_array(j, where);
  Matrix out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(json_vector(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> json_names(const json& j, const std::string& where) {
  expect_array(j, where);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string at = where + "[" + std::to_string(i) + "]";
    if (!j[i].is_string() || j[i].get<std::string>().empty()) throw InputError(at, "expected a non-empty name");
    if (!seen.insert(j[i].get<std::string>()).second) throw InputError(at, "name " + j[i].dump() + " appears twice");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

// Matrix rows of a CSV file: blank lines and lines starting with '#' skipped.
Matrix csv_matrix(const NamedText& file) {
  Matrix out;
  for (const auto& line : split_lines(file.second, true)) {
    if (line.fields.empty() || line.fields[0].rfind('#', 0) == 0) continue;
    std::vector<Cell> row;
    for (std::size_t k = 0; k < line.fields.size(); ++k) {
      std::string where = at_field(file.first, line.number, k);
      row.push_back({parse_cell(line.fields[k], where), where});
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

ImportedModel import_mdptoolbox_json(const std::string& text, const std::string& file, const Rational& gamma,
                                     const NumberRules& rules) {
  const std::string name = display_name(file);
  json root;
  try {
    root = parse_exact_json(text);
  } catch (const InputError& e) {
    throw InputError(name, e.what());
  }
  if (!root.is_object()) throw InputError(name, "expected an object {\"P\": P[A][S][S'], \"R\": ...}");
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it.key() != "P" && it.key() != "R" && it.key() != "states" && it.key() != "actions")
      throw InputError(name + ": " + it.key(), "unknown field (expected P, R, states, actions)");
  if (!root.contains("P")) throw InputError(name + ": P", "missing required field \"P\" (P[A][S][S'])");
  std::vector<Matrix> P;
  expect_array(root["P"], name + ": P");
  for (std::size_t a = 0; a < root["P"].size(); ++a)
    P.push_back(json_matrix(root["P"][a], name + ": P[" + std::to_string(a) + "]"));
  Rewards R;
  R.where = name + ": R";
  if (root.contains("R")) {
    const json& r = root["R"];
    expect_array(r, R.where);
    if (!r.empty() && r[0].is_array() && !r[0].empty() && r[0][0].is_array()) {
      R.kind = Rewards::per_transition;
      for (std::size_t a = 0; a < r.size(); ++a)
        R.transition.push_back(json_matrix(r[a], R.where + "[" + std::to_string(a) + "]"));
    } else if (!r.empty() && r[0].is_array()) {
      R.kind = Rewards::per_state_action;
      R.state_action = json_matrix(r, R.where);
    } else {
      R.kind = Rewards::per_state;
      R.per_state_values = json_vector(r, R.where);
    }
  }
  std::vector<std::string> states, actions;
  if (root.contains("states")) states = json_names(root["states"], name + ": states");
  if (root.contains("actions")) actions = json_names(root["actions"], name + ": actions");
  return build(P, R, states, actions, name + ": P", gamma, rules);
}

ImportedModel import_mdptoolbox_csv(const std::vector<NamedText>& transitions, const std::vector<NamedText>& rewards,
                                    const Rational& gamma, const NumberRules& rules) {
  if (transitions.empty()) throw InputError("mdptoolbox", "needs one CSV file per action (P[a], S x S)");
  std::vector<Matrix> P;
  for (const auto& f : transitions) P.push_back(csv_matrix(f));
  Rewards R;
  if (!rewards.empty()) {
    R.where = display_name(rewards.front().first);
    if (rewards.size() == 1) {
      Matrix m = csv_matrix(rewards.front());
      const std::size_t S = P.front().size(), A = P.size();
      const std::size_t columns = m.empty() ? 0 : m.front().size();
      if (columns == 1) {  // R[S] (also R[S][A] when A = 1: the same numbers)
        R.kind = Rewards::per_state;
        for (auto& row : m) R.per_state_values.push_back(row.front());
        for (const auto& row : m)
          if (row.size() != 1) throw InputError(row.front().where, "R[S] has one number per line");
      } else if (A == 1 && columns == S && S != A) {
        R.kind = Rewards::per_transition;
        R.transition.push_back(std::move(m));
      } else {
        R.kind = Rewards::per_state_action;
        R.state_action = std::move(m);
      }
    } else {
      R.kind = Rewards::per_transition;
      for (const auto& f : rewards) R.transition.push_back(csv_matrix(f));
    }
  }
  return build(P, R, {}, {}, display_name(transitions.front().first), gamma, rules);
}

}  // namespace olc
