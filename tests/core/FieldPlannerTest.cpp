// The planner on the real 2015 field: travel times, legality, the 90 s limit, goals and a grid-trained policy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/core/PolicyUtil.h"
#include "tests/core/PlannerUtil.h"
#include "tests/core/TestUtil.h"
#include "core/common/Random.h"
#include "core/goap/Explanation.h"
#include "core/goap/FieldDomain.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/SarsaTrainer.h"

using namespace eurosim;
using namespace eurosim::goap;

namespace {

const Map& field() { return test::eurobot2015(); }

using eurosim::test::random_state;

}  // namespace

TEST(FieldPlanner, TravelTimeIsRotateThenDriveWithTrapezoidalProfiles) {
  const FieldDomain d(field());
  // Robot limits of the map: 500 mm/s, 800 mm/s², 3 rad/s, 6 rad/s².
  EXPECT_NEAR(d.travel_time({0, 0}, 0.0, {1000, 0}), 1000.0 / 500 + 500.0 / 800, 1e-12);  // cruise reached
  EXPECT_NEAR(d.travel_time({0, 0}, 0.0, {200, 0}), 2.0 * std::sqrt(200.0 / 800), 1e-12);  // triangle profile
  EXPECT_NEAR(d.travel_time({0, 0}, 0.0, {0, 1000}), (M_PI / 2) / 3 + 3.0 / 6 + 2.625, 1e-12);  // quarter turn
  EXPECT_DOUBLE_EQ(d.travel_time({5, 5}, 1.0, {5, 5}), 0.0);
}

#ifndef EUROSIM_FIELD_PLANNER_STATES
#define EUROSIM_FIELD_PLANNER_STATES 150  // random start states (fewer under the sanitizers: tests/CMakeLists.txt)
#endif

TEST(FieldPlanner, PlansAreLegalAndNothingRunsPastTheEndOfTheMatch) {
  const FieldDomain d(field());
  Rng rng(4);
  for (int i = 0; i < EUROSIM_FIELD_PLANNER_STATES; ++i) {
    const WorldState start = random_state(d, rng, static_cast<int>(rng.below(12)));
    for (Goal::Kind g : {Goal::Kind::EndOfMatch, Goal::Kind::BuildTower, Goal::Kind::DeliverPopcorn,
                         Goal::Kind::FlipClapperboards}) {
      PlanRequest req;
      req.goal.kind = g;
      req.budget.max_expanded = 300;
      const PlanResult r = plan(d, start, req);
      ASSERT_EQ(first_invalid_step(d, start, r.steps), -1);
      for (const PlanStep& s : r.steps) EXPECT_LE(s.start_time + s.duration, 90.0 + 1e-9);
    }
  }
}

TEST(FieldPlanner, FlippingTheClapperboardsIsTimeOptimal) {
  const FieldDomain d(field());
  PlanRequest req;
  req.goal.kind = Goal::Kind::FlipClapperboards;
  const WorldState start = d.initial_state();
  const PlanResult r = plan(d, start, req);
  ASSERT_EQ(r.status, PlanStatus::Found);
  ASSERT_EQ(r.steps.size(), 3u);
  // Brute force over the 3! orders of the three clapperboards.
  std::vector<int> order = {0, 1, 2};
  double best = 1e9;
  do {
    WorldState s = start;
    double t = 0.0;
    for (int k : order) t += d.apply(s, {ActionKind::FlipClapper, k}).duration;
    best = std::min(best, t);
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_NEAR(r.cost, best, 1e-9);
  EXPECT_DOUBLE_EQ(r.reward, 15.0);
}

TEST(FieldPlanner, AFieldPolicyRatesEveryCandidateFinitelyAndItsTermsSumToQ) {
  const FieldDomain d(field());
  const FieldPolicyRater rater(d, test::field_test_policy(), test::field_policy_features());
  Rng rng(11);
  int rated = 0;
  std::vector<PlanAction> candidates;
  std::vector<ActionRater::Term> terms;
  for (int i = 0; i < 200; ++i) {
    WorldState s = random_state(d, rng, static_cast<int>(rng.below(14)));
    d.candidates(s, candidates);
    for (const PlanAction a : candidates) {
      const double q = rater.q(s, a);
      ASSERT_TRUE(std::isfinite(q)) << to_string(a.kind) << " " << d.target_name(a);
      double bias = 0.0;
      rater.terms(s, a, bias, terms);
      double sum = bias;
      for (const auto& t : terms) {
        EXPECT_GE(t.value, 0.0) << t.feature;
        EXPECT_LE(t.value, 1.0) << t.feature;
        sum += t.contribution;
      }
      EXPECT_NEAR(sum, q, 1e-9 * std::max(1.0, std::abs(q)));
      ++rated;
    }
  }
  EXPECT_GT(rated, 1000);
  PlanRequest req;
  req.heuristic = HeuristicKind::Policy;
  req.rater = &rater;
  const PlanResult r = plan(d, d.initial_state(), req);
  ASSERT_EQ(r.status, PlanStatus::Found);
  for (const PlanStep& step : r.steps) EXPECT_TRUE(std::isfinite(step.q));
  const PlanExplanation e = explain(d, rater, d.initial_state(), r);
  EXPECT_NO_THROW(to_json(e).dump());
}

TEST(FieldPlanner, GridPoliciesAreNotFieldPoliciesAndSayWhatIsMissing) {
  const std::string why = field_policy_problem(test::quick_policy_features(), test::train_quick_policy(10).q);
  EXPECT_NE(why.find("grid features"), std::string::npos) << why;
  EXPECT_NE(why.find("pick_bulb"), std::string::npos) << why;
  EXPECT_NE(why.find("lay_carpet"), std::string::npos) << why;
  EXPECT_EQ(field_policy_problem(test::field_policy_features(), test::field_test_policy()), "");
}
