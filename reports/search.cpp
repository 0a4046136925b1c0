#include "reports/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "solvers/optimal.hpp"

namespace olc::reports {

namespace {

// How a result's instance is assembled from the searched pieces, so that the
// hypotheses the search cannot move (D* optimal, the mixture's shape) hold by
// construction; everything else is computed by the result's module.
enum class Family {
  plain,      // D = the random components (thm:bcvbias, thm:ddyn-con)
  star_only,  // D random, data_star = D* (corollary:vb)
  strong,     // D = w* D* + (1-w*) random, data_star = D* (thm:suboptact, thm:suboptdqc, thm:compare)
  flagged,    // D = w* D* + (1-w*) random, D* flagged optimal (thm:optvar)
  mix,        // D = beta D* + (1-beta) D°, D* flagged optimal, D° open-loop (thm:ssf-bound)
};

struct LabelFamily {
  const char* label;
  Family family;
  bool chunks;  // the row needs the chunk analyses (AnalysisOptions::chunks)
};

const LabelFamily families[] = {
    {"thm:bcvbias", Family::plain, false},   {"corollary:vb", Family::star_only, false},
    {"thm:suboptact", Family::strong, true}, {"thm:compare", Family::strong, true},
    {"thm:suboptdqc", Family::strong, true}, {"thm:optvar", Family::flagged, true},
    {"thm:ddyn-con", Family::plain, false},  {"thm:ssf-bound", Family::mix, true},
};

const LabelFamily* find_family(const std::string& label) {
  for (const auto& f : families)
    if (label == f.label) return &f;
  return nullptr;
}

using Counts = std::vector<int>;  // a distribution as counts summing to the resolution (or any positive sum)

enum class ComponentKind { stationary, time_indexed, open_loop };

struct ChunkGene {
  std::vector<int> actions;
  int count;
};

struct ComponentGene {
  ComponentKind kind = ComponentKind::stationary;
  int weight = 1;
  std::vector<std::vector<Counts>> policy;     // [step][state]: counts over actions
  std::vector<std::vector<ChunkGene>> chunks;  // [state]: open-loop chunks
};

// Everything the search moves. D*'s policy counts are projected on the
// greedy actions of the MDP when the instance is built.
struct Genome {
  int gamma_twentieths = 18;        // when gamma is searched
  std::vector<Counts> transitions;  // [s * A + a]: counts over next states
  std::vector<int> rewards;         // [s * A + a]: r = count / resolution
  std::vector<ComponentGene> components;
  int star_weight = 0;              // w* = star_weight / resolution
  std::vector<Counts> star_policy;  // [step][...]: one Counts per state, steps * states entries
  int star_steps = 1;
  Counts star_start;  // D*'s start distribution (also D°'s for the mix family)
};

class Searcher {
 public:
  Searcher(const SearchOptions& o, const LabelFamily& f) : o_(o), f_(f), rng_(o.seed) {}

  int S() const { return o_.states; }
  int A() const { return o_.actions; }
  int q() const { return o_.resolution; }
  int segment_length() const { return o_.h; }  // n = h
  // thm:optvar's D* always starts everywhere: its coverage hypothesis (computed
  // by the module) then holds, while a smaller start support almost never
  // covers where D's random components go.
  bool star_everywhere() const { return o_.star_everywhere || f_.family == Family::flagged; }

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double unit() { return std::uniform_real_distribution<double>(0, 1)(rng_); }

  // Counts over `size` outcomes summing to `total`, on a random support.
  Counts random_counts(int size, int total) {
    std::vector<int> order(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i) order[static_cast<std::size_t>(i)] = i;
    std::shuffle(order.begin(), order.end(), rng_);
    const int support = uniform(1, std::min(size, total));
    Counts c(static_cast<std::size_t>(size), 0);
    for (int i = 0; i < support; ++i) c[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = 1;
    for (int left = total - support; left > 0; --left)
      ++c[static_cast<std::size_t>(order[static_cast<std::size_t>(uniform(0, support - 1))])];
    return c;
  }

  // Moves mass from a positive entry to another entry (possibly zero: the
  // support grows; moving all of it: the support shrinks).
  void transfer(Counts& c) {
    if (c.size() < 2) return;
    std::vector<int> positive;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c[i] > 0) positive.push_back(static_cast<int>(i));
    const int from = positive[static_cast<std::size_t>(uniform(0, static_cast<int>(positive.size()) - 1))];
    int to = uniform(0, static_cast<int>(c.size()) - 2);
    if (to >= from) ++to;
    const int have = c[static_cast<std::size_t>(from)];
    const double u = unit();
    const int amount = u < 0.6 ? 1 : u < 0.8 ? have : uniform(1, have);
    c[static_cast<std::size_t>(from)] -= amount;
    c[static_cast<std::size_t>(to)] += amount;
  }

  std::vector<int> random_chunk() {
    std::vector<int> chunk;
    for (int k = 0; k < segment_length(); ++k) chunk.push_back(uniform(0, A() - 1));
    return chunk;
  }

  ComponentKind random_kind() {
    switch (o_.representation) {
      case DataRepresentation::stationary:
        return ComponentKind::stationary;
      case DataRepresentation::time_indexed:
        return ComponentKind::time_indexed;
      case DataRepresentation::open_loop:
        return ComponentKind::open_loop;
      default:
        return static_cast<ComponentKind>(uniform(0, 2));
    }
  }

  ComponentGene random_component(ComponentKind kind) {
    ComponentGene c;
    c.kind = kind;
    c.weight = uniform(1, q());
    if (kind == ComponentKind::open_loop) {
      c.chunks.resize(static_cast<std::size_t>(S()));
      for (auto& at : c.chunks) {
        const int count = uniform(1, std::min(3, q()));
        const Counts p = random_counts(count, q());
        for (int j = 0; j < count; ++j)
          if (p[static_cast<std::size_t>(j)] > 0) at.push_back({random_chunk(), p[static_cast<std::size_t>(j)]});
      }
    } else {
      const int steps = kind == ComponentKind::stationary ? 1 : std::max(2, segment_length());
      c.policy.resize(static_cast<std::size_t>(steps));
      for (auto& step : c.policy)
        for (int s = 0; s < S(); ++s) step.push_back(random_counts(A(), q()));
    }
    return c;
  }

  Genome random_genome() {
    Genome g;
    g.gamma_twentieths = uniform(1, 19);
    for (int i = 0; i < S() * A(); ++i) {
      g.transitions.push_back(random_counts(S(), q()));
      g.rewards.push_back(uniform(0, q()));
    }
    const bool mix = f_.family == Family::mix;
    const int count = uniform(1, o_.components);
    for (int i = 0; i < count; ++i)
      g.components.push_back(random_component(mix ? ComponentKind::open_loop : random_kind()));
    if (f_.family != Family::plain) {
      g.star_steps = uniform(0, 1) ? 1 : std::max(2, segment_length());
      for (int i = 0; i < g.star_steps * S(); ++i) g.star_policy.push_back(random_counts(A(), q()));
      g.star_weight = mix ? uniform(1, q() - 1) : uniform(1, q());
      // D*'s start: every state (the sweeps' family) or a random support.
      g.star_start =
          star_everywhere() || uniform(0, 1) ? Counts(static_cast<std::size_t>(S()), 1) : random_counts(S(), q());
    }
    return g;
  }

  void mutate_once(Genome& g) {
    const bool star = f_.family != Family::plain;
    for (;;) {
      switch (uniform(0, 11)) {
        case 0:
        case 1:
          transfer(g.transitions[static_cast<std::size_t>(uniform(0, S() * A() - 1))]);
          return;
        case 2: {
          auto& r = g.rewards[static_cast<std::size_t>(uniform(0, S() * A() - 1))];
          r = unit() < 0.5 ? std::clamp(r + (uniform(0, 1) ? 1 : -1), 0, q()) : (uniform(0, 1) ? 0 : q());
          return;
        }
        case 3: {
          auto& c = g.components[static_cast<std::size_t>(uniform(0, static_cast<int>(g.components.size()) - 1))];
          if (c.kind == ComponentKind::open_loop) {
            auto& at = c.chunks[static_cast<std::size_t>(uniform(0, S() - 1))];
            auto& chunk = at[static_cast<std::size_t>(uniform(0, static_cast<int>(at.size()) - 1))];
            chunk.actions[static_cast<std::size_t>(uniform(0, segment_length() - 1))] = uniform(0, A() - 1);
          } else {
            auto& step = c.policy[static_cast<std::size_t>(uniform(0, static_cast<int>(c.policy.size()) - 1))];
            transfer(step[static_cast<std::size_t>(uniform(0, S() - 1))]);
          }
          return;
        }
        case 4: {  // open-loop chunk probabilities, or a chunk added or removed
          auto& c = g.components[static_cast<std::size_t>(uniform(0, static_cast<int>(g.components.size()) - 1))];
          if (c.kind != ComponentKind::open_loop) break;
          auto& at = c.chunks[static_cast<std::size_t>(uniform(0, S() - 1))];
          if (at.size() > 1 && unit() < 0.5) {
            Counts p;
            for (const auto& ch : at) p.push_back(ch.count);
            transfer(p);
            std::vector<ChunkGene> kept;
            for (std::size_t i = 0; i < at.size(); ++i)
              if (p[i] > 0) kept.push_back({at[i].actions, p[i]});
            at = kept;
          } else {
            auto& from = at[static_cast<std::size_t>(uniform(0, static_cast<int>(at.size()) - 1))];
            if (from.count < 2) break;
            const int amount = uniform(1, from.count - 1);
            from.count -= amount;
            at.push_back({random_chunk(), amount});
          }
          return;
        }
        case 5: {
          if (g.components.size() < 2) break;
          auto& c = g.components[static_cast<std::size_t>(uniform(0, static_cast<int>(g.components.size()) - 1))];
          c.weight = std::clamp(c.weight + (uniform(0, 1) ? 1 : -1), 1, q());
          return;
        }
        case 6: {  // a component replaced, added or removed
          const bool mix = f_.family == Family::mix;
          const double u = unit();
          if (u < 0.3 && static_cast<int>(g.components.size()) < o_.components)
            g.components.push_back(random_component(mix ? ComponentKind::open_loop : random_kind()));
          else if (u < 0.6 && g.components.size() > 1)
            g.components.erase(g.components.begin() + uniform(0, static_cast<int>(g.components.size()) - 1));
          else if (unit() < 0.2)
            g.components[static_cast<std::size_t>(uniform(0, static_cast<int>(g.components.size()) - 1))] =
                random_component(mix ? ComponentKind::open_loop : random_kind());
          else
            break;
          return;
        }
        case 7:
          if (!star) break;
          g.star_weight =
              std::clamp(g.star_weight + (uniform(0, 1) ? 1 : -1), 1, f_.family == Family::mix ? q() - 1 : q());
          return;
        case 8:
          if (!star) break;
          transfer(g.star_policy[static_cast<std::size_t>(uniform(0, static_cast<int>(g.star_policy.size()) - 1))]);
          return;
        case 9:
          if (!star || star_everywhere()) break;
          transfer(g.star_start);
          return;
        case 10:
          if (o_.gamma) break;
          g.gamma_twentieths = std::clamp(g.gamma_twentieths + (uniform(0, 1) ? 1 : -1), 1, 19);
          return;
        default:
          g.transitions[static_cast<std::size_t>(uniform(0, S() * A() - 1))] = random_counts(S(), q());
          return;
      }
    }
  }

  Genome mutate(const Genome& g) {
    Genome out = g;
    const int moves = unit() < 0.7 ? 1 : uniform(2, 4);
    for (int i = 0; i < moves; ++i) mutate_once(out);
    return out;
  }

  static StateDistribution<Rational> distribution(const Counts& c) {
    int total = 0;
    for (int x : c) total += x;
    StateDistribution<Rational> d;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c[i] > 0) d[static_cast<int>(i)] = Rational(c[i], total);
    return d;
  }

  static ActionDistribution<Rational> action_distribution(const Counts& c) {
    ActionDistribution<Rational> d;
    for (const auto& [a, p] : distribution(c)) d.push_back({a, p});
    return d;
  }

  Instance<Rational> build(const Genome& g) const {
    std::vector<std::string> states, actions;
    for (int s = 0; s < S(); ++s) states.push_back("s" + std::to_string(s));
    for (int a = 0; a < A(); ++a) actions.push_back("a" + std::to_string(a));
    Instance<Rational> instance;
    instance.h = o_.h;
    instance.n = o_.h;
    instance.mdp = make_mdp<Rational>(states, actions, o_.gamma ? *o_.gamma : Rational(g.gamma_twentieths, 20));
    auto& mdp = instance.mdp;
    for (int s = 0; s < S(); ++s)
      for (int a = 0; a < A(); ++a) {
        const auto i = static_cast<std::size_t>(s * A() + a);
        for (const auto& [t, p] : distribution(g.transitions[i])) set_transition(mdp, s, a, t, p);
        set_reward(mdp, s, a, Rational(g.rewards[i], q()));
      }
    int total_weight = 0;
    for (const auto& c : g.components) total_weight += c.weight;
    std::vector<Component<Rational>> random_components;
    for (const auto& gene : g.components) {
      Component<Rational> c;
      c.weight = Rational(gene.weight, total_weight);
      for (int s = 0; s < S(); ++s) c.start[s] = Rational(1, S());
      if (gene.kind == ComponentKind::open_loop) {
        OpenLoopBehaviour<Rational> b;
        b.chunks_at.resize(static_cast<std::size_t>(S()));
        for (int s = 0; s < S(); ++s) {
          const auto& at = gene.chunks[static_cast<std::size_t>(s)];
          int total = 0;
          for (const auto& ch : at) total += ch.count;
          for (const auto& ch : at)
            b.chunks_at[static_cast<std::size_t>(s)].push_back({ch.actions, Rational(ch.count, total)});
        }
        c.open_loop = true;
        c.name = "open-loop chunks";
        c.behaviour = std::move(b);
      } else {
        MarkovBehaviour<Rational> b;
        for (const auto& step : gene.policy) {
          StepPolicy<Rational> p;
          for (const auto& counts : step) p.at_state.push_back(action_distribution(counts));
          b.steps.push_back(std::move(p));
        }
        c.name = gene.kind == ComponentKind::stationary ? "stationary policy" : "time-indexed policy";
        c.behaviour = std::move(b);
      }
      random_components.push_back(std::move(c));
    }
    std::optional<Component<Rational>> star;
    if (f_.family != Family::plain) {
      // D*: the searched policy counts kept on the greedy actions (uniform
      // over them where none is kept), so D* is optimal by construction.
      const auto optimal = optimal_values(mdp);
      MarkovBehaviour<Rational> b;
      for (int k = 0; k < g.star_steps; ++k) {
        StepPolicy<Rational> p;
        for (int s = 0; s < S(); ++s) {
          const auto& greedy = optimal.greedy[static_cast<std::size_t>(s)];
          Counts kept(static_cast<std::size_t>(A()), 0);
          for (int a : greedy)
            kept[static_cast<std::size_t>(a)] =
                g.star_policy[static_cast<std::size_t>(k * S() + s)][static_cast<std::size_t>(a)];
          if (std::all_of(kept.begin(), kept.end(), [](int x) { return x == 0; }))
            for (int a : greedy) kept[static_cast<std::size_t>(a)] = 1;
          p.at_state.push_back(action_distribution(kept));
        }
        b.steps.push_back(std::move(p));
      }
      Component<Rational> c;
      c.name = "D* (optimal policy)";
      c.optimal = true;
      c.start = distribution(g.star_start);
      c.behaviour = std::move(b);
      star = std::move(c);
    }
    auto number = [](DataDistribution<Rational>& d, const std::string& path) {
      d.json_path = path;
      for (std::size_t i = 0; i < d.components.size(); ++i)
        d.components[i].json_path = path + ".components[" + std::to_string(i) + "]";
    };
    const Rational w(g.star_weight, q());
    switch (f_.family) {
      case Family::plain:
        instance.data.components = random_components;
        break;
      case Family::star_only:
        instance.data.components = random_components;
        star->weight = 1;
        instance.data_star.emplace();
        instance.data_star->components.push_back(*star);
        break;
      case Family::strong:
      case Family::flagged:
      case Family::mix: {
        if (f_.family == Family::mix)
          for (auto& c : random_components) c.start = star->start;  // one beta at every s_t
        star->weight = w;
        if (f_.family == Family::strong) {
          instance.data_star.emplace();
          instance.data_star->components.push_back(*star);
          instance.data_star->components[0].weight = 1;
        }
        instance.data.components.push_back(*star);
        if (w != 1)
          for (auto& c : random_components) {
            c.weight *= 1 - w;
            instance.data.components.push_back(c);
          }
        break;
      }
    }
    number(instance.data, "data");
    if (instance.data_star) number(*instance.data_star, "data_star");
    return instance;
  }

  // The double objective of a genome, or nothing out of scope. A row that
  // rounding leaves undecided (a hypothesis such as "eps = 0", or coverage
  // through near-ties) is re-decided exactly, as olc_check does
  // (recheck_exactly), when its double objective would matter: above
  // `worth_recheck` (the current point or the worst kept candidate, the lower).
  // Otherwise an undecided hypothesis counts as holding; the final exact
  // re-evaluation decides.
  std::optional<double> score(const Genome& g, double worth_recheck = -std::numeric_limits<double>::infinity()) {
    try {
      const auto exact = build(g);
      const auto instance = convert_instance<double>(exact);
      AnalysisOptions options;
      options.chunks = f_.chunks;
      auto a = analyse_instance(instance, options);
      auto value_of = [&]() -> std::optional<double> {
        const auto* row = find_row(a, o_.label);
        if (!row || row->hypotheses_hold == Truth::no) return std::nullopt;
        auto value = search_objective(*row, o_.objective);
        if (!value || !std::isfinite(*value)) return std::nullopt;
        return *value;
      };
      auto value = value_of();
      const auto* row = find_row(a, o_.label);
      if (value && *value > worth_recheck && row && needs_exact_recheck(*row)) {
        ++exact_rechecks_;
        recheck_exactly(a, exact, options);
        value = value_of();
      }
      return value;
    } catch (const std::exception&) {  // not closed, a limit: out of scope
      return std::nullopt;
    }
  }

  // The least objective worth an exact re-check: what would enter the pool.
  double pool_floor() const {
    return static_cast<int>(pool_.size()) < o_.exact_candidates ? -std::numeric_limits<double>::infinity()
                                                                : pool_.back().value;
  }

  struct Candidate {
    double value;
    Genome genome;
  };

  // Keeps the best distinct candidates (distinct double objectives).
  void remember(double value, const Genome& g) {
    for (const auto& c : pool_)
      if (c.value == value) return;
    if (static_cast<int>(pool_.size()) >= o_.exact_candidates && value <= pool_.back().value) return;
    pool_.push_back({value, g});
    std::sort(pool_.begin(), pool_.end(), [](const Candidate& x, const Candidate& y) { return x.value > y.value; });
    if (static_cast<int>(pool_.size()) > o_.exact_candidates) pool_.pop_back();
  }

  SearchResult run(const std::atomic<bool>* cancel, const std::function<void(const SearchProgress&)>& progress,
                   const std::function<void(const SearchProgress&)>& improved) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    SearchProgress p;
    double last_progress = 0;
    auto stop = [&] { return cancel && cancel->load(); };
    for (int restart = 0; restart < o_.restarts && !stop(); ++restart) {
      p.restart = restart + 1;
      const double until = o_.budget_seconds * (restart + 1) / o_.restarts;
      const std::uint64_t evaluations_until =
          o_.max_evaluations * static_cast<std::uint64_t>(restart + 1) / static_cast<std::uint64_t>(o_.restarts);
      auto slot_open = [&] {
        return elapsed() < until && (o_.max_evaluations == 0 || p.evaluations < evaluations_until) && !stop();
      };
      Genome current = random_genome();
      std::optional<double> current_value = score(current);
      ++p.evaluations;
      // A random start out of scope: redraw (a few times) before climbing.
      for (int tries = 0; !current_value && tries < 50 && slot_open(); ++tries) {
        current = random_genome();
        current_value = score(current);
        ++p.evaluations;
      }
      const double slot_start = elapsed();
      const std::uint64_t slot_first = p.evaluations;
      // The fraction of the slot left: of its evaluations under the cap (so
      // the path does not depend on the machine's speed), else of its time.
      auto slot_left = [&] {
        if (o_.max_evaluations != 0)
          return evaluations_until <= slot_first ? 0.0
                                                 : 1.0 - static_cast<double>(p.evaluations - slot_first) /
                                                             static_cast<double>(evaluations_until - slot_first);
        return std::max(0.0, 1.0 - (elapsed() - slot_start) / std::max(1e-9, until - slot_start));
      };
      while (slot_open()) {
        Genome next = current_value ? mutate(current) : random_genome();
        const auto value = score(next, std::min(pool_floor(), current_value.value_or(-1e300)));
        ++p.evaluations;
        if (value) {
          ++p.in_scope;
          remember(*value, next);
          if (!p.best || *value > *p.best) {
            p.best = *value;
            p.seconds = elapsed();
            if (improved) improved(p);
          }
          // Simulated annealing on the objective, cooling over the slot.
          const double left = std::max(0.0, slot_left());
          const double temperature = 0.02 * left * std::max(1e-3, std::fabs(current_value.value_or(1.0)));
          if (!current_value || *value >= *current_value ||
              (temperature > 0 && unit() < std::exp((*value - *current_value) / temperature))) {
            current = std::move(next);
            current_value = value;
          }
        }
        if (progress && elapsed() - last_progress >= 0.5) {
          last_progress = elapsed();
          p.seconds = last_progress;
          progress(p);
        }
      }
    }
    SearchResult result;
    result.evaluations = p.evaluations;
    result.in_scope = p.in_scope;
    result.interrupted = stop();
    result.exact_rechecks = exact_rechecks_;
    // Exact re-evaluation of the best candidates: the best exact objective
    // among those whose hypotheses all hold exactly.
    std::optional<Rational> best;
    for (const auto& c : pool_) {
      auto instance = build(c.genome);
      ++result.exact_evaluations;
      try {
        const auto a = analyse_instance(instance);
        const auto* row = find_row(a, o_.label);
        if (!row) continue;
        if (row->hypotheses_hold != Truth::yes) {
          for (const auto& h : row->hypotheses)
            if (h.holds != Truth::yes) result.rejection = "hypothesis '" + h.name + "' fails: " + h.witness;
          continue;
        }
        auto value = search_objective(*row, o_.objective);
        if (!value) result.rejection = "objective undefined (bound " + to_text(row->main().bound) + ")";
        if (!value || (best && *value <= *best)) continue;
        best = value;
        const auto& check = row->main();
        result.found = true;
        result.lower_bound = check.lower_bound;
        result.bound = check.bound;
        result.actual_lo = check.actual.lo;
        result.actual_hi = check.actual.hi;
        result.verdict = row->verdict;
        result.double_objective = c.value;
        result.difference = *search_objective(*row, SearchObjective::difference);
        result.ratio = search_objective(*row, SearchObjective::ratio);
        result.instance = std::move(instance);
      } catch (const std::exception& e) {
        result.rejection = e.what();
      }
    }
    result.seconds = elapsed();
    return result;
  }

 private:
  const SearchOptions& o_;
  const LabelFamily& f_;
  std::mt19937_64 rng_;
  std::vector<Candidate> pool_;
  std::uint64_t exact_rechecks_ = 0;
};

}  // namespace

const std::vector<std::string>& searchable_labels() {
  static const std::vector<std::string> labels = [] {
    std::vector<std::string> out;
    for (const auto& f : families) out.push_back(f.label);
    return out;
  }();
  return labels;
}

std::optional<std::string> search_options_error(const SearchOptions& o) {
  if (!find_family(o.label)) {
    std::string list;
    for (const auto& l : searchable_labels()) list += (list.empty() ? "" : ", ") + l;
    return "no search family for '" + o.label + "' (searchable: " + list + ")";
  }
  if (o.states < 1 || o.states > 8) return "--states must be in [1, 8]";
  if (o.actions < 1 || o.actions > 6) return "--actions must be in [1, 6]";
  if (o.h < 1 || o.h > 6) return "--h must be in [1, 6]";
  if (o.gamma && (*o.gamma < 0 || *o.gamma >= 1)) return "--gamma must lie in [0, 1)";
  if (o.resolution < 2 || o.resolution > 1000) return "--resolution must be in [2, 1000]";
  if (o.components < 1 || o.components > 6) return "--components must be in [1, 6]";
  if (!(o.budget_seconds > 0) || o.budget_seconds > 86400) return "--budget must be in (0, 86400] seconds";
  if (o.restarts < 1 || o.restarts > 100000) return "--restarts must be in [1, 100000]";
  if (o.exact_candidates < 1 || o.exact_candidates > 1000) return "--exact-candidates must be in [1, 1000]";
  if (o.label == "thm:compare" && o.h < 2) return "thm:compare needs n = h > 1 (def:suboptdata)";
  return std::nullopt;
}

SearchResult run_search(const SearchOptions& options, const std::atomic<bool>* cancel,
                        const std::function<void(const SearchProgress&)>& progress,
                        const std::function<void(const SearchProgress&)>& improved) {
  if (auto error = search_options_error(options)) throw std::invalid_argument(*error);
  Searcher searcher(options, *find_family(options.label));
  return searcher.run(cancel, progress, improved);
}

}  // namespace olc::reports
