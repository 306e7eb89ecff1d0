#pragma once
/// The model behind the workbench's training panel: SARSA training of several runs in the background with a
/// snapshot the GUI polls every frame (progress, learning curves, the weight matrix of thesis figure 5.1, the
/// trained policies), and the greedy evaluation of policies beside the optimum of each map (figure 5.2).
/// `eurosim train` and `eurosim eval` use the same pieces (`learn::train_runs`, `learn::make_policy`, `learn::evaluate_policies`),
/// so the GUI and the command line train and score identically. Nothing here draws or prints, and no
/// exception leaves a job's thread: failures become a state with a message.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "core/common/Statistics.h"
#include "core/learn/Training.h"

namespace eurosim::workbench {

// ---------------------------------------------------------------------------------------------------------
// Training job.

struct TrainingSpec {
  std::vector<learn::TrainMap> maps;    ///< maps given directly
  std::vector<std::string> map_paths;   ///< grid map files, loaded in the job's thread and added after `maps`
  /// Features, weights mode, SARSA parameters (a preset from learn::find_params_preset, possibly edited;
  /// `params_name` names it in policy files), rewards, episodes per run, curve_points, and the base seed.
  learn::TrainConfig config;
  int runs = 1;             ///< independent runs, seeds learn::run_seed(config.seed, r) [Limit: 1..10000]
                            ///< (the seeds of `eurosim train --seed S --runs R`, so both give the same runs)
  int threads = 1;          ///< training threads [Limit: 1..2; more is clamped to 2]
  int average_window = 10;  ///< moving-average window of the learning curves, in curve points [Limit: >= 1]
};

enum class JobState : std::uint8_t {
  Running,    ///< loading maps or training
  Finished,   ///< every run ended (some may have diverged: see RunView::status)
  Cancelled,  ///< cancel() stopped it; the runs finished before are kept
  Failed,     ///< nothing trained: bad spec or map file; `message` says what and names the file
};
const char* to_string(JobState s);

enum class RunStatus : std::uint8_t { Waiting, Training, Finished, Diverged, Cancelled };
const char* to_string(RunStatus s);

struct RunView {
  int run = 0;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::Waiting;
  int episodes_done = 0;
  double greedy_pf = 0.0;              ///< once Finished or Diverged
  /// Mean Pf per curve bucket (learn::curve_bucket_episodes) so far; when the run ends, exactly
  /// TrainResult::curve (which adds the last, partial bucket).
  std::vector<double> curve;
  std::vector<double> curve_average;   ///< moving_average(curve, average_window)
  std::string message;                 ///< divergence or cancellation
};

/// Everything the training panel shows, copied out under the job's lock.
struct JobSnapshot {
  JobState state = JobState::Running;
  std::string message;                 ///< Failed: the error; Cancelled: how far it got
  std::int64_t episodes_done = 0;      ///< over all runs
  std::int64_t episodes_total = 0;     ///< runs × episodes
  int runs_finished = 0;               ///< runs that ended Finished or Diverged
  int current_run = -1;                ///< lowest-numbered run in training, -1 when none
  std::vector<std::string> map_names;  ///< once loaded
  std::vector<RunView> runs;           ///< one per run, in run order
  std::vector<learn::Policy> policies; ///< of the finished runs in run order, ready to save
  learn::WeightMatrix weights;                ///< of `policies`; column_runs says which run each column is
};

/// A training job on a background thread. The GUI calls snapshot() (or first revision(), to skip unchanged
/// frames) every frame; training holds the lock only to publish an episode's progress. The destructor
/// cancels and joins, so a job never outlives its owner.
class TrainingJob {
 public:
  explicit TrainingJob(TrainingSpec spec);
  ~TrainingJob();
  TrainingJob(const TrainingJob&) = delete;
  TrainingJob& operator=(const TrainingJob&) = delete;

  /// Asks the job to stop; training stops within one episode. Idempotent; no effect once it has ended.
  void cancel();
  /// Blocks until the job has ended (tests, headless tools). Call from the owning thread.
  void wait();
  /// True once the state is no longer Running.
  bool done() const { return done_.load(std::memory_order_acquire); }
  /// Increases whenever the snapshot changes.
  std::uint64_t revision() const { return revision_.load(std::memory_order_acquire); }
  JobSnapshot snapshot() const;
  const TrainingSpec& spec() const { return spec_; }

 private:
  void run() noexcept;
  std::optional<std::string> load_and_check(std::vector<learn::TrainMap>& maps) const;
  void on_progress(int run, int episodes_done, double recent_pf);
  void on_finished(const learn::RunResult& r, const std::vector<learn::TrainMap>& maps);
  void end(JobState state, std::string message);

  const TrainingSpec spec_;
  const int bucket_episodes_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> revision_{0};
  mutable std::mutex mutex_;
  JobSnapshot state_;
  std::thread thread_;  // last: starts once every other member exists
};

}  // namespace eurosim::workbench
