// Uses the installed olc::kernel: reads an instance (olc-mdp/1 JSON), prints
// V* exactly and checks that it satisfies the Bellman optimality equation
// V*(s) = max_a r(s, a) + gamma sum_s' T(s' | s, a) V*(s') exactly.
// Exit 0 and "N states" on the first line when it does; 1 otherwise.
#include <exception>
#include <iostream>
#include <optional>

#include "mdp/json_io.hpp"
#include "olc/version.hpp"
#include "solvers/optimal.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: olc_consumer FILE.json\n";
    return 2;
  }
  try {
    const auto instance = olc::read_instance_file(argv[1]);
    const auto& mdp = instance.mdp;
    const auto optimal = olc::optimal_values(mdp);
    std::cout << mdp.num_states() << " states (olc " << olc::version_string() << ")\n";
    bool ok = optimal.V.size() == static_cast<std::size_t>(mdp.num_states());
    for (int s = 0; ok && s < mdp.num_states(); ++s) {
      std::optional<olc::Rational> best;
      for (int a = 0; a < mdp.num_actions(); ++a) {
        if (!mdp.available(s, a)) continue;
        olc::Rational q = mdp.reward(s, a);
        for (const auto& t : mdp.next(s, a))
          q += mdp.gamma * t.probability * optimal.V[static_cast<std::size_t>(t.next)];
        if (!best || q > *best) best = q;
      }
      const auto& v = optimal.V[static_cast<std::size_t>(s)];
      std::cout << "V*(" << mdp.state_names[static_cast<std::size_t>(s)] << ") = " << olc::to_text(v) << "\n";
      if (!best || *best != v) {
        std::cerr << "olc_consumer: V* is not a fixed point of the Bellman optimality operator at state "
                  << mdp.state_names[static_cast<std::size_t>(s)] << "\n";
        ok = false;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "olc_consumer: " << e.what() << "\n";
    return 1;
  }
}
