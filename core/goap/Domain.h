#pragma once
/// A planning domain: the actions that apply in a world state, their effects and costs, and what the
/// planner's heuristics need. The grid experiment is one (GridDomain.h); the 2015 field is the other.
#include <string>
#include <vector>

#include "core/goap/WorldState.h"

namespace eurosim::goap {

class Domain {
 public:
  virtual ~Domain() = default;

  virtual WorldState initial_state() const = 0;

  /// Every action whose preconditions hold in `s` (cleared first). Empty at the end of the match.
  virtual void candidates(const WorldState& s, std::vector<PlanAction>& out) const = 0;

  /// True when the preconditions of `a` hold in `s`.
  virtual bool applicable(const WorldState& s, PlanAction a) const = 0;

  /// Applies `a` (which must be applicable) to `s`: effects, time, reward and cost.
  virtual ActionOutcome apply(WorldState& s, PlanAction a) const = 0;

  /// Estimated duration of `a` from `s` without applying it.
  virtual double duration(const WorldState& s, PlanAction a) const = 0;

  /// True when no action applies any more (the match or episode is over).
  virtual bool terminal(const WorldState& s) const = 0;

  /// A lower bound of the cost still to pay from `s` until `goal` holds (planning started at `start`):
  /// the admissible A* heuristic. The cost is the domain's cost for EndOfMatch and the time for the others.
  virtual double cost_lower_bound(const WorldState& s, const struct Goal& goal, const WorldState& start) const = 0;

  /// "(3, 4)" or "stand.yellow.2": the target as a user reads it.
  virtual std::string target_name(PlanAction a) const = 0;
};

/// A goal: a predicate over the state reached, relative to the state planning started from.
struct Goal {
  enum class Kind : std::uint8_t {
    EndOfMatch,         ///< play until no action applies (the grid experiment's whole episode)
    BuildTower,         ///< deliver at least one more load of boxes to a depot
    DeliverPopcorn,     ///< deliver a cup
    FlipClapperboards,  ///< until none of the team's clapperboards is open
    LayCarpets,         ///< until every preloaded carpet lies on a walkway (or none is free)
  };
  Kind kind = Kind::EndOfMatch;
  int priority = 0;     ///< higher first when goals are chosen by priority
  double value = 0.0;   ///< points the goal is worth, when goals are chosen by value

  bool satisfied(const Domain& d, const WorldState& start, const WorldState& s) const;
};

const char* to_string(Goal::Kind k);

}  // namespace eurosim::goap
