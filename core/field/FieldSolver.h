#pragma once
/// The field's best plan and a bound on it (DESIGN.md, "The real field is the product's stage").
///
/// The solver searches the field domain of one robot (field/FieldModel.h: NavMesh paths on the board at the
/// start, the motion model's times, the match's handling times) for the plan that scores the most Eurobot
/// points before the end of the match:
///   1. beam search over partial plans (ranked by points so far plus what the held load will score) gives a
///      first plan;
///   2. depth-first branch and bound improves it and proves the optimum: a partial plan is dropped when its
///      points plus an upper bound of what it can still score do not beat the best plan by a point, and a
///      state reached again later with no more points is dropped (dominance);
///   3. the bound of a partial plan is the relaxation "every remaining action costs only its cheapest way
///      in": each action is charged its handling time and the quickest leg into it from the robot or from any
///      action still to come (NavMesh path, rotations included, a rotation from an unknown heading counted as
///      none), a cup its delivery, a stand its share of a stack's delivery; the points that fit into the time
///      left are then taken by points per second, the last one fractionally (a fractional knapsack).
/// When the search finishes inside the budget the plan is optimal for the model and the bound equals it;
/// otherwise the bound is the largest bound of the parts of the tree not searched. The model's times are
/// those the match executes within 1%; elements leaving the table may shorten later paths in the match.
#include <cstdint>
#include <string>
#include <vector>

#include "core/goap/FieldDomain.h"
#include "core/goap/Planner.h"

namespace eurosim::field {

struct FieldSolveConfig {
  int beam_width = 128;              ///< partial plans kept per depth in step 1 [Limit: >= 1]
  std::uint64_t max_nodes = 50'000'000;  ///< nodes branch and bound may expand [Limit: >= 1]
  /// Wall-clock limit as in goap::PlanBudget (checked every 1024 nodes); the engine never reads the clock.
  bool (*out_of_time)(void* user) = nullptr;
  void* user = nullptr;
  /// Called every 2^16 nodes with the best plan's points and the bound so far (progress bars). May be null.
  void (*progress)(void* user, std::uint64_t nodes, double best, double bound) = nullptr;
};

struct FieldSolution {
  std::vector<goap::PlanStep> steps;  ///< the best plan found, with start times, durations and points
  double points = 0.0;                ///< the Eurobot points the plan scores (without the +5 for not forfeiting)
  double bound = 0.0;                 ///< no plan of the model scores more points
  bool optimal = false;               ///< the search finished: points == bound
  double beam_points = 0.0;           ///< step 1's plan
  double root_bound = 0.0;            ///< the relaxation's bound at the start
  std::uint64_t nodes = 0;            ///< branch-and-bound nodes expanded
  std::uint64_t pruned_by_bound = 0;
  std::uint64_t pruned_by_dominance = 0;
  std::string stopped;                ///< why the search stopped early ("time limit", "node limit"), else empty
};

/// Searches from `start` (usually domain.initial_state()). Deterministic for the same domain and config
/// (the wall-clock limit aside).
FieldSolution solve_field(const goap::FieldDomain& domain, const goap::WorldState& start, const FieldSolveConfig& config = {});

/// The relaxation's upper bound of the points still to score from `s` (step 3 above).
double remaining_points_bound(const goap::FieldDomain& domain, const goap::WorldState& s);

/// Replays `actions` from `start` in the domain: the steps with their times and points, stopping at the
/// first action that does not apply (its index in `failed`, else -1).
std::vector<goap::PlanStep> replay(const goap::FieldDomain& domain, const goap::WorldState& start,
                                   const std::vector<goap::PlanAction>& actions, int* failed = nullptr);

}  // namespace eurosim::field
