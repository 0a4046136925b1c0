// Exact V* alone: reads each olc-mdp/1 file exactly and times
// solve_semi_mdp on its primitive model in Rational (and, with --mpfr, in
// MPFR of 50 digits), printing states, transitions, seconds, the method and
// the policy-iteration rounds. Not a ctest suite: a timing driver for
// docs/performance.md.
//   ./build/bench/bench_exact_solve [--mpfr] FILE...
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>

#include "mdp/json_io.hpp"
#include "solvers/optimal.hpp"

namespace {

template <class S>
void time_solve(const char* file, const olc::SemiMdp<S>& model, const char* scalar) {
  std::size_t transitions = 0;
  for (const auto& options : model.options)
    for (const auto& o : options) transitions += o.next.size();
  const auto start = std::chrono::steady_clock::now();
  const auto solution = olc::solve_semi_mdp(model, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s  %s  %d states  %zu transitions  %.3f s  %d rounds  %s\n", file, scalar, model.size(), transitions,
              seconds, solution.policy_rounds, solution.method.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  bool mpfr = false;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--mpfr") == 0) {
        mpfr = true;
        continue;
      }
      const auto instance = olc::read_instance_file(argv[i]);
      const auto model = olc::primitive_model(instance.mdp);
      time_solve(argv[i], model, "exact");
      if (mpfr) {
        olc::Mpfr::default_precision(50);
        olc::SemiMdp<olc::Mpfr> converted;
        converted.options.resize(model.options.size());
        for (std::size_t s = 0; s < model.options.size(); ++s)
          for (const auto& o : model.options[s]) {
            olc::Option<olc::Mpfr> m{
                olc::from_rational<olc::Mpfr>(o.reward), olc::from_rational<olc::Mpfr>(o.discount), {}};
            for (const auto& [t, p] : o.next) m.next.push_back({t, olc::from_rational<olc::Mpfr>(p)});
            converted.options[s].push_back(std::move(m));
          }
        time_solve(argv[i], converted, "mpfr");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_exact_solve: %s\n", e.what());
    return 2;
  }
  return 0;
}
