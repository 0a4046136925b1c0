// An exact input that the floating modes cannot hold: a number whose double
// is infinite, or a non-zero number that underflows to 0 (a positive
// probability would silently become an impossible event). Checked before a
// double run, naming the JSON path; MPFR's exponent range holds any input the
// reader accepts.
#pragma once

#include <cmath>
#include <string>

#include "mdp/data.hpp"

namespace olc {

// Its double holds q: finite, and not 0 unless q is.
inline bool fits_double(const Rational& q) {
  const double d = q.convert_to<double>();
  return std::isfinite(d) && (d != 0 || q == 0);
}

inline void require_double(const Rational& q, const std::string& path) {
  if (fits_double(q)) return;
  if (!std::isfinite(q.convert_to<double>()))
    throw InputError(path,
                     "the value does not fit a double (its magnitude exceeds 1.8e308); use --scalar exact or "
                     "--scalar mpfr");
  throw InputError(path,
                   "the value is non-zero but underflows to 0 in a double; use --scalar exact or "
                   "--scalar mpfr");
}

inline void require_double(const DataDistribution<Rational>& data, const Mdp<Rational>& mdp) {
  auto state = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto action = [&](int a) { return mdp.action_names[static_cast<std::size_t>(a)]; };
  for (const auto& c : data.components) {
    require_double(c.weight, c.json_path + ".weight");
    for (const auto& [s, p] : c.start) require_double(p, c.json_path + ".start." + state(s));
    if (const auto* m = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour)) {
      for (std::size_t k = 0; k < m->steps.size(); ++k)
        for (std::size_t s = 0; s < m->steps[k].at_state.size(); ++s)
          for (const auto& [a, p] : m->steps[k].at_state[s])
            require_double(p, c.json_path +
                                  (m->steps.size() == 1 ? ".policy." : ".policy_steps[" + std::to_string(k) + "].") +
                                  state(static_cast<int>(s)) + "." + action(a));
    } else if (const auto* o = std::get_if<OpenLoopBehaviour<Rational>>(&c.behaviour)) {
      for (std::size_t s = 0; s < o->chunks_at.size(); ++s)
        for (std::size_t j = 0; j < o->chunks_at[s].size(); ++j)
          require_double(o->chunks_at[s][j].probability,
                         c.json_path + ".chunks." + state(static_cast<int>(s)) + "[" + std::to_string(j) + "].p");
    } else {
      const auto& e = std::get<EmpiricalBehaviour<Rational>>(c.behaviour);
      for (std::size_t i = 0; i < e.segments.size(); ++i)
        require_double(e.segments[i].weight, c.json_path + " (segment " + std::to_string(i) + ") weight");
    }
  }
}

inline void require_double(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  require_double(mdp.gamma, "gamma");
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      const std::string at =
          mdp.state_names[static_cast<std::size_t>(s)] + "." + mdp.action_names[static_cast<std::size_t>(a)];
      require_double(mdp.reward(s, a), "rewards." + at);
      for (const auto& t : mdp.next(s, a))
        require_double(t.probability, "transitions." + at + "." + mdp.state_names[static_cast<std::size_t>(t.next)]);
    }
  require_double(instance.data, mdp);
  if (instance.data_star) require_double(*instance.data_star, mdp);
}

}  // namespace olc
