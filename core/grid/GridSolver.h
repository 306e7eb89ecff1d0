#pragma once
/// Exact and reference solutions of the grid experiment: the optimal score of a map and an action sequence
/// that achieves it, plus baselines (nearest-box greedy, random) with the same output.
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid/GridEnv.h"

namespace eurosim::grid {

enum class Objective : std::uint8_t { Performance, GameScore };  ///< Pf (eq. 5.1) or Gs (eq. 5.2)

enum class SolveStatus : std::uint8_t {
  Optimal,      ///< proven optimum (exact dynamic programming, or a solution that meets its upper bound)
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
  std::uint64_t iterations = 0;      ///< local-search moves made (solve_search)
  bool stopped_by_time = false;      ///< the search's time limit ended it
};

struct ExactSolverLimits {
  /// Table entries (4 bytes each) the exact DP may allocate: 2^28 is 1 GiB. With 2 stands, 14 boxes need
  /// 1.4 M entries, 20 boxes 74 M (300 MB), 22 boxes 258 M; 23 do not fit.
  std::uint64_t max_states = std::uint64_t{1} << 28;
  /// solve_best runs the exact DP up to this many entries (128 MiB, about a second: 18 boxes with 2
  /// stands), the search beyond.
  std::uint64_t auto_max_states = std::uint64_t{1} << 25;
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

// Beyond the exact solver's reach ------------------------------------------------------------------------------

/// Beam search for maps too large for the exact solver: after each decision keeps the `width` states whose
/// score so far plus the greedy baseline's completion from there is highest, merging identical states; the
/// result is the best such completed episode, so never worse than the greedy baseline. Status Optimal when
/// it meets `upper_bound_of`, else BestKnown. [Limit: width >= 1]
Solution solve_beam(const GridEnv& env, Objective objective, int width = 64);

/// A proven upper bound of the optimum (the relaxation is stated at `upper_bound_gain`).
double upper_bound_of(const GridEnv& env, Objective objective);

/// Upper bound of what the objective can still gain from state `s` (0 at a terminal state; may be too
/// optimistic, never too low). Relaxation: the rest of the episode is a path from the robot through distinct
/// safe boxes and open stands, each visit costing its arc plus one update; half of each arc is charged to
/// each end, so a node costs at least one update plus half the sum of its two nearest distinct neighbours
/// (the robot: half its nearest; the path's last node returns at most half the largest second-nearest
/// distance); the cheapest j boxes and L stands are chosen freely, delivering min(j + carried, capacity·L).
/// Order, the capacity of each load and the end-of-episode rules are not enforced.
double upper_bound_gain(const GridEnv& env, const GridState& s, Objective objective);

/// Budget and inputs of `solve_search`. Deterministic for a given seed and iteration budget; a time limit
/// that stops the search earlier makes the result depend on the machine (Solution::iterations says how many
/// moves were made, so `iterations` reproduces the run).
struct SearchOptions {
  int beam_width = 64;                  ///< states kept per decision by the beam [Limit: >= 1]
  std::uint64_t iterations = 300'000;   ///< local-search moves, shared by the starts [Limit: >= 0]
  double time_limit_s = 0.0;            ///< wall-clock limit of the local search [Units: s] (0: none)
  std::uint64_t seed = 1;               ///< the local search's generator
  /// More starting episodes besides greedy and beam (a policy's greedy episode, say); actions illegal where
  /// they come are skipped and the episode is completed greedily.
  std::vector<std::vector<GridAction>> starts;
};

/// Beam search, then simulated annealing over the action sequence (moves: swap, relocate, reverse, or-opt,
/// insert, remove and replace a box, replace a stand), started from the greedy episode, the beam's and
/// `options.starts`; a move's sequence is repaired (illegal actions skipped) and completed greedily. Status
/// Optimal when the result meets the bound (the search then stops), else BestKnown.
Solution solve_search(const GridEnv& env, Objective objective, const SearchOptions& options = {});

/// Exact when the state space has at most `limits.auto_max_states` entries, `solve_search` otherwise.
Solution solve_best(const GridEnv& env, Objective objective, ExactSolverLimits limits = {},
                    const SearchOptions& options = {});

}  // namespace eurosim::grid
