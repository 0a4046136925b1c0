// The bodies of solvers/chunk_choice.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/chunk_choice.hpp"

#include "mdp/chunk_tree.hpp"

namespace olc {

template <class S>
std::optional<Option<S>> blind_rollout(const Mdp<S>& mdp, int start, const std::vector<int>& chunk) {
  std::map<int, S> d{{start, S(1)}};
  Option<S> o{S(0), S(1), {}};
  for (int a : chunk) {
    std::map<int, S> next;
    for (const auto& [x, p] : d) {
      if (!mdp.available(x, a)) return std::nullopt;
      o.reward += o.discount * p * mdp.reward(x, a);
      for (const auto& t : mdp.next(x, a)) {
        auto [it, inserted] = next.try_emplace(t.next, p * t.probability);
        if (!inserted) it->second += p * t.probability;
      }
    }
    o.discount *= mdp.gamma;
    d = std::move(next);
  }
  for (const auto& [x, p] : d) o.next.push_back({x, p});
  return o;
}

template <class S>
ChunkChoiceSolution<S> solve_chunk_choice(const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& fixed,
                                          bool maximize, std::uint64_t max_nodes, const char* what) {
  const int n = mdp.num_states();
  const S tolerance = improvement_tolerance<S>();
  ChunkChoiceSolution<S> out;
  out.value.assign(static_cast<std::size_t>(n), S(0));
  out.option.assign(static_cast<std::size_t>(n), 0);
  out.free_chunk.assign(static_cast<std::size_t>(n), {});
  std::vector<Option<S>> free_option(static_cast<std::size_t>(n));
  auto is_free = [&](int s) { return fixed[static_cast<std::size_t>(s)].empty(); };
  auto better = [&](const S& candidate, const S& incumbent) {
    return maximize ? candidate > incumbent + tolerance : candidate < incumbent - tolerance;
  };

  // U[j](s): the j-step closed-loop optimum (max or min) with terminal value V.
  auto closed_loop_bounds = [&](const std::vector<S>& terminal) {
    std::vector<std::vector<S>> U{terminal};
    for (int j = 1; j <= h; ++j) {
      std::vector<S> next(static_cast<std::size_t>(n));
      for (int s = 0; s < n; ++s) {
        bool first = true;
        for (int a = 0; a < mdp.num_actions(); ++a) {
          if (!mdp.available(s, a)) continue;
          S q = mdp.reward(s, a);
          for (const auto& t : mdp.next(s, a))
            q += mdp.gamma * t.probability * U.back()[static_cast<std::size_t>(t.next)];
          if (first || (maximize ? q > next[static_cast<std::size_t>(s)] : q < next[static_cast<std::size_t>(s)]))
            next[static_cast<std::size_t>(s)] = q, first = false;
        }
      }
      U.push_back(std::move(next));
    }
    return U;
  };

  // The best chunk at s beating `incumbent` (any chunk, the best one, when
  // `any`); nullopt if none. An explicit stack of prefixes: the depth is h.
  auto search = [&](int s, const std::vector<std::vector<S>>& U, S incumbent, bool any) {
    std::optional<std::vector<int>> found;
    struct Node {
      SparseDistribution<S> law;
      S reward, discount;
      std::vector<int> prefix;
    };
    std::vector<Node> stack;
    stack.push_back({{{s, S(1)}}, S(0), S(1), {}});
    while (!stack.empty()) {
      Node node = std::move(stack.back());
      stack.pop_back();
      if ((out.nodes & 1023) == 0) run_control().check();
      if (++out.nodes > max_nodes)
        throw ChunkLimitError(std::string(what) + ": the chunk search visited more than " + std::to_string(max_nodes) +
                              " prefixes");
      const int k = static_cast<int>(node.prefix.size());
      // The discount multiplies each sum once, not each term (exact
      // arithmetic pays a gcd per product).
      auto discounted = [&](const std::vector<S>& terminal) {
        S sum(0);
        for (const auto& [x, p] : node.law) sum += p * terminal[static_cast<std::size_t>(x)];
        return node.reward + node.discount * sum;
      };
      if (k == h) {
        S v = discounted(out.value);
        if ((any && !found) || better(v, incumbent)) incumbent = v, found = node.prefix;
        continue;
      }
      S bound = discounted(U[static_cast<std::size_t>(h - k)]);
      if (!(any && !found) && !better(bound, incumbent)) continue;
      // Children pushed in reverse so that action 0 is explored first.
      for (int a = mdp.num_actions() - 1; a >= 0; --a) {
        bool executable = true;
        for (const auto& [x, p] : node.law) executable = executable && mdp.available(x, a);
        if (!executable) continue;
        Node child{{}, {}, node.discount * mdp.gamma, node.prefix};
        S reward(0);
        auto& law = scratch_accumulator<S>(kForwardSlot, static_cast<std::size_t>(n));
        for (const auto& [x, p] : node.law) {
          if (mdp.reward(x, a) != S(0)) reward += p * mdp.reward(x, a);
          for (const auto& t : mdp.next(x, a)) law.add(t.next, p * t.probability);
        }
        child.law = law.take();
        child.reward = node.reward + node.discount * reward;
        child.prefix.push_back(a);
        stack.push_back(std::move(child));
      }
    }
    return found;
  };

  auto model_of_choice = [&]() {
    SemiMdp<S> model;
    model.options.resize(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s)
      model.options[static_cast<std::size_t>(s)] = {
          is_free(s)
              ? free_option[static_cast<std::size_t>(s)]
              : fixed[static_cast<std::size_t>(s)][static_cast<std::size_t>(out.option[static_cast<std::size_t>(s)])]};
    return model;
  };
  const std::vector<int> zeros(static_cast<std::size_t>(n), 0);

  {
    auto U = closed_loop_bounds(out.value);
    for (int s = 0; s < n; ++s) {
      if (!is_free(s)) continue;
      auto c = search(s, U, S(0), true);
      if (!c)
        throw UndefinedQuantity(std::string(what) + ": no action chunk of length " + std::to_string(h) +
                                " can be executed blind from '" + mdp.state_names[static_cast<std::size_t>(s)] + "'");
      out.free_chunk[static_cast<std::size_t>(s)] = *c;
      free_option[static_cast<std::size_t>(s)] = *blind_rollout(mdp, s, *c);
    }
  }
  for (;;) {
    auto model = model_of_choice();
    // One option per state: a policy evaluation (value iteration in double,
    // where a dense solve would not scale).
    if constexpr (ScalarTraits<S>::iterative_solves)
      out.value = detail::value_iteration(model, maximize, value_iteration_target, &out.value)
                      .value;  // from the last policy's value
    else
      out.value = evaluate_choice(model, zeros);
    auto U = closed_loop_bounds(out.value);
    bool changed = false;
    for (int s = 0; s < n; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (is_free(s)) {
        if (auto c = search(s, U, option_value(free_option[i], out.value), false)) {
          out.free_chunk[i] = *c;
          free_option[i] = *blind_rollout(mdp, s, *c);
          changed = true;
        }
        continue;
      }
      const auto& options = fixed[i];
      S best = option_value(options[static_cast<std::size_t>(out.option[i])], out.value);
      for (int o = 0; o < static_cast<int>(options.size()); ++o) {
        S q = option_value(options[static_cast<std::size_t>(o)], out.value);
        if (better(q, best)) best = q, out.option[i] = o, changed = true;
      }
    }
    if (!changed) {
      if constexpr (!is_exact<S>())
        out.error_bound = certified_error(model, out.value, maximize) + tolerance / (S(1) - power(mdp.gamma, h));
      break;
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_CHUNK_CHOICE_INSTANTIATIONS, )

}  // namespace olc
