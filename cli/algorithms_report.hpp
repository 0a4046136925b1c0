// olc_check --algorithms: the paper's algorithms (QC, DQC, DQC-naive, NS,
// OS, QC-NS) at their tabular fixed points on the user's instance
// (solvers/algorithms.hpp, docs/algorithms.md): per algorithm and start
// state the nominal value, the true value of executing its policy, V* minus
// the true value, and the policy; --json: one olc-algorithms/1 object.
#pragma once

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mdp/data.hpp"
#include "olc/version.hpp"
#include "solvers/algorithms.hpp"

namespace olc::algorithms_cli {

struct Options {
  bool enabled = false;
  int h_a = 1;
  std::optional<int> n;  // default: the instance's n
  std::string kappa_d = "1", kappa_b = "1";
  std::string best_of = "inf";
  std::string quantile_tie = "lower";
};

// An exact kappa in (0, 1], or nullopt.
inline std::optional<Rational> parse_kappa(const std::string& text) {
  auto k = parse_rational(text);
  if (!k || *k <= 0 || *k > 1) return std::nullopt;
  return k;
}

inline void register_options(CLI::App& app, Options& options) {
  auto* flag = app.add_flag("--algorithms", options.enabled,
                            "print the paper's algorithms (QC, DQC, DQC-naive, NS, OS, QC-NS) at their exact tabular "
                            "fixed points instead of the theorem panel: per start state the nominal value, the true "
                            "value of executing the extracted policy, V* minus it, and the policy "
                            "(docs/algorithms.md)");
  app.add_option("--h-a", options.h_a, "with --algorithms: the policy's partial chunk length h_a, 1 <= h_a <= h")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str()
      ->needs(flag);
  app.add_option("--n-step", options.n,
                 "with --algorithms: the n-step return length of NS and QC-NS (default: the instance's n)")
      ->check(CLI::Range(1, 1 << 20))
      ->needs(flag);
  auto kappa = CLI::Validator(
      [](std::string& text) {
        return parse_kappa(text) ? std::string() : "must be an exact number in (0, 1], e.g. 9/10 or 0.9";
      },
      "KAPPA");
  app.add_option("--kappa-d", options.kappa_d,
                 "with --algorithms: the expectile kappa_d distilling the partial critic (eq:dqc-max); 1: the hard "
                 "maximum over supported completions (the paper's range is [0.5, 1))")
      ->check(kappa)
      ->capture_default_str()
      ->needs(flag);
  app.add_option("--kappa-b", options.kappa_b,
                 "with --algorithms: the quantile kappa_b of the implicit value backup (eq:imp-backup); 1: the hard "
                 "maximum over supported chunks (the paper's range is [0.5, 1))")
      ->check(kappa)
      ->capture_default_str()
      ->needs(flag);
  app.add_option("--quantile-tie", options.quantile_tie,
                 "with --algorithms: which end of the kappa_b-quantile's minimisers where F(v) = kappa_b exactly "
                 "(eq:imp-backup is silent): lower (v) or upper (the next atom); where the other end gives other "
                 "values the report notes them")
      ->check(CLI::IsMember({"lower", "upper"}))
      ->capture_default_str()
      ->needs(flag);
  app.add_option("--best-of", options.best_of,
                 "with --algorithms: N of best-of-N policy extraction from the behaviour, 1 to 100000, or inf (the "
                 "argmax over supported partial chunks, ties free)")
      ->check(CLI::Validator(
          [](std::string& text) { return parse_best_of(text) ? std::string() : "must be 1 to 100000 or inf"; }, "N"))
      ->capture_default_str()
      ->needs(flag);
}

using json = nlohmann::ordered_json;

// Exact values as "p/q" strings, MPFR as digit strings, doubles as numbers.
inline json number(const Rational& x) { return to_text(x); }
inline json number(const Mpfr& x) { return to_text(x); }
inline json number(double x) { return x; }

template <class S>
std::string shown(const S& x) {
  std::string text = to_text(x);
  if constexpr (is_exact<S>()) {
    if (text.find('/') != std::string::npos) {
      std::ostringstream approx;
      approx << std::setprecision(6) << to_double(x);
      text += " (" + approx.str() + ")";
    }
  }
  return text;
}

template <class S>
std::string shown_range(const S& lo, const S& hi) {
  return lo == hi ? shown(lo) : "[" + shown(lo) + ", " + shown(hi) + "]";
}

// The other readings where the paper is silent that give other values
// (AlgorithmResult::other_quantile_tie, other_uncovered), as the option that
// selects them.
template <class S>
struct OtherReading {
  std::string option, what;
  const std::vector<S>& nominal;
  const ExecutedValue<S>* executed;
  const AlgorithmResult<S>& mine;
  bool differs(int s) const {
    const auto i = static_cast<std::size_t>(s);
    return nominal[i] != mine.fixed_point.V[i] || executed->lo[i] != mine.executed.lo[i] ||
           executed->hi[i] != mine.executed.hi[i];
  }
};

template <class S>
std::vector<OtherReading<S>> other_readings(const AlgorithmResult<S>& r) {
  std::vector<OtherReading<S>> out;
  const bool lower = r.fixed_point.model.quantile_tie == QuantileTie::lower;
  if (r.other_quantile_tie)
    out.push_back({std::string("--quantile-tie ") + (lower ? "upper" : "lower"),
                   std::string("F(V) = kappa_b exactly: the ") + (lower ? "upper" : "lower") +
                       " end of the quantile's minimisers",
                   r.other_quantile_tie->fixed_point.V, &r.other_quantile_tie->executed, r});
  if (r.other_uncovered)
    out.push_back(
        {std::string("--uncovered ") + (r.other_uncovered_completion == Completion::action ? "action" : "chunk"),
         r.other_uncovered_completion == Completion::action
             ? "a single action where execution leaves the data's start states"
             : "a whole chunk where execution leaves the data's start states",
         r.fixed_point.V, &*r.other_uncovered, r});
  return out;
}

template <class S>
int report(const Instance<S>& instance, const Options& options, bool json_output, const std::string& scalar,
           std::uint64_t max_chunks, Completion uncovered = Completion::chunk) {
  const auto& mdp = instance.mdp;
  AlgorithmParameters parameters;
  parameters.h = instance.h;
  parameters.h_a = options.h_a;
  parameters.n = options.n.value_or(instance.n);
  parameters.kappa_d = *parse_kappa(options.kappa_d);
  parameters.kappa_b = *parse_kappa(options.kappa_b);
  parameters.best_of = *parse_best_of(options.best_of);
  parameters.max_chunks = max_chunks;
  parameters.quantile_tie = *parse_quantile_tie(options.quantile_tie);
  parameters.uncovered = uncovered;
  if (parameters.h_a > parameters.h)
    throw std::invalid_argument("--h-a " + std::to_string(parameters.h_a) +
                                " exceeds the instance's h = " + std::to_string(parameters.h));
  Limits limits;
  limits.max_chunks = max_chunks;
  const std::uint64_t max_nodes = limits.max_prefix_nodes();
  // Everything is computed before anything is printed.
  const auto optimal = optimal_values(mdp);
  const auto results = run_algorithms(mdp, instance.data, parameters, max_nodes);
  const auto support = support_states(instance.data);
  auto name = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto chunk_names = [&](const std::vector<int>& c) {
    std::vector<std::string> out;
    for (int a : c) out.push_back(mdp.action_names[static_cast<std::size_t>(a)]);
    return out;
  };
  auto chunk_text = [&](const std::vector<int>& c) {
    std::string out = "(";
    for (std::size_t i = 0; i < c.size(); ++i)
      out += (i ? ", " : "") + mdp.action_names[static_cast<std::size_t>(c[i])];
    return out + ")";
  };
  const std::string n_text = parameters.best_of == 0 ? "inf" : std::to_string(parameters.best_of);

  if (json_output) {
    json out;
    out["format"] = "olc-algorithms/1";
    out["version"] = {{"olc", OLC_VERSION}, {"commit", git_commit()}};
    out["scalar"] = scalar;
    out["gamma"] = number(mdp.gamma);
    out["parameters"] = {{"h", parameters.h},
                         {"h_a", parameters.h_a},
                         {"n", parameters.n},
                         {"kappa_d", to_text(parameters.kappa_d)},
                         {"kappa_b", to_text(parameters.kappa_b)},
                         {"best_of", n_text},
                         {"quantile_tie", quantile_tie_name(parameters.quantile_tie)},
                         {"uncovered", completion_name(parameters.uncovered)}};
    json list = json::array();
    for (const auto& r : results) {
      json a;
      a["name"] = algorithm_name(r.algorithm);
      if (r.not_evaluated) {
        a["not_evaluated"] = *r.not_evaluated;
        list.push_back(a);
        continue;
      }
      a["shape"] = {{"critic", r.shape.critic},
                    {"backup", r.shape.backup},
                    {"policy", r.shape.policy},
                    {"executed", r.shape.executed}};
      a["fixed_point_error_bound"] = number(r.fixed_point.error_bound);
      a["executed_error_bound"] = number(r.executed.error_bound);
      a["order_certain"] = r.order_certain;
      json states = json::object();
      for (int s : support) {
        const auto i = static_cast<std::size_t>(s);
        const auto& st = r.at(s);
        const auto& law = r.policy.at(s);
        json e;
        e["nominal"] = number(r.fixed_point.V[i]);
        if (r.executed.exact_at(s)) {
          e["true"] = number(r.executed.lo[i]);
          e["gap"] = number(optimal.V[i] - r.executed.lo[i]);
        } else {
          e["true"] = {{"lo", number(r.executed.lo[i])}, {"hi", number(r.executed.hi[i])}};
          e["gap"] = {{"lo", number(optimal.V[i] - r.executed.hi[i])}, {"hi", number(optimal.V[i] - r.executed.lo[i])}};
        }
        json policy = json::array();
        if (parameters.best_of == 0) {
          for (int k : law.argmax)
            policy.push_back({{"chunk", chunk_names(st.policy[static_cast<std::size_t>(k)].actions)}});
        } else {
          for (std::size_t k = 0; k < st.policy.size(); ++k)
            if (law.probability[k] != S(0))
              policy.push_back(
                  {{"chunk", chunk_names(st.policy[k].actions)}, {"probability", number(law.probability[k])}});
        }
        e["policy"] = policy;
        states[name(s)] = e;
      }
      a["states"] = states;
      json uncovered = json::array();
      for (int s : r.executed.uncovered) uncovered.push_back(name(s));
      a["uncovered"] = uncovered;
      json others = json::array();
      for (const auto& o : other_readings(r)) {
        json states_o = json::object();
        for (int s : support) {
          const auto i = static_cast<std::size_t>(s);
          if (!o.differs(s)) continue;
          json e;
          e["nominal"] = number(o.nominal[i]);
          if (o.executed->exact_at(s))
            e["true"] = number(o.executed->lo[i]);
          else
            e["true"] = {{"lo", number(o.executed->lo[i])}, {"hi", number(o.executed->hi[i])}};
          states_o[name(s)] = e;
        }
        others.push_back({{"option", o.option}, {"states", states_o}});
      }
      a["other_readings"] = others;
      list.push_back(a);
    }
    out["algorithms"] = list;
    out["V_star_error_bound"] = number(optimal.error_bound);
    out["V_star"] = json::object();
    for (int s : support) out["V_star"][name(s)] = number(optimal.V[static_cast<std::size_t>(s)]);
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::ostringstream text;
  text << "The paper's algorithms at their tabular fixed points (docs/algorithms.md): h = " << parameters.h
       << ", h_a = " << parameters.h_a << ", n = " << parameters.n << ", kappa_d = " << to_text(parameters.kappa_d)
       << ", kappa_b = " << to_text(parameters.kappa_b) << ", N = " << n_text << "\n";
  text << "nominal: the algorithm's V at its fixed point; true: the value of executing its policy (its first "
          "`executes` actions open-loop, then re-plan); V* - true: the loss against the closed-loop optimum.\n";
  for (const auto& r : results) {
    text << "\n" << algorithm_name(r.algorithm);
    if (r.not_evaluated) {
      text << ": not evaluated: " << *r.not_evaluated << "\n";
      continue;
    }
    text << " (critic on " << r.shape.critic << "-chunks, " << r.shape.backup << "-step targets, policy picks "
         << r.shape.policy << "-chunks, executes " << r.shape.executed << ")\n";
    std::vector<std::vector<std::string>> rows{{"state", "nominal", "true", "V* - true", "policy"}};
    for (int s : support) {
      const auto i = static_cast<std::size_t>(s);
      const auto& st = r.at(s);
      const auto& law = r.policy.at(s);
      std::string policy;
      if (parameters.best_of == 0) {
        for (int k : law.argmax)
          policy += (policy.empty() ? "" : " | ") + chunk_text(st.policy[static_cast<std::size_t>(k)].actions);
        if (law.argmax.size() > 1) policy += " (tied: any)";
      } else {
        for (std::size_t k = 0; k < st.policy.size(); ++k)
          if (law.probability[k] != S(0))
            policy +=
                (policy.empty() ? "" : ", ") + chunk_text(st.policy[k].actions) + " " + to_text(law.probability[k]);
      }
      rows.push_back({name(s), shown(r.fixed_point.V[i]), shown_range(r.executed.lo[i], r.executed.hi[i]),
                      shown_range(S(optimal.V[i] - r.executed.hi[i]), S(optimal.V[i] - r.executed.lo[i])), policy});
    }
    std::vector<std::size_t> width(rows[0].size(), 0);
    for (const auto& row : rows)
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    for (const auto& row : rows) {
      text << " ";
      for (std::size_t c = 0; c < row.size(); ++c)
        text << " " << (c + 1 < row.size() ? row[c] + std::string(width[c] - row[c].size(), ' ') : row[c]);
      text << "\n";
    }
    if (!r.executed.uncovered.empty()) {
      text << "  execution reaches states the data never starts from (true values are intervals over what is "
              "played there, docs/values.md):";
      for (int s : r.executed.uncovered) text << " " << name(s);
      text << "\n";
    }
    for (const auto& o : other_readings(r)) {
      text << "  with " << o.option << " (" << o.what << "):";
      bool first = true;
      for (int s : support) {
        const auto i = static_cast<std::size_t>(s);
        if (!o.differs(s)) continue;
        text << (first ? " " : "; ") << name(s) << " nominal " << shown(o.nominal[i]) << ", true "
             << shown_range(o.executed->lo[i], o.executed->hi[i]);
        first = false;
      }
      text << "\n";
    }
    if constexpr (!is_exact<S>()) {
      text << "  certified error (against the instance as rounded to the scalar): fixed point "
           << to_text(r.fixed_point.error_bound) << ", true value " << to_text(r.executed.error_bound) << ", V* "
           << to_text(optimal.error_bound) << "\n";
      if (!r.order_certain)
        text << "  the policy rests on an order of Q^P values that rounding cannot decide: rerun with --scalar exact\n";
    }
  }
  std::cout << text.str();
  return 0;
}

}  // namespace olc::algorithms_cli
