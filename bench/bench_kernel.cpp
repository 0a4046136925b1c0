// Scale benchmarks, in double: what needs no chunks on a
// generated MDP with 10^5 states and 10^6 transitions, and the chunked
// quantities on h = 8 to 12 with tens of thousands of supported chunks.
// Run: ./build/bench/bench_kernel  (figures in docs/performance.md)
#include <benchmark/benchmark.h>

#include <random>

#include "properties/olc.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "properties/variability.hpp"
#include "solvers/chunk_values.hpp"

namespace {

using namespace olc;

// num_states states, 2 actions, `branching` successors per (s, a) near s
// (a ring with random offsets, so reachable sets stay local as in a real
// environment), rewards in [0, 1]; data: one stationary stochastic policy
// started uniformly everywhere.
Instance<double> generated(int num_states, int branching, int h, int start_every = 1) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> offset(-20, 20);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::string> states(static_cast<std::size_t>(num_states));
  for (int s = 0; s < num_states; ++s) states[static_cast<std::size_t>(s)] = std::to_string(s);
  Instance<double> instance;
  instance.h = instance.n = h;
  instance.mdp = make_mdp<double>(states, {"a", "b"}, 0.95);
  for (int s = 0; s < num_states; ++s)
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < branching; ++j)
        set_transition(instance.mdp, s, a, ((s + offset(rng)) % num_states + num_states) % num_states, 1.0 / branching);
      set_reward(instance.mdp, s, a, unit(rng));
    }
  Component<double> c;
  c.name = "behaviour";
  c.weight = 1;
  int starts = 0;
  for (int s = 0; s < num_states; s += start_every) ++starts;
  for (int s = 0; s < num_states; s += start_every) c.start[s] = 1.0 / starts;
  MarkovBehaviour<double> b;
  b.steps.resize(1);
  b.steps[0].at_state.resize(static_cast<std::size_t>(num_states));
  for (int s = 0; s < num_states; ++s) b.steps[0].at_state[static_cast<std::size_t>(s)] = {{0, 0.7}, {1, 0.3}};
  c.behaviour = b;
  instance.data.components.push_back(c);
  return instance;
}

const Instance<double>& large(int h) {
  static std::map<int, Instance<double>> cache;
  auto it = cache.find(h);
  if (it == cache.end()) it = cache.emplace(h, generated(100000, 5, h)).first;
  return it->second;
}

void BM_OptimalValues(benchmark::State& state) {
  const auto& instance = large(2);
  for (auto _ : state) benchmark::DoNotOptimize(optimal_values(instance.mdp).V.data());
}

void BM_WeakOlc(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(open_loop_consistency(instance.mdp, instance.data, instance.h, {false}).weak_eps);
}

void BM_BehaviourChunkValue(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(behaviour_chunk_value(instance.mdp, instance.data, instance.h).size());
}

void BM_ClonedChunkPolicyValue(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(cloned_chunk_policy_value(instance.mdp, instance.data, instance.h).lo.data());
}

void BM_LocalVariability(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  auto V = optimal_values(instance.mdp).V;
  for (auto _ : state) benchmark::DoNotOptimize(local_variability(instance.mdp, instance.data, instance.h, V).theta);
}

void BM_Shortcuts(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  auto V = optimal_values(instance.mdp).V;
  for (auto _ : state) benchmark::DoNotOptimize(stochastic_shortcuts(instance.mdp, instance.h, V).theta);
}

void BM_DeltaN(benchmark::State& state) {
  const auto& instance = large(static_cast<int>(state.range(0)));
  auto opt = optimal_values(instance.mdp);
  for (auto _ : state)
    benchmark::DoNotOptimize(data_suboptimality(instance.mdp, instance.data, instance.n, opt.V, opt.Q).delta);
}

// Chunked quantities: a small MDP (branching 2) with long chunks; the
// data starts everywhere, 16 x 2^h supported chunks.
const Instance<double>& chunked(int h) {
  static std::map<int, Instance<double>> cache;
  auto it = cache.find(h);
  if (it == cache.end()) it = cache.emplace(h, generated(16, 2, h)).first;
  return it->second;
}

void BM_StrongOlc(benchmark::State& state) {
  const auto& instance = chunked(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        open_loop_consistency(instance.mdp, instance.data, instance.h, {true, 10000000}).strong_eps);
  state.counters["chunks"] = static_cast<double>(check_chunk_limit(instance.mdp, instance.data, instance.h, 100000000));
}

void BM_ChunkedFixedPoint(benchmark::State& state) {
  const auto& instance = chunked(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(chunked_fixed_point(instance.mdp, instance.data, instance.h, 10000000).V.size());
}

void BM_OptimalChunkValue(benchmark::State& state) {
  const auto& instance = chunked(static_cast<int>(state.range(0)));
  std::uint64_t nodes = 0;
  for (auto _ : state) nodes = optimal_chunk_value(instance.mdp, instance.h).nodes;
  state.counters["prefix_nodes"] = static_cast<double>(nodes);
}

}  // namespace

BENCHMARK(BM_OptimalValues)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_WeakOlc)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BehaviourChunkValue)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ClonedChunkPolicyValue)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LocalVariability)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Shortcuts)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DeltaN)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_StrongOlc)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ChunkedFixedPoint)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_OptimalChunkValue)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
