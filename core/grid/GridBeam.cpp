#include <algorithm>
#include <climits>
#include <limits>
#include <map>

#include "grid/GridSolver.h"

namespace eurosim::grid {
namespace {

struct BeamNode {
  GridState state;
  std::vector<GridAction> actions;
  double so_far = 0.0;
};

/// Identical situations reached by different sequences are merged, keeping the better one.
std::vector<std::uint8_t> signature(const GridState& s) {
  std::vector<std::uint8_t> sig(s.box_available);
  sig.insert(sig.end(), s.stand_open.begin(), s.stand_open.end());
  sig.push_back(static_cast<std::uint8_t>(s.carried));
  sig.push_back(static_cast<std::uint8_t>(s.robot.x & 0xFF));
  sig.push_back(static_cast<std::uint8_t>(s.robot.x >> 8));
  sig.push_back(static_cast<std::uint8_t>(s.robot.y & 0xFF));
  sig.push_back(static_cast<std::uint8_t>(s.robot.y >> 8));
  return sig;
}

/// Lower bound of the updates any pick of each box takes: 1 + distance from the nearest other location.
std::vector<int> pick_costs(const GridEnv& env) {
  const GridSpec& g = env.spec();
  std::vector<int> cost;
  for (std::size_t b = 0; b < g.boxes.size(); ++b) {
    int best = env.box_distance(static_cast<int>(b), g.start);
    for (std::size_t o = 0; o < g.boxes.size(); ++o) {
      if (o != b) best = std::min(best, env.box_distance(static_cast<int>(b), g.boxes[o]));
    }
    for (const Cell& s : g.stands) best = std::min(best, env.box_distance(static_cast<int>(b), s));
    cost.push_back(best + 1);
  }
  std::sort(cost.begin(), cost.end());
  return cost;
}

}  // namespace

double upper_bound_of(const GridEnv& env, Objective objective) {
  const GridSpec& g = env.spec();
  const int n = static_cast<int>(g.boxes.size());
  const int m = static_cast<int>(g.stands.size());
  const std::vector<int> costs = pick_costs(env);
  int delivery_cost = INT_MAX;  // 1 + the shortest distance from the start or any box to any stand
  for (int s = 0; s < m; ++s) {
    delivery_cost = std::min(delivery_cost, env.stand_distance(s, g.start) + 1);
    for (const Cell& b : g.boxes) delivery_cost = std::min(delivery_cost, env.stand_distance(s, b) + 1);
  }
  // At most m delivered loads and one undelivered load: picks are bounded by capacity × (m + 1).
  const int max_picks = std::min(n, g.capacity * (m + 1));
  double best = -std::numeric_limits<double>::infinity();
  int pick_updates = 0;
  for (int j = 0; j <= max_picks; ++j) {
    if (j > 0) pick_updates += costs[static_cast<std::size_t>(j - 1)];
    const int delivered = std::min(j + g.carried_boxes, g.capacity * m);
    const int loads = delivered == 0 ? 0 : (delivered + g.capacity - 1) / g.capacity;
    GridOutcome o{delivered, j, pick_updates + loads * delivery_cost};
    if (g.time_limit_updates && o.updates > *g.time_limit_updates) break;
    best = std::max(best, objective_value(o, objective));
  }
  return best;
}

Solution solve_beam(const GridEnv& env, Objective objective, int width) {
  std::vector<BeamNode> beam{{env.initial_state(), {}, 0.0}};
  Solution best;
  best.status = SolveStatus::BestKnown;
  best.score = -std::numeric_limits<double>::infinity();
  std::vector<GridAction> legal;
  while (!beam.empty()) {
    std::map<std::vector<std::uint8_t>, BeamNode> next;
    for (const BeamNode& node : beam) {
      if (env.is_terminal(node.state)) {
        const double v = objective_value(node.state.outcome, objective);
        if (v > best.score) {
          best.score = v;
          best.actions = node.actions;
          best.outcome = node.state.outcome;
        }
        continue;
      }
      env.legal_actions(node.state, legal);
      for (GridAction a : legal) {
        BeamNode child{node.state, node.actions, 0.0};
        env.step(child.state, a);
        child.actions.push_back(a);
        child.so_far = objective_value(child.state.outcome, objective);
        ++best.states;
        auto [it, fresh] = next.try_emplace(signature(child.state), child);
        if (!fresh && child.so_far > it->second.so_far) it->second = std::move(child);
      }
    }
    beam.clear();
    for (auto& [sig, node] : next) beam.push_back(std::move(node));
    std::sort(beam.begin(), beam.end(), [](const BeamNode& a, const BeamNode& b) { return a.so_far > b.so_far; });
    if (static_cast<int>(beam.size()) > width) beam.resize(static_cast<std::size_t>(width));
  }
  const Solution greedy = solve_greedy(env, objective);
  if (greedy.score > best.score) {
    best.score = greedy.score;
    best.actions = greedy.actions;
    best.outcome = greedy.outcome;
  }
  best.upper_bound = std::max(best.score, upper_bound_of(env, objective));
  return best;
}

Solution solve_best(const GridEnv& env, Objective objective, ExactSolverLimits limits) {
  Solution exact = solve_exact(env, objective, limits);
  return exact.status == SolveStatus::TooLarge ? solve_beam(env, objective) : exact;
}

}  // namespace eurosim::grid
