#include "core/goap/GridDomain.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "core/grid/GridSolver.h"

namespace eurosim::goap {

WorldState GridDomain::from_grid(const grid::GridState& g) const {
  WorldState s;
  s.robot = {static_cast<double>(g.robot.x), static_cast<double>(g.robot.y)};
  s.time = g.updates;
  s.carried = g.carried;
  s.box_available = g.box_available;
  s.depot_open = g.stand_open;
  s.picked = g.outcome.picked;
  s.delivered = g.outcome.delivered;
  s.score = performance(g.outcome);
  s.crashed = g.crashed;
  s.timed_out = g.timed_out;
  const GridSpec& spec = env_.spec();
  for (std::size_t b = 0; b < spec.boxes.size(); ++b) {
    if (spec.boxes[b] == g.robot) s.location = static_cast<int>(b);
  }
  for (std::size_t t = 0; t < spec.stands.size(); ++t) {
    if (spec.stands[t] == g.robot) s.location = static_cast<int>(spec.boxes.size() + t);
  }
  return s;
}

grid::GridState GridDomain::to_grid(const WorldState& s) const {
  grid::GridState g;
  g.robot = {static_cast<int>(std::lround(s.robot.x)), static_cast<int>(std::lround(s.robot.y))};
  g.box_available = s.box_available;
  g.stand_open = s.depot_open;
  g.carried = s.carried;
  g.updates = static_cast<int>(std::lround(s.time));
  g.outcome = {s.delivered, s.picked, g.updates};
  g.crashed = s.crashed;
  g.timed_out = s.timed_out;
  return g;
}

grid::GridAction GridDomain::to_grid(PlanAction a) {
  return {a.kind == ActionKind::PickBox ? grid::GridAction::Kind::PickBox : grid::GridAction::Kind::Deliver, a.target};
}

PlanAction GridDomain::from_grid(grid::GridAction a) {
  return {a.kind == grid::GridAction::Kind::PickBox ? ActionKind::PickBox : ActionKind::DeliverGoods, a.target};
}

void GridDomain::candidates(const WorldState& s, std::vector<PlanAction>& out) const {
  std::vector<grid::GridAction> legal;
  env_.legal_actions(to_grid(s), legal);
  out.clear();
  for (grid::GridAction a : legal) out.push_back(from_grid(a));
}

bool GridDomain::applicable(const WorldState& s, PlanAction a) const {
  if (a.kind != ActionKind::PickBox && a.kind != ActionKind::DeliverGoods) return false;
  const auto n = static_cast<int>(a.kind == ActionKind::PickBox ? s.box_available.size() : s.depot_open.size());
  if (a.target < 0 || a.target >= n) return false;
  std::vector<PlanAction> all;
  candidates(s, all);
  return std::find(all.begin(), all.end(), a) != all.end();
}

ActionOutcome GridDomain::apply(WorldState& s, PlanAction a) const {
  grid::GridState g = to_grid(s);
  const grid::StepResult r = env_.step(g, to_grid(a));
  const double score_before = s.score;
  s = from_grid(g);
  // Rewards include the variant's penalty or bonus, which Pf does not: keep the planner's score in reward terms.
  s.score = score_before + r.reward;
  ActionOutcome o;
  o.duration = r.duration;
  o.reward = r.reward;
  o.cost = -r.reward;
  o.ended = r.done;
  return o;
}

double GridDomain::duration(const WorldState& s, PlanAction a) const { return env_.duration(to_grid(s), to_grid(a)); }

double GridDomain::cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState&) const {
  if (goal.kind == Goal::Kind::EndOfMatch) {
    return -grid::upper_bound_gain(env_, to_grid(s), grid::Objective::Performance);
  }
  // Other goals are reached as fast as possible: the shortest way to (pick, if empty, and) deliver.
  const GridSpec& g = env_.spec();
  const grid::GridState gs = to_grid(s);
  const auto to_open_stand = [&](Cell from) {
    int best = INT_MAX;
    for (std::size_t t = 0; t < g.stands.size(); ++t) {
      if (s.depot_open[t]) best = std::min(best, env_.stand_distance(static_cast<int>(t), from) + 1);
    }
    return best;
  };
  if (s.carried > 0) {
    const int d = to_open_stand(gs.robot);
    return d == INT_MAX ? 0.0 : d;
  }
  int best = INT_MAX;
  for (std::size_t b = 0; b < g.boxes.size(); ++b) {
    if (!s.box_available[b]) continue;
    const int rest = to_open_stand(g.boxes[b]);
    if (rest != INT_MAX) best = std::min(best, env_.box_distance(static_cast<int>(b), gs.robot) + 1 + rest);
  }
  return best == INT_MAX ? 0.0 : best;
}

std::string GridDomain::target_name(PlanAction a) const {
  const GridSpec& g = env_.spec();
  const Cell c = a.kind == ActionKind::PickBox ? g.boxes.at(static_cast<std::size_t>(a.target))
                                              : g.stands.at(static_cast<std::size_t>(a.target));
  return std::string(a.kind == ActionKind::PickBox ? "box " : "stand ") + std::to_string(a.target) + " (" +
         std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

}  // namespace eurosim::goap
