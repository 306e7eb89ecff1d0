// Local search for maps beyond the exact solver: simulated annealing over action sequences, started from the
// greedy and beam episodes (and any other given), and the solver that picks exact DP or search.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/Random.h"
#include "core/grid/GreedyCompletion.h"
#include "core/grid/GridSolver.h"

namespace eurosim::grid {
namespace {

/// Boxes whose replacement or insertion a move considers: the nearest few of a box.
constexpr int kNeighbours = 8;

class Annealer {
 public:
  Annealer(const GridEnv& env, Objective objective, std::uint64_t seed)
      : env_(env), objective_(objective), greedy_(env), rng_(seed), root_(env.initial_state()) {
    greedy_.prepare(root_, start_);
    const GridSpec& g = env.spec();
    const int n = static_cast<int>(g.boxes.size());
    for (int b = 0; b < n; ++b) {
      std::vector<std::pair<int, int>> order;
      for (int o = 0; o < n; ++o) {
        if (o != b) order.emplace_back(env.box_distance(o, g.boxes[static_cast<std::size_t>(b)]), o);
      }
      std::sort(order.begin(), order.end());
      std::vector<int> near;
      for (std::size_t i = 0; i < order.size() && i < kNeighbours; ++i) near.push_back(order[i].second);
      neighbours_.push_back(std::move(near));
    }
  }

  /// An episode and its score.
  struct Episode {
    std::vector<GridAction> actions;
    double score = -INFINITY;
  };

  /// `plan` repaired and completed greedily (GreedyCompletion::complete_plan).
  Episode evaluate(const std::vector<GridAction>& plan) {
    Episode e;
    const OutcomeGain g = greedy_.complete_plan(start_, plan, &e.actions);
    GridOutcome o = root_.outcome;
    o.delivered += g.delivered;
    o.picked += g.picked;
    o.updates += g.updates;
    e.score = objective_value(o, objective_);
    return e;
  }

  /// Simulated annealing from `start` for `iterations` moves (fewer when `stop` says so, checked every 256),
  /// temperature falling geometrically from 10 to 0.1 points; after a tenth of the budget without a better
  /// episode the walk returns to its best. Returns the best episode met.
  template <class Stop>
  Episode anneal(const std::vector<GridAction>& start, std::uint64_t iterations, double target, Stop&& stop,
                 std::uint64_t& done) {
    Episode current = evaluate(start);
    Episode best = current;
    std::uint64_t last_better = 0;
    const double t0 = 10.0, t1 = 0.1;
    for (std::uint64_t it = 0; it < iterations; ++it) {
      if ((it & 255) == 0 && stop()) break;
      ++done;
      const double temperature = t0 * std::pow(t1 / t0, static_cast<double>(it) / static_cast<double>(iterations));
      Episode next = evaluate(mutate(current.actions));
      const double delta = next.score - current.score;
      if (delta >= 0 || rng_.uniform() < std::exp(delta / temperature)) current = std::move(next);
      if (current.score > best.score) {
        best = current;
        last_better = it;
        if (best.score >= target) break;
      } else if (it - last_better > iterations / 10) {
        current = best;
        last_better = it;
      }
    }
    return best;
  }

 private:
  std::size_t pick_index(std::size_t size) { return static_cast<std::size_t>(rng_.below(size)); }
  /// A position near `i` (within 8) half of the time, anywhere otherwise.
  std::size_t near_index(std::size_t i, std::size_t size) {
    if (rng_.below(2) == 0) return pick_index(size);
    const long lo = std::max<long>(0, static_cast<long>(i) - 8);
    const long hi = std::min<long>(static_cast<long>(size) - 1, static_cast<long>(i) + 8);
    return static_cast<std::size_t>(lo + static_cast<long>(rng_.below(static_cast<std::uint64_t>(hi - lo + 1))));
  }

  /// One random move on a copy of `plan`.
  std::vector<GridAction> mutate(const std::vector<GridAction>& plan) {
    std::vector<GridAction> p = plan;
    if (p.empty()) return p;
    const GridSpec& g = env_.spec();
    const std::size_t i = pick_index(p.size());
    const std::size_t j = near_index(i, p.size());
    const std::uint64_t kind = rng_.below(100);
    if (kind < 20) {  // swap
      std::swap(p[i], p[j]);
    } else if (kind < 40) {  // relocate one action
      const GridAction a = p[i];
      p.erase(p.begin() + static_cast<long>(i));
      p.insert(p.begin() + static_cast<long>(std::min(j, p.size())), a);
    } else if (kind < 50) {  // reverse a segment
      std::reverse(p.begin() + static_cast<long>(std::min(i, j)), p.begin() + static_cast<long>(std::max(i, j)) + 1);
    } else if (kind < 60) {  // or-opt: move a segment of 2 or 3
      const std::size_t len = std::min<std::size_t>(2 + rng_.below(2), p.size() - i);
      std::vector<GridAction> seg(p.begin() + static_cast<long>(i), p.begin() + static_cast<long>(i + len));
      p.erase(p.begin() + static_cast<long>(i), p.begin() + static_cast<long>(i + len));
      p.insert(p.begin() + static_cast<long>(std::min(j, p.size())), seg.begin(), seg.end());
    } else if (kind < 85) {  // replace (60-75) or insert beside (75-85) a box with an unused neighbour
      if (p[i].kind != GridAction::Kind::PickBox || g.boxes.size() < 2) return p;
      used_.assign(g.boxes.size(), 0);
      for (const GridAction a : p) {
        if (a.kind == GridAction::Kind::PickBox) used_[static_cast<std::size_t>(a.target)] = 1;
      }
      const std::vector<int>& near = neighbours_[static_cast<std::size_t>(p[i].target)];
      const int o = near[pick_index(near.size())];
      if (used_[static_cast<std::size_t>(o)]) return p;
      if (kind < 75) {
        p[i].target = o;
      } else {
        p.insert(p.begin() + static_cast<long>(i + rng_.below(2)), GridAction{GridAction::Kind::PickBox, o});
      }
    } else if (kind < 93) {  // remove
      p.erase(p.begin() + static_cast<long>(i));
    } else {  // another stand: swap the stands of two deliveries, or take one not delivered to
      if (p[i].kind != GridAction::Kind::Deliver) return p;
      const int s = static_cast<int>(rng_.below(g.stands.size()));
      for (GridAction& a : p) {
        if (a.kind == GridAction::Kind::Deliver && a.target == s) a.target = p[i].target;
      }
      p[i].target = s;
    }
    return p;
  }

  const GridEnv& env_;
  Objective objective_;
  GreedyCompletion greedy_;
  Rng rng_;
  GridState root_;
  GreedyCompletion::Start start_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::uint8_t> used_;
};

}  // namespace

Solution solve_search(const GridEnv& env, Objective objective, const SearchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point began = Clock::now();
  bool timed_out = false;
  const auto stop = [&] {
    if (options.time_limit_s > 0.0 && std::chrono::duration<double>(Clock::now() - began).count() > options.time_limit_s) {
      timed_out = true;
    }
    return timed_out;
  };
  // Step 1. The bound and the constructive starts: greedy, beam.
  const double bound = upper_bound_of(env, objective);
  const Solution greedy = solve_greedy(env, objective);
  const Solution beam = solve_beam(env, objective, options.beam_width);
  std::vector<std::vector<GridAction>> starts = {greedy.actions, beam.actions};
  starts.insert(starts.end(), options.starts.begin(), options.starts.end());
  // Step 2. Annealing from each start, the budget shared equally.
  Annealer annealer(env, objective, options.seed);
  Annealer::Episode best{beam.actions, beam.score};
  std::uint64_t done = 0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Annealer::Episode e = annealer.evaluate(starts[k]);
    if (e.score > best.score) best = e;
    if (best.score >= bound - 1e-9 || stop()) break;
    const std::uint64_t share = options.iterations / starts.size() + (k == 0 ? options.iterations % starts.size() : 0);
    e = annealer.anneal(starts[k], share, bound - 1e-9, stop, done);
    if (e.score > best.score) best = std::move(e);
  }
  // Step 3. The result, replayed in the environment.
  Solution sol;
  sol.actions = std::move(best.actions);
  GridState end;
  replay(env, sol.actions, end);
  sol.outcome = end.outcome;
  sol.score = objective_value(end.outcome, objective);
  sol.upper_bound = std::max(sol.score, bound);
  sol.status = sol.score >= sol.upper_bound - 1e-9 ? SolveStatus::Optimal : SolveStatus::BestKnown;
  sol.states = beam.states + done;
  sol.iterations = done;
  sol.stopped_by_time = timed_out;
  return sol;
}

Solution solve_best(const GridEnv& env, Objective objective, ExactSolverLimits limits, const SearchOptions& options) {
  if (exact_state_count(env.spec()) <= std::min(limits.auto_max_states, limits.max_states)) {
    const Solution exact = solve_exact(env, objective, limits);
    if (exact.status != SolveStatus::TooLarge) return exact;
  }
  return solve_search(env, objective, options);
}

}  // namespace eurosim::grid
