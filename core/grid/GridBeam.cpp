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

/// Lower bound of the updates each pick still to come takes: 1 + the distance to the box from the nearest
/// place the robot could come from (its current cell, another available box, an open stand).
std::vector<int> pick_costs(const GridEnv& env, const GridState& s) {
  const GridSpec& g = env.spec();
  std::vector<int> cost;
  for (std::size_t b = 0; b < g.boxes.size(); ++b) {
    if (!s.box_available[b]) continue;
    int best = env.box_distance(static_cast<int>(b), s.robot);
    for (std::size_t o = 0; o < g.boxes.size(); ++o) {
      if (o != b && s.box_available[o]) best = std::min(best, env.box_distance(static_cast<int>(b), g.boxes[o]));
    }
    for (std::size_t t = 0; t < g.stands.size(); ++t) {
      if (s.stand_open[t]) best = std::min(best, env.box_distance(static_cast<int>(b), g.stands[t]));
    }
    cost.push_back(best + 1);
  }
  std::sort(cost.begin(), cost.end());
  return cost;
}

/// 1 + the shortest distance from the robot or an available box to an open stand (INT_MAX: none open).
int delivery_cost(const GridEnv& env, const GridState& s) {
  const GridSpec& g = env.spec();
  int best = INT_MAX;
  for (std::size_t t = 0; t < g.stands.size(); ++t) {
    if (!s.stand_open[t]) continue;
    best = std::min(best, env.stand_distance(static_cast<int>(t), s.robot) + 1);
    for (std::size_t b = 0; b < g.boxes.size(); ++b) {
      if (s.box_available[b]) best = std::min(best, env.stand_distance(static_cast<int>(t), g.boxes[b]) + 1);
    }
  }
  return best;
}

}  // namespace

double upper_bound_gain(const GridEnv& env, const GridState& s, Objective objective) {
  const GridSpec& g = env.spec();
  if (env.is_terminal(s)) return 0.0;
  const std::vector<int> costs = pick_costs(env, s);
  const int open = static_cast<int>(std::count(s.stand_open.begin(), s.stand_open.end(), std::uint8_t{1}));
  const int per_delivery = delivery_cost(env, s);
  // At most `open` delivered loads plus one undelivered load: picks are bounded by capacity × (open + 1).
  const int max_picks = std::max(0, std::min(static_cast<int>(costs.size()), g.capacity * (open + 1) - s.carried));
  const long long time_left = g.time_limit_updates ? *g.time_limit_updates - s.updates : LLONG_MAX;
  double best = 0.0;
  long long pick_updates = 0;
  for (int j = 0; j <= max_picks; ++j) {
    if (j > 0) pick_updates += costs[static_cast<std::size_t>(j - 1)];
    const int delivered = std::min(j + s.carried, g.capacity * open);
    const int loads = delivered == 0 ? 0 : (delivered + g.capacity - 1) / g.capacity;
    const long long updates = pick_updates + static_cast<long long>(loads) * (delivered > 0 ? per_delivery : 0);
    if (updates > time_left) break;
    const double bonus = env.rewards().full_stand_bonus * std::min(open, (j + s.carried) / g.capacity);
    const double gain = objective == Objective::Performance
                            ? 30.0 * delivered + 10.0 * j - 0.5 * static_cast<double>(updates) + bonus
                            : 30.0 * delivered;
    best = std::max(best, gain);
  }
  return best;
}

double upper_bound_of(const GridEnv& env, Objective objective) {
  const GridState s = env.initial_state();
  return objective_value(s.outcome, objective) + upper_bound_gain(env, s, objective);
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
