// The upper bound of a grid map's optimum and the beam search for maps beyond the exact solver.
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <map>

#include "core/grid/GreedyCompletion.h"
#include "core/grid/GridSolver.h"

namespace eurosim::grid {
namespace {

/// The two smallest of a stream of distances.
struct TwoNearest {
  int d1 = INT_MAX, d2 = INT_MAX;
  void add(int d) {
    if (d < d1) {
      d2 = d1;
      d1 = d;
    } else if (d < d2) {
      d2 = d;
    }
  }
  int second() const { return d2 == INT_MAX ? d1 : d2; }
  /// Half the cheapest in-and-out pair: an interior node of a path arrives from one neighbour and leaves to
  /// another. With a single neighbour the node can only end the path (second() = d1 then).
  double half_pair() const { return d1 == INT_MAX ? 0.0 : 0.5 * (d1 + second()); }
};

double gain_value(const GridState& s, OutcomeGain g, Objective objective) {
  GridOutcome o = s.outcome;
  o.delivered += g.delivered;
  o.picked += g.picked;
  o.updates += g.updates;
  return objective_value(o, objective);
}

/// Identical situations reached by different sequences are merged, keeping the better one. The clock is
/// part of the situation only under a time limit (without one, fewer updates so far is simply better).
std::vector<std::uint8_t> signature(const GridEnv& env, const GridState& s) {
  std::vector<std::uint8_t> sig(s.box_available);
  sig.insert(sig.end(), s.stand_open.begin(), s.stand_open.end());
  sig.push_back(static_cast<std::uint8_t>(s.carried));
  for (const int v : {s.robot.x, s.robot.y, env.spec().time_limit_updates ? s.updates : 0}) {
    for (int byte = 0; byte < 4; ++byte) sig.push_back(static_cast<std::uint8_t>(static_cast<unsigned>(v) >> (8 * byte)));
  }
  return sig;
}

}  // namespace

double upper_bound_gain(const GridEnv& env, const GridState& s, Objective objective) {
  // The relaxation is stated in GridSolver.h. Step 1: each node's charge.
  const GridSpec& g = env.spec();
  if (env.is_terminal(s)) return 0.0;
  std::vector<int> boxes, stands;
  for (std::size_t b = 0; b < g.boxes.size(); ++b) {
    if (s.box_available[b] && !env.is_threatened(static_cast<int>(b))) boxes.push_back(static_cast<int>(b));
  }
  for (std::size_t t = 0; t < g.stands.size(); ++t) {
    if (s.stand_open[t]) stands.push_back(static_cast<int>(t));
  }
  std::vector<double> box_cost, stand_cost;
  int largest_second = 0;
  TwoNearest robot;
  const auto charge = [&](const TwoNearest& n, std::vector<double>& out) {
    out.push_back(1.0 + n.half_pair());
    if (n.d1 != INT_MAX) largest_second = std::max(largest_second, n.second());
  };
  for (const int b : boxes) {
    const Cell at = g.boxes[static_cast<std::size_t>(b)];
    TwoNearest n;
    n.add(env.box_distance(b, s.robot));
    robot.add(env.box_distance(b, s.robot));
    for (const int o : boxes) {
      if (o != b) n.add(env.box_distance(o, at));
    }
    for (const int t : stands) n.add(env.stand_distance(t, at));
    charge(n, box_cost);
  }
  for (const int t : stands) {
    const Cell at = g.stands[static_cast<std::size_t>(t)];
    TwoNearest n;
    n.add(env.stand_distance(t, s.robot));
    if (s.carried > 0) robot.add(env.stand_distance(t, s.robot));
    for (const int b : boxes) n.add(env.box_distance(b, at));
    charge(n, stand_cost);
  }
  std::sort(box_cost.begin(), box_cost.end());
  std::sort(stand_cost.begin(), stand_cost.end());
  const double start_cost = robot.d1 == INT_MAX ? 0.0 : 0.5 * robot.d1;
  // Step 2. The best choice of j boxes and L stands. At most `open` delivered loads plus one undelivered
  // load: picks are bounded by capacity × (open + 1); each delivery drops at least one box.
  const int open = static_cast<int>(stands.size());
  const int max_picks = std::max(0, std::min(static_cast<int>(box_cost.size()), g.capacity * (open + 1) - s.carried));
  const double time_left = g.time_limit_updates ? static_cast<double>(*g.time_limit_updates - s.updates)
                                                : std::numeric_limits<double>::infinity();
  double best = 0.0;
  double picks_cost = 0.0;
  for (int j = 0; j <= max_picks; ++j) {
    if (j > 0) picks_cost += box_cost[static_cast<std::size_t>(j - 1)];
    double loads_cost = 0.0;
    for (int loads = 0; loads <= open && loads <= j + s.carried; ++loads) {
      if (loads > 0) loads_cost += stand_cost[static_cast<std::size_t>(loads - 1)];
      if (j + loads == 0) continue;
      const double updates = std::max<double>(j + loads, picks_cost + loads_cost + start_cost - 0.5 * largest_second);
      if (updates > time_left) break;
      const int delivered = std::min(j + s.carried, g.capacity * loads);
      const double bonus = env.rewards().full_stand_bonus * std::min(loads, (j + s.carried) / g.capacity);
      const double gain = objective == Objective::Performance ? 30.0 * delivered + 10.0 * j - 0.5 * updates + bonus
                                                               : 30.0 * delivered;
      best = std::max(best, gain);
    }
  }
  return best;
}

double upper_bound_of(const GridEnv& env, Objective objective) {
  const GridState s = env.initial_state();
  return objective_value(s.outcome, objective) + upper_bound_gain(env, s, objective);
}

Solution solve_beam(const GridEnv& env, Objective objective, int width) {
  struct Node {
    GridState state;
    std::vector<GridAction> actions;
  };
  struct Candidate {
    std::size_t parent;
    GridAction action;
    double estimate;  // score so far plus the greedy completion's
  };
  const GreedyCompletion greedy(env);
  Solution sol;
  const GridState root = env.initial_state();
  double best = gain_value(root, greedy.complete(root), objective);
  std::vector<GridAction> best_prefix;  // the greedy completion of it is the best episode known
  std::vector<Node> layer{{root, {}}};
  std::vector<Candidate> candidates;
  std::vector<GridAction> legal;
  GreedyCompletion::Start start;
  while (!layer.empty()) {
    // Step 1. Every action of every state, estimated by its greedy completion.
    candidates.clear();
    for (std::size_t i = 0; i < layer.size(); ++i) {
      const GridState& s = layer[i].state;
      if (env.is_terminal(s)) continue;
      env.legal_actions(s, legal);
      greedy.prepare(s, start);
      for (const GridAction a : legal) {
        const double estimate = gain_value(s, greedy.complete_after(start, a), objective);
        ++sol.states;
        candidates.push_back({i, a, estimate});
        if (estimate > best) {
          best = estimate;
          best_prefix = layer[i].actions;
          best_prefix.push_back(a);
        }
      }
    }
    // Step 2. The `width` best, identical states merged (the first, best estimated, is kept: equal states
    // have equal futures, so it also has the better score so far).
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.estimate > b.estimate; });
    std::vector<Node> next;
    std::map<std::vector<std::uint8_t>, bool> seen;
    for (const Candidate& c : candidates) {
      if (static_cast<int>(next.size()) >= std::max(1, width)) break;
      Node child{layer[c.parent].state, layer[c.parent].actions};
      env.step(child.state, c.action);
      child.actions.push_back(c.action);
      if (!seen.emplace(signature(env, child.state), true).second) continue;
      next.push_back(std::move(child));
    }
    layer = std::move(next);
  }
  // Step 3. The best episode: its prefix, completed greedily, replayed in the environment.
  greedy.prepare(root, start);
  greedy.complete_plan(start, best_prefix, &sol.actions);
  GridState end;
  replay(env, sol.actions, end);
  sol.outcome = end.outcome;
  sol.score = objective_value(end.outcome, objective);
  sol.upper_bound = std::max(sol.score, upper_bound_of(env, objective));
  sol.status = sol.score >= sol.upper_bound - 1e-9 ? SolveStatus::Optimal : SolveStatus::BestKnown;
  return sol;
}

}  // namespace eurosim::grid
