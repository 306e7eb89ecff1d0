#pragma once
/// Why a plan is what it is: for every decision, each candidate action with its Q-value and the
/// contribution wi·Fi of every feature, and which one the plan took; plus the search statistics.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/goap/Planner.h"

namespace eurosim::goap {

struct CandidateExplanation {
  PlanAction action;
  std::string target;
  double duration = 0.0;
  double q = 0.0;                        ///< = bias + Σ contributions
  double bias = 0.0;                     ///< w0
  std::vector<ActionRater::Term> terms;  ///< one per feature
  bool chosen = false;
};

struct DecisionExplanation {
  int step = 0;
  double time = 0.0;
  int carried = 0;
  std::vector<CandidateExplanation> candidates;  ///< every action whose preconditions held
  int chosen = -1;                               ///< index into candidates
};

struct PlanExplanation {
  PlanStatus status = PlanStatus::NoPlan;
  SearchStats stats;
  double search_seconds = 0.0;  ///< filled by the caller, who owns the clock
  std::vector<DecisionExplanation> decisions;
};

/// Replays `plan` from `start` and explains every decision with `rater`'s Q-values and feature terms.
PlanExplanation explain(const Domain& domain, const ActionRater& rater, const WorldState& start, const PlanResult& plan);

nlohmann::ordered_json to_json(const PlanExplanation& e);

}  // namespace eurosim::goap
