// Small hand-checked instances shared by the test suites.
#pragma once

#include <string>

namespace olc::test {

// A --u/v--> {B, C} (1/2 each), B, C --u/v--> A; behaviour: uniform at A,
// u at B, v at C, from A; h = 2. Hand-computed: P_D(s1, a1 | A) =
// {(B,u): 1/2, (C,v): 1/2}; P°_D(s1, a1 | A) uniform on {B,C} x {u,v};
// weak eps = 1/2 (h' = 1); strong eps = 1/2.
inline std::string fork_mdp(const std::string& data) {
  return R"({
    "format": "olc-mdp/1", "gamma": "9/10", "h": 2,
    "states": ["A", "B", "C"], "actions": ["u", "v"],
    "transitions": {
      "A": {"u": {"B": "1/2", "C": "1/2"}, "v": {"B": 0.5, "C": 0.5}},
      "B": {"u": {"A": 1}, "v": {"A": 1}},
      "C": {"u": {"A": 1}, "v": {"A": 1}}
    },
    "rewards": {"B": {"u": 1}, "C": {"u": "0.25"}},
    "data": )" +
         data + "}";
}

inline const char* fork_components = R"({"components": [
    {"name": "behaviour", "weight": 1, "start": {"A": 1},
     "policy": {"A": {"u": "1/2", "v": "1/2"}, "B": {"u": 1}, "C": {"v": 1}}}]})";

inline const char* fork_segments = R"({"segments": [
    {"states": ["A", "B", "A"], "actions": ["u", "u"]},
    {"states": ["A", "C", "A"], "actions": ["u", "v"], "weight": 1},
    {"states": ["A", "B", "A"], "actions": ["v", "u"], "weight": "1"},
    {"states": ["A", "C", "A"], "actions": ["v", "v"]}]})";

inline const char* fork_episodes = R"({"episodes": [
    {"states": ["A", "B", "A"], "actions": ["u", "u"], "weight": 2},
    {"states": ["A", "C", "A"], "actions": ["u", "v"], "weight": 2},
    {"states": ["A", "B", "A"], "actions": ["v", "u"], "weight": 2},
    {"states": ["A", "C", "A"], "actions": ["v", "v"], "weight": 2}]})";

}  // namespace olc::test
