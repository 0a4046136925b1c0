#include <gtest/gtest.h>

#include "mdp/distributions.hpp"
#include "mdp/json_io.hpp"
#include "support/instances.hpp"
#include "support/read_error.hpp"

using namespace olc;
using olc::test::read_error;

TEST(ReadInstance, ReadsTheForkMdp) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  const auto& mdp = instance.mdp;
  EXPECT_EQ(mdp.num_states(), 3);
  EXPECT_EQ(mdp.num_actions(), 2);
  EXPECT_EQ(mdp.gamma, Rational(9, 10));
  EXPECT_EQ(instance.h, 2);
  EXPECT_EQ(instance.n, 2);                                        // n defaults to h
  EXPECT_EQ(mdp.transition_probability(0, 1, 2), Rational(1, 2));  // "0.5" is exactly 1/2
  EXPECT_EQ(mdp.reward(1, 0), Rational(1));
  EXPECT_EQ(mdp.reward(2, 0), Rational(1, 4));
  EXPECT_EQ(mdp.reward(0, 0), Rational(0));  // rewards default to 0
}

TEST(ReadInstance, DecimalsAreExact) {
  std::string text = R"({"gamma": 0.1, "h": 1, "states": ["s"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": 0.3}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
  auto instance = read_instance_string(text);
  EXPECT_EQ(instance.mdp.gamma, Rational(1, 10));
  EXPECT_EQ(instance.mdp.reward(0, 0), Rational(3, 10));
}

TEST(ReadInstance, EpisodesAreCutBySlidingWindow) {
  // Episode A u A u B u A v B v A, h = 2: windows start at t = 0..3.
  std::string text = R"({"gamma": "1/2", "h": 2, "states": ["A", "B"], "actions": ["u", "v"],
    "transitions": {"A": {"u": {"A": "1/2", "B": "1/2"}, "v": {"B": 1}},
                    "B": {"u": {"A": 1}, "v": {"A": "1/2", "B": "1/2"}}},
    "data": {"episodes": [{"states": ["A", "A", "B", "A", "B", "A"], "actions": ["u", "u", "u", "v", "v"]}]}})";
  auto instance = read_instance_string(text);
  auto starts = start_distribution(instance.data);
  EXPECT_EQ(starts.at(0), Rational(3, 4));
  EXPECT_EQ(starts.at(1), Rational(1, 4));
  auto m = data_marginals(instance.mdp, instance.data, 0, 2);
  // From A: windows (A,u,A,u,B), (A,u,B,u,A), (A,v,B,v,A).
  EXPECT_EQ(m.state_action[1].at({0, 0}), Rational(1, 3));
  EXPECT_EQ(m.state_action[1].at({1, 0}), Rational(1, 3));
  EXPECT_EQ(m.state_action[1].at({1, 1}), Rational(1, 3));
  EXPECT_EQ(m.state[2].at(1), Rational(1, 3));
  EXPECT_EQ(m.state[2].at(0), Rational(2, 3));
}

TEST(ReadInstanceErrors, MalformedJsonGivesLineAndColumn) {
  auto e = read_error("{\n  \"gamma\": 0.5,\n  \"h\": }");
  EXPECT_NE(std::string(e.what()).find("malformed JSON at line 3"), std::string::npos) << e.what();
}

TEST(ReadInstanceErrors, UnknownNamesArePointedAt) {
  auto e = read_error(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"Q": 1},
      "policy": {"A": {"u": 1}}}]})"));
  EXPECT_EQ(e.path, "data.components[0].start.Q");
  EXPECT_NE(std::string(e.what()).find("unknown state 'Q'"), std::string::npos);
  e = read_error(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"w": 1}}}]})"));
  EXPECT_EQ(e.path, "data.components[0].policy.A.w");
  EXPECT_NE(std::string(e.what()).find("unknown action 'w'"), std::string::npos);
}

TEST(ReadInstanceErrors, ProbabilitiesMustBeADistribution) {
  auto e = read_error(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": "1/2", "v": "1/3"}, "B": {"u": 1}, "C": {"v": 1}}}]})"));
  EXPECT_EQ(e.path, "data.components[0].policy.A");
  EXPECT_NE(std::string(e.what()).find("sum to 5/6"), std::string::npos) << e.what();
  e = read_error(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": "-1/2", "v": "3/2"}}}]})"));
  EXPECT_NE(std::string(e.what()).find("negative"), std::string::npos) << e.what();
}

TEST(ReadInstanceErrors, FloatingModesAcceptASumWithinTheTolerance) {
  std::string almost = test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": "0.3333333333", "v": "0.6666666666"}, "B": {"u": 1}, "C": {"v": 1}}}]})");
  read_error(almost);  // exact mode: 0.9999999999 is not 1
  ReadOptions tolerant{Rational(1, 1000000000)};
  EXPECT_NO_THROW(read_instance_string(almost, tolerant));
}

TEST(ReadInstanceErrors, RewardsMustBeFiniteNumbers) {
  std::string text = R"({"gamma": 0.5, "h": 1, "states": ["s"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": "inf"}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
  auto e = read_error(text);
  EXPECT_EQ(e.path, "rewards.s.a");
  EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos);
}

TEST(ReadInstanceErrors, NegativeRewardsAreAllowed) {
  std::string text = R"({"gamma": 0.5, "h": 1, "states": ["s"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": "-7/2"}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
  EXPECT_EQ(read_instance_string(text).mdp.reward(0, 0), Rational(-7, 2));
}

TEST(ReadInstanceErrors, GammaAndHMustBeInRange) {
  auto base = [](const std::string& gamma, const std::string& h) {
    return R"({"gamma": )" + gamma + R"(, "h": )" + h + R"(, "states": ["s"], "actions": ["a"],
      "transitions": {"s": {"a": {"s": 1}}},
      "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
  };
  EXPECT_EQ(read_error(base("1", "1")).path, "gamma");
  EXPECT_EQ(read_error(base("-0.1", "1")).path, "gamma");
  EXPECT_EQ(read_error(base("0.5", "0")).path, "h");
  EXPECT_EQ(read_error(base("0.5", "1.5")).path, "h");
  EXPECT_NO_THROW(read_instance_string(base("0", "1")));
}

TEST(ReadInstanceErrors, UnavailableActionsCannotBeUsed) {
  std::string text = R"({"gamma": 0.5, "h": 1, "states": ["s", "t"], "actions": ["a", "b"],
    "transitions": {"s": {"a": {"t": 1}}, "t": {"a": {"s": 1}, "b": {"t": 1}}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"b": 1}}}]}})";
  auto e = read_error(text);
  EXPECT_EQ(e.path, "data.components[0].policy.s.b");
  EXPECT_NE(std::string(e.what()).find("unavailable at state 's'"), std::string::npos);
}

TEST(ReadInstanceErrors, EveryStateNeedsAnAction) {
  std::string text = R"({"gamma": 0.5, "h": 1, "states": ["s", "t"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
  EXPECT_EQ(read_error(text).path, "transitions.t");
}

TEST(ReadInstanceErrors, SegmentStepsMustBePossibleUnderT) {
  auto e = read_error(test::fork_mdp(R"({"segments": [{"states": ["A", "A", "A"], "actions": ["u", "u"]}]})"));
  EXPECT_EQ(e.path, "data.segments[0].actions[0]");
  EXPECT_NE(std::string(e.what()).find("probability 0 under T"), std::string::npos) << e.what();
}

TEST(ReadInstanceErrors, EpisodesShorterThanHAreRejected) {
  auto e = read_error(test::fork_mdp(R"({"episodes": [{"states": ["A", "B"], "actions": ["u"]}]})"));
  EXPECT_EQ(e.path, "data.episodes[0].actions");
  EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
}

TEST(ReadInstanceErrors, DuplicateKeysAndUnknownFields) {
  EXPECT_NE(std::string(read_error(R"({"gamma": 0.5, "gamma": 0.6})").what()).find("duplicate key"), std::string::npos);
  EXPECT_EQ(read_error(test::fork_mdp(test::fork_components).replace(1, 0, R"("gama": 1, )")).path, "gama");
}

TEST(WriteInstance, RoundTripsEveryRepresentation) {
  for (const char* data : {test::fork_components, test::fork_segments}) {
    auto instance = read_instance_string(test::fork_mdp(data));
    auto again = read_instance_string(write_instance_json(instance));
    EXPECT_EQ(write_instance_json(again), write_instance_json(instance));
    EXPECT_EQ(again.mdp.transition_probability(0, 1, 2), Rational(1, 2));
    EXPECT_EQ(data_marginals(again.mdp, again.data, 0, 2).state_action[1],
              data_marginals(instance.mdp, instance.data, 0, 2).state_action[1]);
  }
}
