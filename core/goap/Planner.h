#pragma once
/// The GOAP search (section 4.2.4): best-first search over world states from a start state to a goal,
/// with an explicit budget and a status instead of exceptions. Two heuristics: an admissible lower bound
/// (A*, cost-optimal plans) and a learned policy that ranks candidate actions by Q(s, a), as the thesis does.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/goap/Domain.h"

namespace eurosim::goap {

/// Rates actions with a learned policy: Q(s, a), and its breakdown into feature contributions.
class ActionRater {
 public:
  virtual ~ActionRater() = default;
  virtual double q(const WorldState& s, PlanAction a) const = 0;

  struct Term {
    std::string feature;
    double value = 0.0;          ///< Fi(s, a), in [0, 1]
    double weight = 0.0;         ///< wi
    double contribution = 0.0;   ///< wi · Fi
  };
  /// The bias w0 and every wi·Fi(s, a); they sum to q(s, a).
  virtual void terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const = 0;
};

enum class HeuristicKind : std::uint8_t {
  Admissible,  ///< A*: f = g + lower bound of the cost to the goal; the first goal expanded is optimal
  Policy,      ///< depth first along the highest Q(s, a), backtracking on dead ends (the thesis's planner)
};

struct PlanBudget {
  std::uint64_t max_expanded = 1'000'000;  ///< nodes the search may expand [Limit: >= 1]
  /// Optional wall-clock limit, checked every 256 expansions: returns true when time is up. The engine
  /// never reads the clock itself; the caller supplies this.
  bool (*out_of_time)(void* user) = nullptr;
  void* user = nullptr;
};

enum class PlanStatus : std::uint8_t {
  Found,            ///< a plan reaching the goal (optimal under the admissible heuristic)
  Partial,          ///< the budget ran out after a complete plan was found: the best one so far
  NoPlan,           ///< every reachable state was searched and none satisfies the goal
  BudgetExhausted,  ///< the budget ran out before any complete plan: the most promising prefix
};

const char* to_string(PlanStatus s);

struct PlanStep {
  PlanAction action;
  std::string target;
  double start_time = 0.0;   ///< match time when the step starts
  double duration = 0.0;     ///< estimated time it takes
  double reward = 0.0;
  double q = std::numeric_limits<double>::quiet_NaN();  ///< Q(s, a) when a rater is given
};

struct SearchStats {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  bool reused = false;       ///< replanning kept the previous plan
};

struct PlanResult {
  PlanStatus status = PlanStatus::NoPlan;
  std::vector<PlanStep> steps;
  double cost = 0.0;         ///< sum of the steps' costs: the domain's cost for EndOfMatch, else time
  double reward = 0.0;       ///< sum of the steps' rewards
  SearchStats stats;
};

struct PlanRequest {
  Goal goal;
  HeuristicKind heuristic = HeuristicKind::Admissible;
  const ActionRater* rater = nullptr;  ///< required for the policy heuristic; fills PlanStep::q when given
  PlanBudget budget;
  /// Policy heuristic only: with k > 1, the first decision looks ahead — the k candidates of highest Q are
  /// each followed by the policy's plan to the goal, and the one whose plan earns the most reward is taken
  /// (ties: the higher Q). The rest of the plan is the policy's. 0 or 1: the policy's plan alone.
  int lookahead = 0;
};

/// Plans from `start` (any mid-game state). Never throws; every step's preconditions hold where applied.
PlanResult plan(const Domain& domain, const WorldState& start, const PlanRequest& request);

/// Index of the first step of `steps` whose preconditions do not hold when the plan is replayed from `s`,
/// or -1 when the whole plan is still valid.
int first_invalid_step(const Domain& domain, const WorldState& s, const std::vector<PlanStep>& steps);

/// Keeps `previous` (its steps still to do, starting at `next_step`) when it is still valid from `s`;
/// otherwise plans anew. `stats.reused` tells which happened.
PlanResult replan(const Domain& domain, const WorldState& s, const PlanResult& previous, std::size_t next_step,
                  const PlanRequest& request);

/// Chooses among goals: the highest priority, or the highest value when `by_value` (ties: first).
const Goal& choose_goal(const std::vector<Goal>& goals, bool by_value);

}  // namespace eurosim::goap
