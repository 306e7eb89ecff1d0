// Learning on the real field: determinism and a golden hash of a field-trained policy, and what the shipped
// default policy plays (assets/policies/default.json, scripts/make_default_policy.sh).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/TestUtil.h"
#include "core/common/Hash.h"
#include "core/common/Random.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/goap/Planner.h"
#include "core/field/FieldModel.h"
#include "core/field/FieldSolver.h"
#include "core/field/FieldTrainer.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"

using namespace eurosim;

namespace {

const Map& shipped() { return test::eurobot2015(); }

field::FieldTrainConfig short_training(std::uint64_t seed, learn::Approximator approximator = learn::Approximator::Linear) {
  std::string error;
  field::FieldTrainConfig c;
  c.features = *learn::parse_feature_set("Field+Opponent", error);
  c.params = field::field_params();
  c.approximator = approximator;
  c.hidden = {8};
  if (approximator == learn::Approximator::Neural) c.params.alpha = 0.01;
  c.episodes = 60;
  c.seed = seed;
  c.opponents = {match::OpponentKind::Static, match::OpponentKind::Rival};
  c.durations = {90.0, 30.0};
  return c;
}

/// The policy file of a run, without its provenance (program version, map hash, opponents): the pinned hash
/// below is of what was learnt.
std::string policy_text(const field::FieldTrainConfig& c, const field::FieldTrainResult& r) {
  learn::Policy p = learn::make_policy(field::field_recipe(c, shipped()), r);
  p.program_version = "test";
  p.maps.clear();
  p.opponents.clear();
  p.match_s = 0.0;
  return learn::serialize_policy(p);
}

const learn::Policy& default_policy() {
  static const learn::Policy p = [] {
    const std::string path = test::data_dir() + "/../../assets/policies/default.json";
    learn::PolicyLoadResult r = learn::load_policy_file(path);
    EXPECT_TRUE(r.ok()) << path;
    return r.ok() ? *r.policy : learn::Policy{};
  }();
  return p;
}

std::unique_ptr<match::Match> play(match::OpponentKind opponent, std::uint64_t seed, double duration_s,
                                   match::NavMeshNavigatorFactory& navigators) {
  match::MatchConfig c;
  c.policy = {&default_policy().q, default_policy().features};
  c.opponent = opponent;
  c.seed = seed;
  c.duration_s = duration_s;
  auto m = std::make_unique<match::Match>(shipped(), c, std::ref(navigators));
  m->run();
  return m;
}

}  // namespace

TEST(FieldTraining, TheSameSeedGivesTheSamePolicyBitForBitAndAGoldenHash) {
  const field::FieldTrainConfig c = short_training(7);
  const field::FieldTrainResult a = field::train_field(shipped(), c);
  const field::FieldTrainResult b = field::train_field(shipped(), c);
  ASSERT_FALSE(a.diverged) << a.message;
  EXPECT_EQ(policy_text(c, a), policy_text(c, b));
  EXPECT_GT(a.decisions, 300u);
  EXPECT_TRUE(a.q.finite());
  const std::string text = policy_text(c, a);
  const std::string hash = content_hash(text);
  EXPECT_EQ(hash, "dd05e56f236e4c50") << hash;  // pinned: any change of the field learner, features or match shows here
  // The file says its frame (last key); without it the text is the one pinned before frames existed.
  const std::string tail = ",\n  \"frame\": \"team\"\n}\n";
  ASSERT_EQ(text.substr(text.size() - tail.size()), tail);
  EXPECT_EQ(content_hash(text.substr(0, text.size() - tail.size()) + "\n}\n"), "2feea67752fab84e");
  const field::FieldTrainConfig other = short_training(8);
  EXPECT_NE(policy_text(other, field::train_field(shipped(), other)), policy_text(c, a));
}

TEST(FieldTraining, ANetworkLearnsOnTheFieldToo) {
  const field::FieldTrainConfig c = short_training(3, learn::Approximator::Neural);
  const field::FieldTrainResult r = field::train_field(shipped(), c);
  ASSERT_FALSE(r.diverged) << r.message;
  EXPECT_TRUE(r.q.finite());
  EXPECT_EQ(r.q.approximator(), learn::Approximator::Neural);
  EXPECT_EQ(r.q.heads(), learn::kFieldActionTypes);
  EXPECT_GE(field::mean_field_score(shipped(), r.q, c.features, match::OpponentKind::Static, 1, 1), 5.0);
}

TEST(DefaultPolicy, IsAFieldPolicyThatUsesEveryScoringRuleButClimbing) {
  ASSERT_TRUE(learn::is_field_set(default_policy().features));
  match::NavMeshNavigatorFactory navigators;
  ScoreBreakdown used;
  for (match::OpponentKind o : {match::OpponentKind::Static, match::OpponentKind::Rival, match::OpponentKind::Patrol}) {
    const auto m = play(o, 1, 90.0, navigators);
    const ScoreBreakdown s = m->score(Team::Yellow);
    used.stands += s.stands;
    used.spotlights += s.spotlights;
    used.clapperboards += s.clapperboards;
    used.popcorn += s.popcorn;
    used.carpets += s.carpets;
    if (o == match::OpponentKind::Static) { EXPECT_GE(s.total, 60) << "static"; }
    if (o == match::OpponentKind::Rival) { EXPECT_GE(s.total, 45) << "rival"; }
  }
  EXPECT_GT(used.stands, 0);
  EXPECT_GT(used.spotlights, 0);
  EXPECT_GT(used.clapperboards, 0);
  EXPECT_GT(used.popcorn, 0);
  EXPECT_GT(used.carpets, 0);
}

TEST(DefaultPolicy, AThirtySecondMatchScoresNinetyPercentOfTheBestPlanAndHoldsNothingAtTheEnd) {
  const field::FieldModel model(shipped(), 0, 30.0);
  const field::FieldSolution best = field::solve_field(model.domain(), model.domain().initial_state());
  ASSERT_TRUE(best.optimal);
  match::NavMeshNavigatorFactory navigators;
  const auto m = play(match::OpponentKind::Static, 1, 30.0, navigators);
  EXPECT_GE(m->score(Team::Yellow).total, 0.9 * (best.points + 5.0));
  for (std::size_t i = 0; i < shipped().elements.size(); ++i) {
    const Element& e = shipped().elements[i];
    if (e.type == ElementType::Carpet) continue;  // preloaded: they ride on the robot until laid
    EXPECT_TRUE(m->board().elements[i].on_table()) << e.name << " is still held at the end";
  }
}

TEST(DefaultPolicy, LookingAheadNeverEarnsLessThanThePolicysPlanAlone) {
  // The look-ahead follows the best-rated first actions to the end and keeps the best: the policy's own
  // first choice is among them, so its plan can only earn as much or more; with every candidate it is the
  // best first action under the policy's continuation (checked by hand here).
  field::FieldModel model(shipped());
  const goap::FieldDomain& d = model.domain();
  const goap::FieldPolicyRater rater(d, default_policy().q, default_policy().features);
  Rng rng(11);
  std::vector<goap::PlanAction> cand;
  int better = 0;
  for (int k = 0; k < 40; ++k) {
    goap::WorldState s = d.initial_state();
    for (int i = static_cast<int>(rng.below(8)); i > 0 && !d.terminal(s); --i) {
      d.candidates(s, cand);
      d.apply(s, cand[rng.below(cand.size())]);
    }
    if (d.terminal(s)) continue;
    goap::PlanRequest r;
    r.heuristic = goap::HeuristicKind::Policy;
    r.rater = &rater;
    const goap::PlanResult alone = goap::plan(d, s, r);
    r.lookahead = 2;
    const goap::PlanResult two = goap::plan(d, s, r);
    r.lookahead = 1000;  // every candidate
    const goap::PlanResult all = goap::plan(d, s, r);
    ASSERT_EQ(alone.status, goap::PlanStatus::Found);
    ASSERT_EQ(two.status, goap::PlanStatus::Found);
    EXPECT_GE(two.reward, alone.reward - 1e-9);
    EXPECT_GE(all.reward, two.reward - 1e-9);
    better += two.reward > alone.reward + 1e-9;
    d.candidates(s, cand);
    double best = -1e9;
    for (goap::PlanAction a : cand) {
      goap::WorldState after = s;
      const goap::ActionOutcome o = d.apply(after, a);
      r.lookahead = 0;
      best = std::max(best, o.reward + goap::plan(d, after, r).reward);
    }
    EXPECT_DOUBLE_EQ(all.reward, best);
    // Every step of the plan still applies where it is taken.
    EXPECT_EQ(goap::first_invalid_step(d, s, two.steps), -1);
  }
  EXPECT_GT(better, 0);  // the look-ahead does find better first actions somewhere
}
