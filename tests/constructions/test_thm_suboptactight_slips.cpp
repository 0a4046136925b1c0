// thm:suboptactight: two slips of proof:suboptactight checked on the
// construction (constructions/thm_suboptactight.hpp, the reading of
// reports/errata/thm_suboptactight.md), with the kernel's chunk tree.
//  - l. 2397: given the triangle chunk (1, 1, .., 1), pi2_bottom is on the Y
//    chain (X0 --1--> Y1, Y~1, G only), not on the X chain: P(s_{t+i} = X_i) = 0
//    and every s_{t+i} other than G (E3's share) is Y_i.
//  - The TV at h' = h (eq:strongoc asks h' = 1..h): the triangle (l. 2455) and
//    cross (l. 2474) checks stop at h - 1; at h' = h their TVs are eps and c1.
//    The bullet chunk's TV is printed eps "for any h' in {1, .., h}" (l. 2264-2266);
//    at h' = h (as at every h' >= 2) both laws are all on Z: 0.
#include <gtest/gtest.h>

#include <map>

#include "constructions/thm_suboptactight.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/distributions.hpp"

using namespace olc;
using constructions::SuboptactTightParameters;
using constructions::SuboptactTightStates;
using R = Rational;

namespace test_thm_suboptactight_slips {
namespace {

// The six chunks of the proof: first action f, second s, the rest f.
std::vector<int> chunk(int h, int first, int second) {
  std::vector<int> out(static_cast<std::size_t>(h), first);
  out[1] = second;
  return out;
}

const R eps(1, 10), c1(1, 40), c4(1, 20);

Instance<R> construction(int h) {
  SuboptactTightParameters p;
  p.h = h;
  return constructions::thm_suboptactight<R>(p, R(1, 2), eps, c1, R(1, 100), R(1, 40), c4, R(1, 2));
}

std::map<std::vector<int>, ChunkLeaf<R>> leaves_from_x0(const Instance<R>& instance, const DataDistribution<R>& data) {
  std::map<std::vector<int>, ChunkLeaf<R>> leaves;
  for_each_supported_chunk(instance.mdp, data, 0, instance.h,
                           [&](const ChunkLeaf<R>& leaf) { leaves.emplace(leaf.actions, leaf); });
  return leaves;
}

StateDistribution<R> conditional(const ChunkLeaf<R>& leaf, int k) {
  StateDistribution<R> out;
  for (const auto& [x, q] : leaf.joint[static_cast<std::size_t>(k)]) out[x] = q / leaf.probability;
  return out;
}

}  // namespace

TEST(SuboptactTightSlips, Line2397Pi2BottomTriangleIsOnTheYChain) {
  int checked = 0;
  for (int h : {2, 3, 4, 6}) {
    const auto instance = construction(h);
    const SuboptactTightStates st{h};
    DataDistribution<R> pi2_bottom;
    for (const auto& c : instance.data.components)
      if (c.name == "pi2_bottom") pi2_bottom.components.push_back(c);
    ASSERT_EQ(pi2_bottom.components.size(), 1u);
    const auto leaves = leaves_from_x0(instance, pi2_bottom);
    const auto& triangle = leaves.at(chunk(h, 1, 1));
    for (int i = 1; i < h; ++i) {
      SCOPED_TRACE("h=" + std::to_string(h) + " i=" + std::to_string(i));
      const auto m = conditional(triangle, i);
      EXPECT_EQ(m.count(st.x(i)), 0u) << "the printed s_{t+i} = X_i";
      ASSERT_EQ(m.count(st.y(i)), 1u);
      EXPECT_GT(m.at(st.y(i)), 0);
      // Y_i and E3's G share are all there is.
      const R g = m.count(st.g()) ? m.at(st.g()) : R(0);
      EXPECT_EQ(m.at(st.y(i)) + g, 1);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1 + 2 + 3 + 5);
}

TEST(SuboptactTightSlips, TotalVariationAtTheLastStep) {
  for (int h : {2, 3, 4, 6}) {
    SCOPED_TRACE("h=" + std::to_string(h));
    const auto instance = construction(h);
    const auto leaves = leaves_from_x0(instance, instance.data);
    auto tv_at_h = [&](const std::vector<int>& c) {
      const auto& leaf = leaves.at(c);
      return total_variation(leaf.rollout[static_cast<std::size_t>(h)], conditional(leaf, h));
    };
    EXPECT_EQ(tv_at_h(chunk(h, 1, 1)), eps);  // triangle: omitted by the range 1..h-1 of l. 2455
    EXPECT_EQ(tv_at_h(chunk(h, 1, 2)), c1);   // cross: omitted by the range of l. 2474
    EXPECT_EQ(tv_at_h(chunk(h, 0, 2)), 0);    // bullet: printed eps at every h'
  }
}

}  // namespace test_thm_suboptactight_slips
