// The Training API (core/learn/Training.h), the evaluation beside the optimum and the statistics of the
// plots: what `eurosim train`, the experiment runner and the workbench's training job share.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/common/Statistics.h"
#include "core/grid/GridSolver.h"
#include "core/learn/Evaluation.h"
#include "core/learn/Training.h"
#include "tests/core/TestUtil.h"

using namespace eurosim;
using namespace eurosim::learn;

namespace {

const std::string kSmall1 = test::maps_dir() + "/thesis/small_1.json";
const std::string kSmall2 = test::maps_dir() + "/thesis/small_2.json";

learn::TrainConfig small_config(int episodes, std::uint64_t seed) {
  std::string error;
  learn::TrainConfig c;
  c.features = *learn::parse_feature_set("ActionStates", error);
  c.params = *learn::find_params_preset("normal");
  c.episodes = episodes;
  c.seed = seed;
  c.curve_points = 30;
  return c;
}

learn::TrainMap load(const std::string& path) {
  Loaded<learn::TrainMap> m = load_train_map(path);
  EXPECT_TRUE(m.ok()) << m.error;
  return m.ok() ? *m.value : learn::TrainMap{};
}

void expect_summary(const FiveNumberSummary& s, double min, double q1, double median, double q3, double max) {
  EXPECT_DOUBLE_EQ(s.min, min);
  EXPECT_DOUBLE_EQ(s.q1, q1);
  EXPECT_DOUBLE_EQ(s.median, median);
  EXPECT_DOUBLE_EQ(s.q3, q3);
  EXPECT_DOUBLE_EQ(s.max, max);
}

}  // namespace

TEST(SarsaCancel, StopsBetweenEpisodesWithTheWeightsOfTheEpisodesDone) {
  const std::vector<learn::TrainMap> maps{load(kSmall1)};
  learn::TrainConfig config = small_config(1000, 3);
  struct Stop {
    std::atomic<bool> flag{false};
  } stop;
  learn::TrainProgress p;
  p.every = 1;
  p.user = &stop;
  p.callback = [](void* user, int done, int, double) {
    if (done == 50) static_cast<Stop*>(user)->flag = true;
  };
  p.cancel = &stop.flag;
  const learn::TrainResult cut = learn::train_sarsa(maps, config, p);
  EXPECT_TRUE(cut.cancelled);
  EXPECT_FALSE(cut.diverged);
  EXPECT_EQ(cut.episodes_run, 50);
  EXPECT_NE(cut.message.find("cancelled after 50 of 1000"), std::string::npos) << cut.message;
  // The first 50 episodes are those of a 50-episode run: cancelling loses nothing of what was learnt.
  config.episodes = 50;
  const learn::TrainResult whole = learn::train_sarsa(maps, config);
  EXPECT_FALSE(whole.cancelled);
  ASSERT_EQ(cut.q.parameters().size(), whole.q.parameters().size());
  EXPECT_EQ(cut.q.parameters()[0], whole.q.parameters()[0]);

  std::atomic<bool> already{true};
  learn::TrainProgress before;
  before.cancel = &already;
  const learn::TrainResult none = learn::train_sarsa(maps, config, before);
  EXPECT_TRUE(none.cancelled);
  EXPECT_EQ(none.episodes_run, 0);
}

TEST(Statistics, MovingAverageOfAKnownVector) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6};
  EXPECT_EQ(moving_average(v, 3), (std::vector<double>{1, 1.5, 2, 3, 4, 5}));
  EXPECT_EQ(moving_average(v, 1), v);
  EXPECT_EQ(moving_average(v, 100), (std::vector<double>{1, 1.5, 2, 2.5, 3, 3.5}));
  EXPECT_TRUE(moving_average({}, 5).empty());
}

TEST(Statistics, FiveNumberSummaryOfHandCheckedVectors) {
  expect_summary(five_number_summary({7, 1, 3, 5, 9}), 1, 3, 5, 7, 9);
  expect_summary(five_number_summary({4, 1, 3, 2}), 1, 1.75, 2.5, 3.25, 4);  // positions 0.75, 1.5, 2.25
  expect_summary(five_number_summary({2}), 2, 2, 2, 2, 2);
  EXPECT_EQ(five_number_summary({}).count, 0);
  EXPECT_EQ(five_number_summary({1, 2, 3}).count, 3);
}

TEST(Evaluation, EvaluatePoliciesGivesGapsToTheOptimum) {
  const std::vector<learn::TrainMap> maps{load(kSmall1), load(kSmall2)};
  learn::TrainConfig c = small_config(2000, 5);
  const learn::Policy trained = learn::make_policy(learn::grid_recipe(c, {maps[0]}), learn::train_sarsa({maps[0]}, c));
  learn::Policy zero = trained;  // all-zero weights: always the first legal action
  zero.q = learn::QFunction(c.features.size(), learn::WeightsMode::Single);
  const Evaluation e = evaluate_policies({trained, zero}, maps);
  ASSERT_EQ(e.policies.size(), 2u);
  ASSERT_EQ(e.map_names, (std::vector<std::string>{"small_1", "small_2"}));
  for (std::size_t j = 0; j < maps.size(); ++j) {
    const grid::GridEnv env(maps[j].grid);
    const grid::Solution exact = grid::solve_exact(env, grid::Objective::Performance);
    std::vector<double> scores;
    for (std::size_t i = 0; i < 2; ++i) {
      const learn::Policy& p = i == 0 ? trained : zero;
      const PolicyOnMap& cell = e.policies[i].maps[j];
      EXPECT_EQ(cell.optimum.status, grid::SolveStatus::Optimal);
      EXPECT_DOUBLE_EQ(cell.optimum.score, exact.score);
      EXPECT_DOUBLE_EQ(cell.score, performance(learn::play_greedy(p.q, env, p.features).outcome));
      EXPECT_DOUBLE_EQ(cell.gap, exact.score - cell.score);
      EXPECT_GE(cell.gap, 0.0);
      scores.push_back(cell.score);
    }
    // Two values: the quartiles lie a quarter and three quarters of the way from the lower to the upper one.
    const double lo = std::min(scores[0], scores[1]), hi = std::max(scores[0], scores[1]);
    expect_summary(e.score_per_map[j], lo, lo + 0.25 * (hi - lo), (lo + hi) / 2, lo + 0.75 * (hi - lo), hi);
  }
  for (const PolicyEvaluation& p : e.policies) {
    const double g0 = p.maps[0].gap, g1 = p.maps[1].gap;
    EXPECT_DOUBLE_EQ(p.gap.median, (g0 + g1) / 2);
    EXPECT_DOUBLE_EQ(p.gap.min, std::min(g0, g1));
    EXPECT_DOUBLE_EQ(p.score.max, std::max(p.maps[0].score, p.maps[1].score));
    EXPECT_EQ(p.score.count, 2);
  }
  // Deterministic: the same evaluation twice is the same.
  const Evaluation again = evaluate_policies({trained, zero}, maps);
  EXPECT_EQ(again.policies[1].maps[1].score, e.policies[1].maps[1].score);
  EXPECT_EQ(again.policies[0].maps[0].final_state.outcome.updates, e.policies[0].maps[0].final_state.outcome.updates);
}

TEST(Training, PolicyFilesRoundTripAndErrorsNameTheFile) {
  const std::vector<learn::TrainMap> maps{load(kSmall1)};
  learn::TrainConfig c = small_config(100, 2);
  const learn::Policy p = learn::make_policy(learn::grid_recipe(c, maps), learn::train_sarsa(maps, c));
  const std::string path = ::testing::TempDir() + "training_job_policy.json";
  const WriteResult w = save_policy(path, p);
  ASSERT_TRUE(w.ok) << w.error;
  const Loaded<learn::Policy> back = load_policy(path);
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(learn::serialize_policy(*back.value), learn::serialize_policy(p));
  const Loaded<Evaluation> e = evaluate_policy_files({path}, {kSmall1});
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_EQ(e.value->policies.size(), 1u);

  const Loaded<learn::Policy> missing = load_policy("/no/such/dir/policy.json");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("/no/such/dir/policy.json: cannot open"), std::string::npos) << missing.error;
  const WriteResult bad = save_policy("/no/such/dir/policy.json", p);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("/no/such/dir/policy.json"), std::string::npos) << bad.error;
  const Loaded<Evaluation> no_map = evaluate_policy_files({path}, {"/no/such/map.json"});
  EXPECT_FALSE(no_map.ok());
  EXPECT_NE(no_map.error.find("/no/such/map.json"), std::string::npos) << no_map.error;
  std::remove(path.c_str());
}
