#pragma once
/// The thesis's grid experiment as a planning domain: PickBox(b) and DeliverGoods(s) with the durations,
/// rewards and end conditions of GridEnv. Cost of an action = −(its reward), so a cost-optimal plan to
/// the end of the episode is a Pf-optimal one.
#include "core/goap/Domain.h"
#include "core/grid/GridEnv.h"

namespace eurosim::goap {

class GridDomain final : public Domain {
 public:
  explicit GridDomain(const grid::GridEnv& env) : env_(env) {}

  WorldState initial_state() const override { return from_grid(env_.initial_state()); }
  void candidates(const WorldState& s, std::vector<PlanAction>& out) const override;
  bool applicable(const WorldState& s, PlanAction a) const override;
  ActionOutcome apply(WorldState& s, PlanAction a) const override;
  double duration(const WorldState& s, PlanAction a) const override;
  bool terminal(const WorldState& s) const override { return env_.is_terminal(to_grid(s)); }
  double cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState& start) const override;
  std::string target_name(PlanAction a) const override;

  /// Conversions between the planner's state and the environment's (exact in both directions).
  WorldState from_grid(const grid::GridState& g) const;
  grid::GridState to_grid(const WorldState& s) const;
  static grid::GridAction to_grid(PlanAction a);
  static PlanAction from_grid(grid::GridAction a);

  const grid::GridEnv& env() const { return env_; }

 private:
  const grid::GridEnv& env_;
};

}  // namespace eurosim::goap
