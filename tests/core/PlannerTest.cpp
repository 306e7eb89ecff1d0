// The GOAP planner on the grid world: legality, optimality against the exact solver, agreement with the
// greedy policy, explanations, budgets and replanning.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/Random.h"
#include "core/goap/Explanation.h"
#include "core/goap/GridDomain.h"
#include "core/goap/GridPolicyRater.h"
#include "core/goap/Planner.h"
#include "core/grid/GridSolver.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/SarsaTrainer.h"
#include "tests/core/PlannerUtil.h"

using namespace eurosim;
using namespace eurosim::goap;

namespace {

GridSpec random_map(Rng& rng, int max_boxes) {
  grid::GenerateOptions o;
  o.preset = {"t", 4 + static_cast<int>(rng.below(6)), 3 + static_cast<int>(rng.below(5)),
              1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_boxes))), 1 + static_cast<int>(rng.below(2))};
  o.seed = rng.next();
  o.opponent = rng.below(3) == 0;
  o.blocked_cells = static_cast<int>(rng.below(3));
  if (rng.below(3) == 0) o.time_limit_updates = 5 + static_cast<int>(rng.below(30));
  Map m = grid::generate_grid_map(o);
  m.grid.capacity = 1 + static_cast<int>(rng.below(5));
  return m.grid;
}

/// A linear policy with random weights: enough to exercise the policy heuristic on any map.
learn::QFunction random_policy(Rng& rng, int features, learn::WeightsMode mode) {
  learn::QFunction q(features, mode);
  for (auto& w : q.parameters()) {
    for (int i = 0; i < w.size(); ++i) w[i] = rng.uniform() * 20.0 - 10.0;
  }
  return q;
}

learn::FeatureSet features(const std::string& spec) {
  std::string error;
  return *learn::parse_feature_set(spec, error);
}

using eurosim::test::random_state;

}  // namespace

TEST(Planner, EveryPlanIsLegalStepByStepAndReachesItsGoalWhenFound) {
  Rng rng(11);
  const learn::FeatureSet fs = features("ActionStates+StaticThreat+Time");
  int found = 0;
  int plans = 0;
  for (int m = 0; m < 150; ++m) {
    const grid::GridEnv env(random_map(rng, 7));
    const GridDomain domain(env);
    const learn::QFunction q = random_policy(rng, fs.size(), m % 2 ? learn::WeightsMode::Single : learn::WeightsMode::PerAction);
    const GridPolicyRater rater(domain, q, fs);
    for (int k = 0; k < 8; ++k) {
      const WorldState start = random_state(domain, rng, static_cast<int>(rng.below(6)));
      for (HeuristicKind h : {HeuristicKind::Admissible, HeuristicKind::Policy}) {
        for (Goal::Kind g : {Goal::Kind::EndOfMatch, Goal::Kind::BuildTower}) {
          PlanRequest req;
          req.goal.kind = g;
          req.heuristic = h;
          req.rater = &rater;
          req.budget.max_expanded = 1 + rng.below(3000);
          const PlanResult r = plan(domain, start, req);
          ++plans;
          ASSERT_EQ(first_invalid_step(domain, start, r.steps), -1) << "map " << m;
          WorldState end = start;
          for (const PlanStep& s : r.steps) domain.apply(end, s.action);
          if (r.status == PlanStatus::Found || r.status == PlanStatus::Partial) {
            EXPECT_TRUE(req.goal.satisfied(domain, start, end)) << "map " << m << " " << to_string(r.status);
            ++found;
          }
          if (r.status == PlanStatus::NoPlan) {
            EXPECT_TRUE(r.steps.empty());
          }
        }
      }
    }
  }
  EXPECT_GT(plans, 4000);
  EXPECT_GT(found, plans / 2);
}

TEST(Planner, AdmissiblePlansMatchTheExactOptimumOnRandomMaps) {
  Rng rng(5);
  grid::GridRewardConfig pf_only;  // rewards equal the change of Pf, so plan cost = −Pf
  pf_only.crash_penalty = 0.0;
  for (int m = 0; m < 120; ++m) {
    const GridSpec g = random_map(rng, 6);
    const grid::GridEnv env(g, pf_only);
    const GridDomain domain(env);
    PlanRequest req;
    req.goal.kind = Goal::Kind::EndOfMatch;
    const PlanResult r = plan(domain, domain.initial_state(), req);
    ASSERT_EQ(r.status, PlanStatus::Found) << "map " << m;
    const grid::Solution exact = grid::solve_exact(env, grid::Objective::Performance);
    EXPECT_NEAR(-r.cost, exact.score, 1e-9) << "map " << m;
  }
}

TEST(Planner, PolicyPlansStartWithTheGreedyPolicysChoiceOnRecordedEpisodes) {
  const Map m = grid::generate_grid_map({*grid::find_preset("medium"), 3, std::nullopt, true, 0});
  const grid::GridEnv env(m.grid);
  learn::TrainConfig c;
  c.features = features("ActionStates+StaticThreat");
  c.params = *learn::find_params_preset("tuned");
  c.weights = learn::WeightsMode::PerAction;
  c.episodes = 3000;
  const learn::TrainResult trained = learn::train_sarsa({{"m", "", m.grid}}, c);
  const GridDomain domain(env);
  const GridPolicyRater rater(domain, trained.q, c.features);
  const learn::FeatureExtractor fx(env, c.features);
  Rng rng(2);
  int checked = 0;
  for (int episode = 0; episode < 20; ++episode) {
    grid::GridState s = env.initial_state();
    std::vector<grid::GridAction> legal;
    while (!env.is_terminal(s)) {  // a recorded episode: random actions, every state checked
      env.legal_actions(s, legal);
      PlanRequest req;
      req.heuristic = HeuristicKind::Policy;
      req.rater = &rater;
      const PlanResult r = plan(domain, domain.from_grid(s), req);
      ASSERT_FALSE(r.steps.empty());
      EXPECT_EQ(GridDomain::to_grid(r.steps[0].action), learn::greedy_action(trained.q, fx, s, legal));
      ++checked;
      env.step(s, legal[rng.below(legal.size())]);
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Planner, ExplanationContributionsSumToTheQValue) {
  Rng rng(8);
  const learn::FeatureSet fs = features("ActionStates+Time+DynamicThreat+Opponent");
  for (int m = 0; m < 20; ++m) {
    const grid::GridEnv env(random_map(rng, 7));
    const GridDomain domain(env);
    const learn::QFunction q = random_policy(rng, fs.size(), learn::WeightsMode::PerAction);
    const GridPolicyRater rater(domain, q, fs);
    PlanRequest req;
    req.heuristic = HeuristicKind::Policy;
    req.rater = &rater;
    const PlanResult r = plan(domain, domain.initial_state(), req);
    const PlanExplanation e = explain(domain, rater, domain.initial_state(), r);
    ASSERT_EQ(e.decisions.size(), r.steps.size());
    for (std::size_t i = 0; i < e.decisions.size(); ++i) {
      const DecisionExplanation& d = e.decisions[i];
      ASSERT_GE(d.chosen, 0);
      EXPECT_EQ(d.candidates[static_cast<std::size_t>(d.chosen)].action, r.steps[i].action);
      for (const CandidateExplanation& c : d.candidates) {
        double sum = c.bias;
        for (const auto& t : c.terms) sum += t.contribution;
        EXPECT_NEAR(sum, c.q, 1e-9 * std::max(1.0, std::abs(c.q)));
        EXPECT_EQ(static_cast<int>(c.terms.size()), fs.size());
      }
    }
    const auto j = to_json(e);
    EXPECT_EQ(j["decisions"].size(), r.steps.size());
  }
}

TEST(Planner, BudgetExhaustionReturnsTheBestPrefixAndItsStatus) {
  const Map m = grid::generate_grid_map({*grid::find_preset("large"), 1, std::nullopt, false, 0});
  const grid::GridEnv env(m.grid);
  const GridDomain domain(env);
  PlanRequest req;
  req.budget.max_expanded = 500;
  const PlanResult r = plan(domain, domain.initial_state(), req);
  EXPECT_EQ(r.status, PlanStatus::BudgetExhausted);
  EXPECT_EQ(r.stats.expanded, 500u);
  EXPECT_EQ(first_invalid_step(domain, domain.initial_state(), r.steps), -1);
  // A clock that says "time is up" stops the search too.
  req.budget.max_expanded = 1'000'000;
  req.budget.out_of_time = [](void*) { return true; };
  const PlanResult t = plan(domain, domain.initial_state(), req);
  EXPECT_EQ(t.status, PlanStatus::BudgetExhausted);
  EXPECT_LE(t.stats.expanded, 256u);
  // Without a rater the policy heuristic cannot run: a status, not a crash.
  PlanRequest no_rater;
  no_rater.heuristic = HeuristicKind::Policy;
  EXPECT_EQ(plan(domain, domain.initial_state(), no_rater).status, PlanStatus::NoPlan);
}

TEST(Planner, ReplanningKeepsAValidPlanAndReplacesABrokenOne) {
  const Map m = grid::generate_grid_map({*grid::find_preset("small"), 4, std::nullopt, false, 0});
  const grid::GridEnv env(m.grid);
  const GridDomain domain(env);
  PlanRequest req;
  const WorldState start = domain.initial_state();
  const PlanResult first = plan(domain, start, req);
  ASSERT_EQ(first.status, PlanStatus::Found);
  ASSERT_GE(first.steps.size(), 3u);
  WorldState now = start;
  domain.apply(now, first.steps[0].action);
  const PlanResult kept = replan(domain, now, first, 1, req);
  EXPECT_TRUE(kept.stats.reused);
  EXPECT_EQ(kept.steps.size(), first.steps.size() - 1);
  // The opponent takes the box of the next step: the plan is invalid from that step on.
  WorldState taken = now;
  ASSERT_EQ(first.steps[1].action.kind, ActionKind::PickBox);
  taken.box_available[static_cast<std::size_t>(first.steps[1].action.target)] = 0;
  const std::vector<PlanStep> rest(first.steps.begin() + 1, first.steps.end());
  EXPECT_EQ(first_invalid_step(domain, taken, rest), 0);
  const PlanResult again = replan(domain, taken, first, 1, req);
  EXPECT_FALSE(again.stats.reused);
  EXPECT_EQ(again.status, PlanStatus::Found);
  EXPECT_EQ(first_invalid_step(domain, taken, again.steps), -1);
}

TEST(Planner, GoalsAreChosenByPriorityOrValue) {
  const std::vector<Goal> goals = {{Goal::Kind::BuildTower, 2, 10.0}, {Goal::Kind::FlipClapperboards, 1, 15.0},
                                   {Goal::Kind::DeliverPopcorn, 3, 4.0}};
  EXPECT_EQ(choose_goal(goals, false).kind, Goal::Kind::DeliverPopcorn);
  EXPECT_EQ(choose_goal(goals, true).kind, Goal::Kind::FlipClapperboards);
}
