#pragma once
/// Exact and reference solutions of the grid experiment: the optimal score of a map and an action sequence
/// that achieves it, plus baselines (nearest-box greedy, random) with the same output.
#include <cstdint>
#include <string>
#include <vector>

#include "grid/GridEnv.h"

namespace eurosim::grid {

enum class Objective : std::uint8_t { Performance, GameScore };  ///< Pf (eq. 5.1) or Gs (eq. 5.2)

enum class SolveStatus : std::uint8_t {
  Optimal,      ///< proven optimum (exact dynamic programming)
  BestKnown,    ///< best found by heuristic search; `upper_bound` bounds the optimum
  Baseline,     ///< a baseline policy's result, no optimality claim
  TooLarge,     ///< the exact solver's state space would exceed its memory budget
};

struct Solution {
  SolveStatus status = SolveStatus::Optimal;
  double score = 0.0;                ///< of `actions` replayed in GridEnv, under the chosen objective
  double upper_bound = 0.0;          ///< proven upper bound of the optimum (== score when Optimal)
  GridOutcome outcome;               ///< delivered, picked, updates of `actions`
  std::vector<GridAction> actions;   ///< replaying them from the initial state reproduces `score`
  std::uint64_t states = 0;          ///< states the solver evaluated
};

struct ExactSolverLimits {
  /// Table entries (4 bytes each) the exact DP may allocate: 250 M is 1 GB. 20 boxes with 2 stands need
  /// 72 M (290 MB), 14 boxes with 2 stands 0.7 M.
  std::uint64_t max_states = 250'000'000;
};

/// Exact optimum by dynamic programming over (picked boxes, closed stands, position, carried), valid for
/// every variant: time limits, opponent crashes (never chosen when avoidable), carried boxes at the start.
/// Only the states the rules allow are stored (see StateTable in GridSolver.cpp). Returns TooLarge when the
/// table would exceed `limits.max_states`.
Solution solve_exact(const GridEnv& env, Objective objective, ExactSolverLimits limits = {});

/// Number of table entries `solve_exact` would need for this map (UINT64_MAX: it cannot index them).
std::uint64_t exact_state_count(const GridSpec& grid);

/// Greedy baseline, nearest first: pick the nearest box that is not threatened and, under a time limit, can
/// still be delivered in time (picked, then carried to the nearest open stand before the limit); when there
/// is none (or the robot is full), deliver to the nearest open stand; with nothing to deliver, pick the
/// nearest safe box that fits in the time left, else the nearest safe box. Without a time limit this is
/// "deliver when full or when no box is left, else the nearest box that is not threatened".
Solution solve_greedy(const GridEnv& env, Objective objective);

/// The greedy baseline's choice among `legal` in `s` (the rule of solve_greedy).
GridAction greedy_baseline_action(const GridEnv& env, const GridState& s, const std::vector<GridAction>& legal);

/// Plays the greedy baseline from `s` to the end of the episode; `legal` is scratch space.
void complete_greedily(const GridEnv& env, GridState& s, std::vector<GridAction>& legal);

/// Random baseline: uniformly random legal actions, from a seeded generator.
Solution solve_random(const GridEnv& env, Objective objective, std::uint64_t seed);

/// Replays `actions` from the initial state; false if an action is illegal where it is applied.
bool replay(const GridEnv& env, const std::vector<GridAction>& actions, GridState& final_state);

double objective_value(const GridOutcome& o, Objective objective);

const char* to_string(SolveStatus s);

}  // namespace eurosim::grid

namespace eurosim::grid {

/// Beam search over action sequences for maps too large for the exact solver: keeps the `width` best
/// states (by objective so far) after each decision, merging states that are identical. Status BestKnown,
/// with `upper_bound` from `upper_bound_of`.
Solution solve_beam(const GridEnv& env, Objective objective, int width = 256);

/// A proven upper bound of the optimum: every pick of box b costs at least 1 + the shortest distance to b
/// from any other location, every delivery at least 1 + the shortest stand-to-box distance; the best
/// number of picks is then chosen under the capacity of the stands.
double upper_bound_of(const GridEnv& env, Objective objective);

/// Upper bound of what the objective can still gain from state `s` (0 at a terminal state; may be too
/// optimistic, never too low); the relaxation of `upper_bound_of` applied to what is left.
double upper_bound_gain(const GridEnv& env, const GridState& s, Objective objective);

/// Exact when the state space fits the limits, beam search (with its bound) otherwise.
Solution solve_best(const GridEnv& env, Objective objective, ExactSolverLimits limits = {});

}  // namespace eurosim::grid
