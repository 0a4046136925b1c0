// Every closed form of properties/bounds.hpp at hand-computed points: the
// paper's formula evaluated by hand (the arithmetic is in the comments), so
// that a changed exponent, factor or sign fails. The points have h = 1, 2, 3
// and gamma^h != gamma^(h-1), eps != 2 eps, theta_L != theta_G, so that
// every term of each formula moves the value.
#include <gtest/gtest.h>

#include "properties/bounds.hpp"

using namespace olc;
using Q = Rational;

namespace test_closed_forms {
namespace {
Q q(long p, long d = 1) { return Q(p) / Q(d); }
}  // namespace

// thm:bcvbias: gamma eps / ((1 - gamma)(1 - (1 - eps) gamma^h)).
TEST(ClosedForms, BcvBias) {
  // gamma = 1/2, h = 2, eps = 1/4: (1/8) / ((1/2)(1 - 3/4 * 1/4)) = (1/8) / (13/32) = 4/13.
  EXPECT_EQ(bounds::bcvbias(q(1, 2), 2, q(1, 4)), q(4, 13));
  // gamma = 9/10, h = 3, eps = 1/10: (9/100) / ((1/10)(1 - 9/10 * 729/1000)) = (9/100) / (3439/100000) = 9000/3439.
  EXPECT_EQ(bounds::bcvbias(q(9, 10), 3, q(1, 10)), q(9000, 3439));
  // gamma = 3/4, h = 1, eps = 1/5: (3/20) / ((1/4)(1 - 4/5 * 3/4)) = (3/20) / (1/10) = 3/2.
  EXPECT_EQ(bounds::bcvbias(q(3, 4), 1, q(1, 5)), q(3, 2));
  // corollary:vb has the same bound.
  EXPECT_EQ(bounds::corollary_vb(q(1, 2), 2, q(1, 4)), q(4, 13));
  // eps = 0: no bias.
  EXPECT_EQ(bounds::bcvbias(q(1, 2), 2, q(0)), q(0));
}

// thm:lottery: gamma c / (1 - gamma).
TEST(ClosedForms, Lottery) {
  EXPECT_EQ(bounds::lottery(q(1, 2), q(1, 3)), q(1, 3));  // (1/6) / (1/2)
  EXPECT_EQ(bounds::lottery(q(9, 10), q(1, 3)), q(3));    // (3/10) / (1/10)
  EXPECT_EQ(bounds::lottery(q(3, 4), q(1, 4)), q(3, 4));  // (3/16) / (1/4)
}

// thm:suboptact: eps gamma / (1 - gamma) [2 / (1 - (1 - 2 eps) gamma^h) + 1 / (1 - (1 - eps) gamma^h)].
TEST(ClosedForms, SuboptAct) {
  // gamma = 1/2, h = 2, eps = 1/4: (1/8)/(1/2) = 1/4; 1 - (1/2)(1/4) = 7/8, 2/(7/8) = 16/7;
  // 1 - (3/4)(1/4) = 13/16, 1/(13/16) = 16/13; 1/4 (16/7 + 16/13) = 1/4 * 320/91 = 80/91.
  EXPECT_EQ(bounds::suboptact(q(1, 2), 2, q(1, 4)), q(80, 91));
  // gamma = 3/4, h = 1, eps = 1/5: (3/20)/(1/4) = 3/5; 1 - (3/5)(3/4) = 11/20, 2/(11/20) = 40/11;
  // 1 - (4/5)(3/4) = 2/5, 1/(2/5) = 5/2; 3/5 (40/11 + 5/2) = 3/5 * 135/22 = 81/22.
  EXPECT_EQ(bounds::suboptact(q(3, 4), 1, q(1, 5)), q(81, 22));
  // gamma = 9/10, h = 3, eps = 1/10: (9/100)/(1/10) = 9/10; 1 - (4/5)(729/1000) = 521/1250, 2/(521/1250) = 2500/521;
  // 1 - (9/10)(729/1000) = 3439/10000, 1/(3439/10000) = 10000/3439;
  // 9/10 (2500/521 + 10000/3439) = 9/10 * (8597500 + 5210000)/1791719 = 12426750/1791719.
  EXPECT_EQ(bounds::suboptact(q(9, 10), 3, q(1, 10)), q(12426750, 1791719));
}

// thm:suboptactight: (2 eps gamma - c2) / ((1 - gamma)(1 - (1 - 2 eps) gamma^h))
//                    + eps gamma / ((1 - gamma)(1 - (1 - eps - c1) gamma^h)).
TEST(ClosedForms, SuboptActTight) {
  // gamma = 1/2, h = 2, eps = 1/4, c1 = 1/16, c2 = 1/16: (1/4 - 1/16) / ((1/2)(7/8)) = (3/16)/(7/16) = 3/7;
  // (1/8) / ((1/2)(1 - (11/16)(1/4))) = (1/8) / (53/128) = 16/53; 3/7 + 16/53 = 271/371.
  EXPECT_EQ(bounds::suboptactight(q(1, 2), 2, q(1, 4), q(1, 16), q(1, 16)), q(271, 371));
  // c1 = c2 = 0 is thm:suboptact's bound.
  EXPECT_EQ(bounds::suboptactight(q(1, 2), 2, q(1, 4), q(0), q(0)), q(80, 91));
}

// thm:compare: delta_n / (1 - gamma^n) - thm:suboptact's bound.
TEST(ClosedForms, Compare) {
  // gamma = 1/2, n = 2, delta = 1/3: (1/3)/(3/4) = 4/9; 4/9 - 80/91 = (364 - 720)/819 = -356/819.
  EXPECT_EQ(bounds::compare(q(1, 2), 2, 2, q(1, 4), q(1, 3)), q(-356, 819));
  // n = 3 instead: (1/3)/(7/8) = 8/21; 8/21 - 80/91 = (104 - 240)/273 = -136/273.
  EXPECT_EQ(bounds::compare(q(1, 2), 2, 3, q(1, 4), q(1, 3)), q(-136, 273));
  // eps = 0: delta_n / (1 - gamma^n) alone, 4/9.
  EXPECT_EQ(bounds::compare(q(1, 2), 2, 2, q(0), q(1, 3)), q(4, 9));
}

// thm:suboptdqc: thm:suboptact's bound / (1 - gamma).
TEST(ClosedForms, SuboptDqc) {
  EXPECT_EQ(bounds::suboptdqc(q(1, 2), 2, q(1, 4)), q(160, 91));  // (80/91) / (1/2)
  EXPECT_EQ(bounds::suboptdqc(q(3, 4), 1, q(1, 5)), q(162, 11));  // (81/22) / (1/4)
}

// thm:optvar as stated: thL/(1 - gamma) + (thG + gamma^h min(thL, thG)) / ((1 - gamma)(1 - gamma^h)).
TEST(ClosedForms, OptVar) {
  // gamma = 1/2, h = 2, thL = 1/10, thG = 1/5: 1/5 + (1/5 + 1/40) / (3/8) = 1/5 + 3/5 = 4/5.
  EXPECT_EQ(bounds::optvar(q(1, 2), 2, q(1, 10), q(1, 5)), q(4, 5));
  // thL = 1/5, thG = 1/10 (the min is now thG): 2/5 + (1/10 + 1/40) / (3/8) = 2/5 + 1/3 = 11/15.
  EXPECT_EQ(bounds::optvar(q(1, 2), 2, q(1, 5), q(1, 10)), q(11, 15));
  // gamma = 9/10, h = 3: 1 + (1/5 + 729/10000) / (271/10000) = 1 + 2729/271 = 3000/271.
  EXPECT_EQ(bounds::optvar(q(9, 10), 3, q(1, 10), q(1, 5)), q(3000, 271));
  // As corrected: (thL + thG) / ((1 - gamma)(1 - gamma^h)): (3/10) / (3/8) = 4/5; with gamma = 3/4,
  // h = 1: (3/10) / (1/16) = 24/5.
  EXPECT_EQ(bounds::optvar_corrected(q(1, 2), 2, q(1, 10), q(1, 5)), q(4, 5));
  EXPECT_EQ(bounds::optvar_corrected(q(3, 4), 1, q(1, 5), q(1, 10)), q(24, 5));
}

// thm:ddyn-con: 3 (1 - (1 - eps)^(h - 1)).
TEST(ClosedForms, DdynCon) {
  EXPECT_EQ(bounds::ddyn_con(2, q(1, 4)), q(3, 4));      // 3 (1 - 3/4)
  EXPECT_EQ(bounds::ddyn_con(3, q(1, 10)), q(57, 100));  // 3 (1 - 81/100)
  EXPECT_EQ(bounds::ddyn_con(1, q(1, 5)), q(0));         // h = 1: nothing to replay
  EXPECT_EQ(bounds::ddyn_con(4, q(1, 2)), q(21, 8));     // 3 (1 - 1/8)
}

// prop:comparetight: delta~_n / (1 - gamma) - sigma.
TEST(ClosedForms, CompareTight) {
  EXPECT_EQ(bounds::comparetight(q(1, 2), q(1, 4), q(1, 8)), q(3, 8));    // 1/2 - 1/8
  EXPECT_EQ(bounds::comparetight(q(9, 10), q(1, 4), q(1, 8)), q(19, 8));  // 5/2 - 1/8
}

// thm:ssf-bound: alpha / ((1 - gamma)^2 (1 - gamma^h (1 - alpha))) + theta gamma^h / ((1 - gamma)(1 - gamma^h)).
TEST(ClosedForms, SsfBound) {
  // gamma = 1/2, h = 2, alpha = 1/5, theta = 1/10: (1/5) / ((1/4)(1 - (1/4)(4/5))) = (1/5)/(1/5) = 1;
  // (1/10)(1/4) / ((1/2)(3/4)) = (1/40)/(3/8) = 1/15; 1 + 1/15 = 16/15.
  EXPECT_EQ(bounds::ssf_bound(q(1, 2), 2, q(1, 5), q(1, 10)), q(16, 15));
  // The alpha term alone (theta = 0), gamma = 1/2, h = 3: (1/5) / ((1/4)(1 - (1/8)(4/5))) = (1/5)/(9/40) = 8/9.
  EXPECT_EQ(bounds::ssf_bound(q(1, 2), 3, q(1, 5), q(0)), q(8, 9));
  // The theta term alone (alpha = 0), gamma = 3/4, h = 1: (1/10)(3/4) / ((1/4)(1/4)) = 6/5.
  EXPECT_EQ(bounds::ssf_bound(q(3, 4), 1, q(0), q(1, 10)), q(6, 5));
  // gamma = 3/4, h = 1, alpha = 1/5, theta = 1/10: (1/5)/((1/16)(1 - 3/5)) = 8; 8 + 6/5 = 46/5.
  EXPECT_EQ(bounds::ssf_bound(q(3, 4), 1, q(1, 5), q(1, 10)), q(46, 5));
}

}  // namespace test_closed_forms
