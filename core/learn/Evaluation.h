#pragma once
/// Policies played greedily beside each map's optimum (thesis figure 5.2): what `eurosim eval`, the
/// experiment runner and the workbench's training panel report.
#include <string>
#include <vector>

#include "core/common/Loaded.h"
#include "core/common/Statistics.h"
#include "core/grid/GridSolver.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/SarsaTrainer.h"

namespace eurosim::learn {

/// One policy's greedy episode on one map, and the map's optimum.
struct PolicyOnMap {
  grid::GridState final_state;   ///< outcome (delivered, picked, updates), crashed, timed_out
  double score = 0.0;            ///< objective value of the greedy episode (Pf or Gs)
  /// grid::solve_best: exact dynamic programming when the map fits its limits (status Optimal), else beam and
  /// local search, started also from the evaluated policies' episodes (BestKnown, or Optimal when it meets
  /// its proven upper bound).
  grid::Solution optimum;
  double gap = 0.0;              ///< optimum.score − score: >= 0 when Optimal; may be < 0 against BestKnown
};

struct PolicyEvaluation {
  std::vector<PolicyOnMap> maps;  ///< one per map, in map order
  FiveNumberSummary score;        ///< across maps
  FiveNumberSummary gap;          ///< across maps
};

struct Evaluation {
  grid::Objective objective = grid::Objective::Performance;
  std::vector<std::string> map_names;
  std::vector<PolicyEvaluation> policies;           ///< in policy order
  std::vector<FiveNumberSummary> score_per_map;     ///< per map, across policies (e.g. the runs of a job)
  std::vector<FiveNumberSummary> gap_per_map;       ///< per map, across policies
};

/// Plays every policy greedily on every map (its own rewards) and compares with the optimum, solved once per
/// map and rewards. Deterministic. `limits` bounds the exact solver's memory (see solve_exact).
Evaluation evaluate_policies(const std::vector<Policy>& policies, const std::vector<TrainMap>& maps,
                             grid::Objective objective = grid::Objective::Performance,
                             grid::ExactSolverLimits limits = {});

/// As evaluate_policies, loading the policy and map files first; the first file that fails is the error.
Loaded<Evaluation> evaluate_policy_files(const std::vector<std::string>& policy_paths,
                                         const std::vector<std::string>& map_paths,
                                         grid::Objective objective = grid::Objective::Performance,
                                         grid::ExactSolverLimits limits = {});

}  // namespace eurosim::learn
