// The training panel's model: background training jobs (progress, curves, weight matrix, cancellation,
// failures), cancellation inside train_sarsa, and the evaluation of policies beside the optimum.
#include <gtest/gtest.h>

#include <thread>

#include "tests/core/TestUtil.h"
#include "core/grid/GridSolver.h"
#include "workbench/TrainingJob.h"

using namespace eurosim;
using namespace eurosim::workbench;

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

TrainingSpec small_spec(int episodes, int runs, int threads) {
  TrainingSpec spec;
  spec.map_paths = {kSmall1};
  spec.config = small_config(episodes, 11);
  spec.runs = runs;
  spec.threads = threads;
  spec.average_window = 4;
  return spec;
}

JobSnapshot run_to_end(TrainingSpec spec) {
  TrainingJob job(std::move(spec));
  job.wait();
  EXPECT_TRUE(job.done());
  return job.snapshot();
}

learn::TrainMap load(const std::string& path) {
  Loaded<learn::TrainMap> m = learn::load_train_map(path);
  EXPECT_TRUE(m.ok()) << m.error;
  return m.ok() ? *m.value : learn::TrainMap{};
}

}  // namespace

TEST(TrainingJob, ShortJobMatchesTrainSarsaBitForBit) {
  const TrainingSpec spec = small_spec(300, 3, 2);
  const JobSnapshot s = run_to_end(spec);
  ASSERT_EQ(s.state, JobState::Finished) << s.message;
  EXPECT_EQ(s.episodes_total, 900);
  EXPECT_EQ(s.episodes_done, 900);
  EXPECT_EQ(s.runs_finished, 3);
  EXPECT_EQ(s.current_run, -1);
  EXPECT_EQ(s.map_names, std::vector<std::string>{"small_1"});
  ASSERT_EQ(s.runs.size(), 3u);
  ASSERT_EQ(s.policies.size(), 3u);

  const int rows = spec.config.features.size() + 1;
  ASSERT_EQ(s.weights.values.rows(), rows);
  ASSERT_EQ(s.weights.values.cols(), 3);
  ASSERT_EQ(s.weights.row_names.size(), static_cast<std::size_t>(rows));
  EXPECT_EQ(s.weights.row_names[0], "w0");
  EXPECT_EQ(s.weights.row_names[1], learn::to_string(spec.config.features.features[0]));
  EXPECT_EQ(s.weights.column_runs, (std::vector<int>{0, 1, 2}));

  const std::vector<learn::TrainMap> maps{load(kSmall1)};
  for (int r = 0; r < 3; ++r) {
    learn::TrainConfig c = spec.config;
    c.seed = learn::run_seed(spec.config.seed, r);
    const learn::TrainResult direct = learn::train_sarsa(maps, c);
    const RunView& v = s.runs[static_cast<std::size_t>(r)];
    EXPECT_EQ(v.status, RunStatus::Finished);
    EXPECT_EQ(v.seed, c.seed);
    EXPECT_EQ(v.episodes_done, 300);
    EXPECT_EQ(v.curve, direct.curve);
    EXPECT_EQ(v.curve.size(), 30u);  // 300 episodes / 30 points = 10 per bucket
    EXPECT_EQ(v.curve_average, moving_average(v.curve, 4));
    EXPECT_DOUBLE_EQ(v.greedy_pf, greedy_pf(direct.q, c.features, maps));
    for (int i = 0; i < rows; ++i) {
      EXPECT_EQ(s.weights.values(i, r), direct.q.parameters()[0][i]) << "run " << r << " row " << i;
    }
    EXPECT_EQ(learn::serialize_policy(s.policies[static_cast<std::size_t>(r)]),
              learn::serialize_policy(learn::make_policy(learn::grid_recipe(c, maps), direct)));
  }
}

TEST(TrainingJob, PerActionWeightMatrixStacksBothTypes) {
  TrainingSpec spec = small_spec(30, 2, 1);
  spec.config.weights = learn::WeightsMode::PerAction;
  const JobSnapshot s = run_to_end(spec);
  ASSERT_EQ(s.state, JobState::Finished) << s.message;
  const int n = spec.config.features.size() + 1;
  ASSERT_EQ(s.weights.values.rows(), 2 * n);
  EXPECT_EQ(s.weights.row_names[0], "PickBox: w0");
  EXPECT_EQ(s.weights.row_names[static_cast<std::size_t>(n)], "Deliver: w0");
  const auto& deliver = s.policies[1].q.parameters()[1];
  for (int i = 0; i < n; ++i) EXPECT_EQ(s.weights.values(n + i, 1), deliver[i]);
}

TEST(TrainingJob, CancellingALongJobStopsIt) {
  TrainingJob job(small_spec(10'000'000, 3, 1));
  // Wait for training to have started, without a clock: the job publishes every episode.
  while (!job.done() && job.snapshot().episodes_done == 0) std::this_thread::yield();
  job.cancel();
  job.wait();
  const JobSnapshot s = job.snapshot();
  EXPECT_EQ(s.state, JobState::Cancelled) << s.message;
  EXPECT_GT(s.episodes_done, 0);
  EXPECT_LT(s.episodes_done, s.episodes_total);
  EXPECT_NE(s.message.find("cancelled after"), std::string::npos) << s.message;
  EXPECT_EQ(s.runs[0].status, RunStatus::Cancelled);
  EXPECT_EQ(s.runs[2].status, RunStatus::Cancelled);
  EXPECT_EQ(s.runs[2].episodes_done, 0);
  EXPECT_TRUE(s.policies.empty());
  EXPECT_EQ(s.weights.values.cols(), 0);
}

TEST(TrainingJob, DestroyingARunningJobCancelsAndJoins) {
  for (int threads : {1, 2}) {
    TrainingJob job(small_spec(10'000'000, 2, threads));
    job.snapshot();
  }  // the destructor must not hang nor leave a thread running
  SUCCEED();
}

TEST(TrainingJob, SameSpecTwiceGivesIdenticalResultsWhateverTheThreads) {
  const JobSnapshot a = run_to_end(small_spec(200, 3, 1));
  const JobSnapshot b = run_to_end(small_spec(200, 3, 2));
  ASSERT_EQ(a.state, JobState::Finished);
  ASSERT_EQ(b.state, JobState::Finished);
  EXPECT_EQ(a.weights.values, b.weights.values);
  ASSERT_EQ(a.policies.size(), b.policies.size());
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    EXPECT_EQ(a.runs[r].curve, b.runs[r].curve);
    EXPECT_EQ(learn::serialize_policy(a.policies[r]), learn::serialize_policy(b.policies[r]));
  }
}

TEST(TrainingJob, MissingMapFileFailsNamingTheFile) {
  TrainingSpec spec = small_spec(100, 2, 1);
  spec.map_paths.push_back(test::maps_dir() + "/thesis/no_such_map.json");
  const JobSnapshot s = run_to_end(spec);
  EXPECT_EQ(s.state, JobState::Failed);
  EXPECT_NE(s.message.find("no_such_map.json: cannot open"), std::string::npos) << s.message;
  EXPECT_EQ(s.episodes_done, 0);
  EXPECT_TRUE(s.policies.empty());

  TrainingSpec field = small_spec(100, 1, 1);
  field.map_paths = {test::maps_dir() + "/eurobot2015.json"};
  const JobSnapshot f = run_to_end(field);
  EXPECT_EQ(f.state, JobState::Failed);
  EXPECT_NE(f.message.find("eurobot2015.json: kind: training and evaluation needs a grid map"), std::string::npos)
      << f.message;

  TrainingSpec none = small_spec(100, 0, 1);
  const JobSnapshot n = run_to_end(none);
  EXPECT_EQ(n.state, JobState::Failed);
  EXPECT_NE(n.message.find("runs"), std::string::npos) << n.message;

  TrainingSpec frozen = small_spec(100, 1, 1);
  frozen.config.params.alpha = 0.0;
  const JobSnapshot z = run_to_end(frozen);
  EXPECT_EQ(z.state, JobState::Failed);
  EXPECT_NE(z.message.find("alpha > 0"), std::string::npos) << z.message;
}

