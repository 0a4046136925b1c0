// thm:optvartight: the castle + flower (constructions/thm_optvartight.hpp)
// over a grid covering both cases (theta_L >= theta_G and theta_L < theta_G),
// h in {2, 3, 4, 6}, several gamma, theta up to (gamma - gamma^h)/(4(1 - gamma)),
// c and sigma. Every hypothesis of thm:optvar is computed on the instance: the
// decomposition into D*, D♢, D△ (weights, each a Markov behaviour obeying T)
// asserted here; D* optimal, local variability of every component <= theta_L,
// global variability of D <= theta_G (both attained: = theta_L, = theta_G) as
// the module computes them (properties/results/thm_optvar.hpp). Then
//   V*(X) - V-bullet(X) == bounds::optvar(gamma, h, theta_L, theta_G) - sigma (exactly),
//   V*(X) - V+_ac(X) >= c / (1 - gamma).
// The theorem's parameter range is wider than rewards in [0, 1] allow: where
// bound - sigma > 1/(1-gamma) no MDP with rewards in [0, 1] can attain it
// (V* - V-bullet <= 1/(1-gamma)); the suite asserts that, and asserts the
// equality of the construction in the user's units there (rewards outside
// [0, 1]). reports/errata/thm_optvartight.md.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "constructions/thm_optvartight.hpp"
#include "mdp/json_io.hpp"
#include "support/optvar_checks.hpp"

using namespace olc;
using constructions::OptvarTightParameters;

namespace test_thm_optvartight {
namespace {

constexpr int X = 0;

Rational theta_top(const Rational& g, int h) { return (g - power(g, h)) / (4 * (1 - g)); }
Rational c_top(const Rational& g, int h) { return (g - power(g, h)) / (4 * (1 - power(g, h))); }

struct Outcome {
  bool unit = false;     // rewards in [0, 1]
  bool possible = true;  // bound - sigma <= 1/(1-gamma)
};

// Asserts every hypothesis and the two conclusions; returns the regime.
Outcome check(const OptvarTightParameters<Rational>& p, const std::string& where) {
  SCOPED_TRACE(where);
  auto in = constructions::optvartight_internals(p);
  auto instance = constructions::thm_optvartight(in);
  const Rational& g = p.gamma;
  const int h = p.h;
  Outcome o;
  // The decomposition: three components, weights alpha(1-varsigma), alpha varsigma, 1-alpha summing to 1,
  // each a Markov behaviour (assumption:data: states follow T by construction of P_D).
  EXPECT_EQ(instance.data.components.size(), 3u);
  Rational total(0);
  for (const auto& c : instance.data.components) {
    EXPECT_GT(c.weight, 0);
    EXPECT_TRUE(std::holds_alternative<MarkovBehaviour<Rational>>(c.behaviour));
    total += c.weight;
  }
  EXPECT_EQ(total, 1);
  EXPECT_GT(in.varsigma, 0);
  EXPECT_LT(in.varsigma, 1);
  EXPECT_GT(in.delta2, 0);
  EXPECT_LT(in.delta2, 1);
  auto m = test::measure_optvar(instance);
  o.unit = m.rewards_unit;
  EXPECT_TRUE(m.star_optimal()) << m.hypotheses.star_optimal.witness;
  EXPECT_EQ(m.star_support, (std::vector<int>{0, 1}));  // X, Y
  // Local: every component, including D*, at most theta_L (attained by D△ at (X, 2)).
  for (std::size_t i = 0; i < m.local.per_component.size(); ++i) EXPECT_LE(m.local.per_component[i], p.theta_local);
  EXPECT_EQ(m.theta_local, p.theta_local);
  EXPECT_EQ(m.global.theta, p.theta_global);
  // pi+_ac(X) is the flower's lucky chunk (2, 2, ..., 2, exit), alone.
  std::vector<int> lucky(static_cast<std::size_t>(h), 2);
  lucky.back() = in.exit_action;
  EXPECT_EQ(m.fp.best.at(X), (std::vector<std::vector<int>>{lucky}));
  EXPECT_TRUE(m.bullet.exact_at(X));
  EXPECT_TRUE(m.bullet.uncovered.empty());
  const Rational bound = bounds::optvar(g, h, m.theta_local, m.theta_global);
  const Rational gap = m.opt.V[X] - m.bullet.lo[X];
  EXPECT_EQ(gap, bound - p.sigma);
  o.possible = bound - p.sigma <= 1 / (1 - g);
  if (!o.possible) {
    EXPECT_FALSE(o.unit);
  }  // unattainable with rewards in [0, 1]
  EXPECT_TRUE(m.plus.exact_at(X));
  EXPECT_GE(m.opt.V[X] - m.plus.lo[X], p.c / (1 - g));
  return o;
}

}  // namespace

TEST(ThmOptvarTight, GridBothCasesExact) {
  const std::vector<int> hs{2, 3, 4, 6};
  const std::vector<Rational> gammas{Rational(1, 3), Rational(1, 2), Rational(4, 5), Rational(9, 10)};
  // (theta_L, theta_G) as fractions of the top of the range: both cases and the tie.
  const std::vector<std::pair<Rational, Rational>> thetas{
      {Rational(1), Rational(1, 2)},     {Rational(1, 2), Rational(1)},     {Rational(1), Rational(1)},
      {Rational(1, 4), Rational(1, 16)}, {Rational(1, 16), Rational(1, 4)}, {Rational(1, 50), Rational(1, 50)}};
  const std::vector<Rational> c_fractions{Rational(0), Rational(1, 2), Rational(9, 10)};
  const std::vector<Rational> sigma_fractions{Rational(1, 10), Rational(9, 10)};
  int points = 0, unit = 0, impossible = 0, outside = 0, case1 = 0, case2 = 0;
  for (int h : hs)
    for (const auto& g : gammas)
      for (const auto& [fl, fg] : thetas)
        for (const auto& fc : c_fractions)
          for (const auto& fs : sigma_fractions) {
            OptvarTightParameters<Rational> p;
            p.h = h;
            p.gamma = g;
            p.theta_local = fl * theta_top(g, h);
            p.theta_global = fg * theta_top(g, h);
            p.c = fc * c_top(g, h);
            p.sigma = fs * std::min(p.theta_local, p.theta_global) / (1 - g);
            std::ostringstream where;
            where << "h=" << h << " gamma=" << g << " thL=" << p.theta_local << " thG=" << p.theta_global
                  << " c=" << p.c << " sigma=" << p.sigma;
            auto o = check(p, where.str());
            ++points;
            (p.theta_local >= p.theta_global ? case1 : case2)++;
            if (o.unit)
              ++unit;
            else if (!o.possible)
              ++impossible;
            else
              ++outside;
          }
  std::cout << "[thm:optvartight] grid points " << points << " (case thL>=thG " << case1 << ", thL<thG " << case2
            << "): attained with rewards in [0,1] " << unit
            << "; bound - sigma > 1/(1-gamma), impossible with rewards in "
            << "[0,1] " << impossible << "; attainable in principle but this construction needs rewards outside [0,1] "
            << outside << "\n";
  EXPECT_GT(unit, points / 2);
}

// The printed range of the theorem includes points no MDP with rewards in
// [0, 1] can reach: gamma = 9/10, h = 2, theta_L = theta_G at the top.
TEST(ThmOptvarTight, StatedRangeExceedsRewardScale) {
  const Rational g(9, 10);
  const int h = 2;
  const Rational th = theta_top(g, h);  // 9/40
  const Rational sigma = th / (1 - g) * Rational(9, 10);
  EXPECT_GT(bounds::optvar(g, h, th, th) - sigma, 1 / (1 - g));
}

// examples/thm_optvartight.json is this construction at the parameters below.
TEST(ThmOptvarTight, BundledExampleMatches) {
  OptvarTightParameters<Rational> p;
  p.h = 3;
  p.gamma = Rational(1, 2);
  p.theta_local = Rational(1, 16);
  p.theta_global = Rational(1, 32);
  p.c = Rational(1, 20);
  p.sigma = Rational(1, 64);
  const std::string rebuilt = write_instance_json(constructions::thm_optvartight(p));
  const std::string path = std::string(OLC_SOURCE_DIR) + "/examples/thm_optvartight.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), rebuilt);
  // Read back (the reader may order transition entries differently): the
  // same values as the construction.
  auto read = read_instance_string(text.str());
  auto m = test::measure_optvar(read);
  EXPECT_EQ(m.opt.V[X] - m.bullet.lo[X], bounds::optvar(p.gamma, p.h, p.theta_local, p.theta_global) - p.sigma);
  EXPECT_EQ(m.theta_local, p.theta_local);
  EXPECT_EQ(m.theta_global, p.theta_global);
  check(p, "bundled example");
}

// lemma:optvar-2 also claims V*(X) - V*_ac(X) >= c/(1-gamma) (V*_ac: the best
// open-loop chunk policy over all A^h chunks). False: blind castle play loses
// only c1 (the castle's worse action) per mismatched step, so V* - V*_ac is
// about c1/(2(1-gamma)) whatever c is. The theorem does not claim it; the
// lemma's fourth line is dropped (reports/errata/thm_optvartight.md).
TEST(ThmOptvarTight, LemmaFlowerOptimalChunkValue) {
  int n = 0, fails = 0;
  double smallest = 1e9;
  for (int h : {2, 3, 4})
    for (const Rational& g : {Rational(1, 3), Rational(1, 2), Rational(4, 5)})
      for (const Rational& fc : {Rational(1, 10), Rational(1, 2), Rational(9, 10)}) {
        OptvarTightParameters<Rational> p;
        p.h = h;
        p.gamma = g;
        p.theta_local = theta_top(g, h) / 2;
        p.theta_global = theta_top(g, h) / 4;
        p.c = fc * c_top(g, h);
        p.sigma = p.theta_global / (1 - g) / 2;
        auto instance = constructions::thm_optvartight(p);
        auto opt = optimal_values(instance.mdp);
        auto star_ac = optimal_chunk_value(instance.mdp, h);
        const Rational lhs = opt.V[X] - star_ac.V[X], rhs = p.c / (1 - g);
        ++n;
        if (lhs < rhs) ++fails;
        smallest = std::min(smallest, to_double(lhs / rhs));
      }
  std::cout << "[lemma:optvar-2] V* - V*_ac >= c/(1-gamma): fails on " << fails << " of " << n
            << " points; smallest (V* - V*_ac)/(c/(1-gamma)) " << smallest << "\n";
  EXPECT_GT(fails, 0);
  // The kept counterexample: h = 3, gamma = 1/2, c = 9/10 of its range.
  OptvarTightParameters<Rational> p;
  p.h = 3;
  p.gamma = Rational(1, 2);
  p.theta_local = theta_top(p.gamma, 3) / 2;
  p.theta_global = theta_top(p.gamma, 3) / 4;
  p.c = Rational(9, 10) * c_top(p.gamma, 3);
  p.sigma = p.theta_global / (1 - p.gamma) / 2;
  check(p, "V*_ac counterexample");  // every hypothesis of the theorem and its two conclusions hold
  auto instance = constructions::thm_optvartight(p);
  auto opt = optimal_values(instance.mdp);
  EXPECT_LT(opt.V[X] - optimal_chunk_value(instance.mdp, 3).V[X], p.c / (1 - p.gamma));
}

}  // namespace test_thm_optvartight
