// Sweeps of the lemmas of the appendix ("as stated" in the paper):
// the utility lemmas on seeded random exact distributions, and lemma:ns,
// lemma:ss-bound, lemma:opt-mono on random instances.
#include <random>

#include "mdp/distributions.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "reports/sweep_util.hpp"
#include "solvers/chunk_values.hpp"

namespace olc::reports::detail {

namespace {

using Dist = std::map<int, Rational>;

struct Draw {
  std::mt19937_64 rng;
  explicit Draw(std::uint64_t seed) : rng(seed * 0xA0761D6478BD642Full + 17) {}
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  // k/denominator in [0, 1].
  Rational unit(int denominator = 12) { return Rational(integer(0, denominator), denominator); }
  // A distribution on {0..n-1} (random support, multiples of 1/denominator).
  Dist distribution(int n, int denominator = 12) {
    Dist d;
    for (const auto& [x, p] : random::random_distribution(rng, random::range(n), denominator)) d[x] = p;
    return d;
  }
};

Sweep random_lemma(const std::string& label, const std::string& title, const std::string& statement,
                   const std::string& actual, const std::string& bound, std::uint64_t seed) {
  Sweep s;
  s.label = label;
  s.title = title;
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement = statement;
  s.actual_text = actual;
  s.bound_text = bound;
  s.columns = {{"seed", ColumnType::integer, "seed of the random distributions"},
               {"size", ColumnType::integer, "|X| (and |Y|)"}};
  s.default_count = 40;
  s.default_seed = seed;
  return s;
}

Sweep mvp_cp() {
  Sweep s = random_lemma(
      "lemma:mvp-cp", "mean value theorem for conditional probabilities",
      "For P1, P2 on X x Y and alpha_hat(y) <= alpha, P = alpha_hat P1 + (1 - alpha_hat) P2 has some y with "
      "P(. | y) = alpha~ P1(. | y) + (1 - alpha~) P2(. | y), alpha~ <= alpha.",
      "min_y alpha~(y) = alpha_hat P1(y) / (alpha_hat P1(y) + (1 - alpha_hat) P2(y))", "alpha", 1001);
  s.columns.push_back({"alpha", ColumnType::rational, "the bound on alpha_hat"});
  s.notes =
      "P1, P2 random on X x Y (|X|, |Y| in 2..4), alpha random, alpha_hat(y) random in [0, alpha]; "
      "alpha~(y) over the y with P(y) > 0.";
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    Draw d(seed);
    const int nx = d.integer(2, 4), ny = d.integer(2, 4);
    Dist p1 = d.distribution(nx * ny), p2 = d.distribution(nx * ny);
    const Rational alpha = Rational(d.integer(1, 11), 12);
    Rational lowest(2);
    for (int y = 0; y < ny; ++y) {
      const Rational a_hat = alpha * d.unit();
      Rational m1(0), m2(0);
      for (int x = 0; x < nx; ++x) m1 += p1[x * ny + y], m2 += p2[x * ny + y];
      const Rational py = a_hat * m1 + (1 - a_hat) * m2;
      if (py != 0) lowest = std::min(lowest, a_hat * m1 / py);
    }
    Cells c;
    c["size"] = static_cast<long long>(nx);
    c["alpha"] = alpha;
    c["bound"] = alpha;
    c["actual"] = lowest;
    c["in_scope"] = lowest <= 1;  // some y has P(y) > 0
    return c;
  };
  return s;
}

Sweep ttvbf() {
  Sweep s = random_lemma("lemma:ttvbf", "expectation difference for bounded functions under TV",
                         "For P, Q on X with TV(P, Q) <= eps and f, g: X -> [0, 1] with |f - g| <= delta on "
                         "supp(P) intersect supp(Q): abs(E_P f - E_Q g) <= (1 - eps) delta + eps.",
                         "abs(E_P f - E_Q g)", "(1 - eps) delta + eps", 1101);
  s.columns.push_back({"eps", ColumnType::rational, "TV(P, Q), computed"});
  s.columns.push_back({"delta", ColumnType::rational, "max |f - g| over supp(P) intersect supp(Q), computed"});
  s.notes =
      "P, Q random on |X| in 2..6 points, f random in [0, 1], g = f shifted by at most a random delta on "
      "the common support (anything in [0, 1] elsewhere); eps and delta are the least constants.";
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    Draw d(seed);
    const int n = d.integer(2, 6);
    Dist p = d.distribution(n), q = d.distribution(n);
    const Rational shift = d.unit() / 2;
    Rational ef(0), eg(0), delta(0);
    for (int x = 0; x < n; ++x) {
      const Rational f = d.unit();
      const bool common = p.count(x) && q.count(x);
      Rational g = common ? std::clamp(f + (d.integer(0, 1) ? shift : -shift), Rational(0), Rational(1)) : d.unit();
      if (common) delta = std::max(delta, abs_value(f - g));
      if (p.count(x)) ef += p[x] * f;
      if (q.count(x)) eg += q[x] * g;
    }
    const Rational eps = total_variation(p, q);
    Cells c;
    c["size"] = static_cast<long long>(n);
    c["eps"] = eps;
    c["delta"] = delta;
    c["bound"] = (1 - eps) * delta + eps;
    c["actual"] = abs_value(ef - eg);
    return c;
  };
  return s;
}

Sweep tvc() {
  Sweep s = random_lemma("lemma:tvc", "total variation under event conditioning",
                         "For random variables X, Y and any y: TV(P(X | Y = y), P(X)) <= 1 - P(Y = y).",
                         "TV(P(X | y), P(X)) at the y closest to its bound", "1 - P(Y = y)", 1201);
  s.columns.push_back({"p_y", ColumnType::rational, "P(Y = y) at that y"});
  s.notes =
      "A random joint P(X, Y) with |X|, |Y| in 2..4; every y with P(y) > 0 is checked, the row shows the one "
      "with the least slack.";
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    Draw d(seed);
    const int nx = d.integer(2, 4), ny = d.integer(2, 4);
    Dist joint = d.distribution(nx * ny);
    Dist px;
    for (const auto& [k, p] : joint) px[k / ny] += p;
    Cells c;
    std::optional<Rational> slack;
    for (int y = 0; y < ny; ++y) {
      Rational py(0);
      for (int x = 0; x < nx; ++x)
        if (joint.count(x * ny + y)) py += joint[x * ny + y];
      if (py == 0) continue;
      Dist given;
      for (int x = 0; x < nx; ++x)
        if (joint.count(x * ny + y)) given[x] = joint[x * ny + y] / py;
      const Rational tv = total_variation(given, px), bound = 1 - py;
      if (!slack || bound - tv < *slack) {
        slack = bound - tv;
        c["p_y"] = py;
        c["bound"] = bound;
        c["actual"] = tv;
      }
    }
    c["size"] = static_cast<long long>(nx);
    return c;
  };
  return s;
}

Sweep dpi_fdiv() {
  Sweep s = random_lemma("lemma:dpi-fdiv", "data processing inequality for TV",
                         "For A, B on X and a deterministic g: X -> Y: TV(P_g(A), P_g(B)) <= TV(P_A, P_B).",
                         "TV(P_g(A), P_g(B))", "TV(P_A, P_B)", 1301);
  s.notes = "A, B random on |X| in 2..6 points, g a random map onto |Y| in 1..3 points.";
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    Draw d(seed);
    const int n = d.integer(2, 6), m = d.integer(1, 3);
    Dist a = d.distribution(n), b = d.distribution(n), ga, gb;
    std::vector<int> g(static_cast<std::size_t>(n));
    for (auto& y : g) y = d.integer(0, m - 1);
    for (const auto& [x, p] : a) ga[g[static_cast<std::size_t>(x)]] += p;
    for (const auto& [x, p] : b) gb[g[static_cast<std::size_t>(x)]] += p;
    Cells c;
    c["size"] = static_cast<long long>(n);
    c["bound"] = total_variation(a, b);
    c["actual"] = total_variation(ga, gb);
    return c;
  };
  return s;
}

Sweep opt_comp() {
  Sweep s = random_lemma("lemma:opt-comp", "optimality gap comparator",
                         "For gamma~ in [0, 1) and 0 < eps1 < eps2 < 1: "
                         "eps1/(1-(1-eps1) gamma~) < eps2/(1-(1-eps2) gamma~).",
                         "eps1/(1-(1-eps1) gamma~)", "eps2/(1-(1-eps2) gamma~)", 1401);
  s.columns = {{"seed", ColumnType::integer, "seed"},
               {"gamma_tilde", ColumnType::rational, "gamma~"},
               {"eps1", ColumnType::rational, "eps1"},
               {"eps2", ColumnType::rational, "eps2"},
               {"strict", ColumnType::flag, "the inequality is strict", true}};
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    Draw d(seed);
    const Rational g = Rational(d.integer(0, 19), 20);
    int i = d.integer(1, 18), j = d.integer(1, 18);
    if (i == j) j = i + 1;
    const Rational e1 = Rational(std::min(i, j), 20), e2 = Rational(std::max(i, j), 20);
    const Rational lo = e1 / (1 - (1 - e1) * g), hi = e2 / (1 - (1 - e2) * g);
    Cells c;
    c["gamma_tilde"] = g;
    c["eps1"] = e1;
    c["eps2"] = e2;
    c["strict"] = lo < hi;
    c["bound"] = hi;
    c["actual"] = lo;
    return c;
  };
  return s;
}

Sweep ns() {
  Sweep s;
  s.label = "lemma:ns";
  s.title = "the uncorrected n-step fixed point under delta_n-sub-optimal data";
  s.kind = Kind::bound;
  s.relation = Relation::lower;
  s.statement =
      "If D is delta_n-sub-optimal, the n-step fixed point Q*_n (eq:nsp) satisfies "
      "Q*(s_t, a_t) >= Q*_n(s_t, a_t) + delta_n/(1-gamma^n).";
  s.actual_text = "min over supp(P_D(s_t, a_t)) of Q* - Q*_n";
  s.bound_text = "delta_n / (1-gamma^n)";
  s.columns = instance_columns();
  s.columns.push_back({"delta_n", ColumnType::rational, "D is delta_n-sub-optimal (properties/suboptimality.hpp)"});
  s.notes =
      "Random instances (n = h); Q*_n is defined where the data plays (s_t, a_t), its max over the data's "
      "actions (solvers/chunk_values.hpp nstep_fixed_point).";
  s.default_count = 30;
  s.default_seed = 1501;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    auto instance = random::random_instance(seed, o);
    const auto& mdp = instance.mdp;
    const int n = instance.n;
    auto opt = optimal_values(mdp);
    auto sub = data_suboptimality(mdp, instance.data, n, opt.V, opt.Q);
    auto nstep = nstep_fixed_point(mdp, instance.data, n);
    std::optional<Rational> least;
    for (const auto& [sa, q] : nstep.Q) {
      Rational d = opt.Q[mdp.index(sa.first, sa.second)] - q;
      if (!least || d < *least) least = d;
    }
    Cells c;
    describe(instance, c);
    c["delta_n"] = sub.delta;
    c["bound"] = sub.delta / (1 - power(mdp.gamma, n));
    c["actual"] = least.value_or(Rational(0));
    return c;
  };
  return s;
}

Sweep ss_bound() {
  Sweep s;
  s.label = "lemma:ss-bound";
  s.title = "no stochastic shortcut bounds the over-estimation";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If M is free of theta_h-stochastic shortcuts, the AC value learned from any D over-estimates V* by "
      "at most theta_h/(1-gamma^h).";
  s.actual_text = "max_s Vhat+_ac - V* (the nominal value, as the proof bounds)";
  s.bound_text = "theta_h / (1-gamma^h)";
  s.columns = instance_columns();
  s.columns.push_back({"theta", ColumnType::rational, "least theta_h (discounted def:ss), computed"});
  s.columns.push_back({"state", ColumnType::text, "the state attaining actual"});
  s.notes =
      "The statement names V+_ac, whose excess over V* is never positive; the proof bounds the nominal "
      "Vhat+_ac, which is what is swept. theta_h in the discounted form of def:ss (reports/errata/def_ss.md).";
  s.default_count = 30;
  s.default_seed = 1601;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    auto instance = random::random_instance(seed, o);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto opt = optimal_values(mdp);
    const Rational theta = stochastic_shortcuts(mdp, h, opt.V, true).theta;
    auto fp = chunked_fixed_point(mdp, instance.data, h);
    std::optional<Rational> worst;
    int at = -1;
    for (const auto& [st, v] : fp.V) {
      Rational d = v - opt.V[static_cast<std::size_t>(st)];
      if (!worst || d > *worst) worst = d, at = st;
    }
    Cells c;
    describe(instance, c);
    c["theta"] = theta;
    c["state"] = state_name(mdp, at);
    c["bound"] = theta / (1 - power(mdp.gamma, h));
    c["actual"] = worst.value_or(Rational(0));
    return c;
  };
  return s;
}

Sweep opt_mono() {
  Sweep s;
  s.label = "lemma:opt-mono";
  s.title = "monotonicity of optimality";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "For D° collected by an open-loop policy and all s_t, a_{t:t+h}: V*(s_t) >= Q*(s_t, a_t) >= "
      "E_{P_D°(. | s_t, a_{t:t+h})}[R_{t:t+h} + gamma^h V*(s_{t+h})].";
  s.actual_text = "max over s_t and every chunk of the larger violation of the two inequalities";
  s.bound_text = "0";
  s.columns = instance_columns();
  s.columns.push_back({"chunks", ColumnType::integer, "(s_t, chunk) pairs checked: every chunk of A^h"});
  s.notes =
      "For open-loop data P_D°(. | s_t, a_{t:t+h}) is the chunk executed blind, so every chunk of A^h is "
      "checked, from every state of a random instance.";
  s.default_count = 30;
  s.default_seed = 1701;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    auto instance = random::random_instance(seed, o);
    const auto& mdp = instance.mdp;
    const int h = instance.h, A = mdp.num_actions();
    auto opt = optimal_values(mdp);
    std::optional<Rational> worst;
    long long count = 0;
    std::vector<int> chunk(static_cast<std::size_t>(h), 0);
    for (int st = 0; st < mdp.num_states(); ++st)
      for (bool more = true; more;) {
        if (auto option = blind_rollout(mdp, st, chunk)) {
          const Rational blind = option_value(*option, opt.V), q = opt.Q[mdp.index(st, chunk[0])];
          const Rational d = std::max(q - opt.V[static_cast<std::size_t>(st)], blind - q);
          if (!worst || d > *worst) worst = d;
          ++count;
        }
        more = false;
        for (int k = h - 1; k >= 0 && !more; --k) {
          if (++chunk[static_cast<std::size_t>(k)] < A)
            more = true;
          else
            chunk[static_cast<std::size_t>(k)] = 0;
        }
      }
    Cells c;
    describe(instance, c);
    c["chunks"] = count;
    c["bound"] = Rational(0);
    c["actual"] = worst.value_or(Rational(0));
    return c;
  };
  return s;
}

}  // namespace

void add_lemma_sweeps(std::vector<Sweep>& out) {
  out.push_back(mvp_cp());
  out.push_back(ttvbf());
  out.push_back(tvc());
  out.push_back(dpi_fdiv());
  out.push_back(opt_comp());
  out.push_back(ns());
  out.push_back(ss_bound());
  out.push_back(opt_mono());
}

}  // namespace olc::reports::detail
