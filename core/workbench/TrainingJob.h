#pragma once
/// The model behind the workbench's training panel: SARSA training of several runs in the background with a
/// snapshot the GUI polls every frame (progress, learning curves, the weight matrix of thesis figure 5.1, the
/// trained policies), and the greedy evaluation of policies beside the optimum of each map (figure 5.2).
/// `eurosim train` and `eurosim eval` use the same pieces (`train_runs`, `make_policy`, `evaluate_policies`),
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

#include "common/AtomicFile.h"
#include "grid/GridSolver.h"
#include "learn/PolicyFile.h"
#include "learn/SarsaTrainer.h"
#include "world/Map.h"

namespace eurosim::workbench {

// ---------------------------------------------------------------------------------------------------------
// Files: validated at the boundary, every error names the file.

/// A value read from a file, or `error`: one line per problem, each `FILE: WHERE: WHAT`.
template <class T>
struct Loaded {
  std::optional<T> value;
  std::string error;
  bool ok() const { return value.has_value(); }
};

/// The training form of a grid map: name, content hash of its canonical text (recorded in policy files) and
/// grid. `map` must be a grid map.
learn::TrainMap to_train_map(const Map& map);

/// Loads a grid map for training or evaluation; a field map is an error.
Loaded<learn::TrainMap> load_train_map(const std::string& path);

/// Loads a policy file (learn::load_policy_file with its problems formatted).
Loaded<learn::Policy> load_policy(const std::string& path);

/// Saves a policy atomically; on failure `error` names the file and the operating system's reason.
WriteResult save_policy(const std::string& path, const learn::Policy& policy);

// ---------------------------------------------------------------------------------------------------------
// Runs: R independent trainings of one configuration.

/// Seed of run `run` of a job whose base seed is `base_seed`: an independent stream derived from it
/// (Rng::derive), so run r is the same whether one run or many are trained, on one thread or two.
std::uint64_t run_seed(std::uint64_t base_seed, int run);

/// Mean Pf of the greedy policy over `maps` (the training maps), one deterministic episode each.
double greedy_pf(const learn::QFunction& q, const learn::FeatureSet& features, const std::vector<learn::TrainMap>& maps);

/// The policy file contents of a finished run; `config.seed` is the run's own seed (`run_seed`).
learn::Policy make_policy(const learn::TrainConfig& config, const std::vector<learn::TrainMap>& maps,
                          const learn::TrainResult& result);

struct RunResult {
  int run = 0;
  std::uint64_t seed = 0;      ///< run_seed(config.seed, run)
  learn::TrainResult result;   ///< `cancelled` with 0 episodes for a run cancelled before it started
  double greedy_pf = 0.0;      ///< greedy_pf on the training maps; 0 for a cancelled run
};

/// Called from the training threads (one or two at once: guard shared state).
struct RunCallbacks {
  int every = 0;  ///< on_progress after every `every` episodes of a run [Limit: >= 0; 0: never]
  std::function<void(int run, int episodes_done, double recent_pf)> on_progress;
  std::function<void(const RunResult& finished)> on_finished;  ///< every run, whatever its end
};

/// Trains runs 0..runs-1 (seeds `run_seed(config.seed, r)`) on up to `threads` threads, in run order as
/// threads free up. Results are independent of `threads`. With `cancel` set, the run in progress stops
/// within one episode and later runs end at once, `cancelled`. Returns one result per run, in run order.
/// [Limit: runs >= 1, threads >= 1 (clamped to runs)]
std::vector<RunResult> train_runs(const std::vector<learn::TrainMap>& maps, const learn::TrainConfig& config, int runs,
                                  int threads, const RunCallbacks& callbacks = {},
                                  const std::atomic<bool>* cancel = nullptr);

// ---------------------------------------------------------------------------------------------------------
// Statistics for the plots.

/// Trailing moving average: out[i] = mean of v[max(0, i − window + 1) .. i], so out has v's size and the
/// first points average what exists so far. [Limit: window >= 1]
std::vector<double> moving_average(const std::vector<double>& v, int window);

/// Minimum, quartiles and maximum of a sample, for a box plot. Quartiles interpolate linearly between order
/// statistics at position (n − 1)·p (NumPy's default, R's type 7). All zero with count 0 for no values.
struct FiveNumberSummary {
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
  int count = 0;
};
FiveNumberSummary five_number_summary(std::vector<double> values);

/// Weight vectors of several policies side by side, for a heat map (thesis figure 5.1): one row per weight
/// (the bias "w0" first, then the features; per-action policies stack "PickBox: …" over "Deliver: …"
/// rows), one column per policy.
struct WeightMatrix {
  std::vector<std::string> row_names;
  std::vector<int> column_runs;   ///< run index of each column (training jobs); else 0, 1, 2, ...
  Eigen::MatrixXd values;         ///< row_names.size() × column_runs.size()
};

/// The matrix of `policies`, which must share their feature set and weights mode (asserted). Empty (no
/// rows) when a policy is neural: its parameters have no meaning per feature.
WeightMatrix weight_matrix(const std::vector<learn::Policy>& policies, std::vector<int> column_runs = {});

// ---------------------------------------------------------------------------------------------------------
// Training job.

struct TrainingSpec {
  std::vector<learn::TrainMap> maps;    ///< maps given directly
  std::vector<std::string> map_paths;   ///< grid map files, loaded in the job's thread and added after `maps`
  /// Features, weights mode, SARSA parameters (a preset from learn::find_params_preset, possibly edited;
  /// `params_name` names it in policy files), rewards, episodes per run, curve_points, and the base seed.
  learn::TrainConfig config;
  int runs = 1;             ///< independent runs, seeds run_seed(config.seed, r) [Limit: 1..10000]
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
  WeightMatrix weights;                ///< of `policies`; column_runs says which run each column is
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
  void on_finished(const RunResult& r, const std::vector<learn::TrainMap>& maps);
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

// ---------------------------------------------------------------------------------------------------------
// Evaluation of policies beside the optimum.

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
Evaluation evaluate_policies(const std::vector<learn::Policy>& policies, const std::vector<learn::TrainMap>& maps,
                             grid::Objective objective = grid::Objective::Performance,
                             grid::ExactSolverLimits limits = {});

/// As evaluate_policies, loading the policy and map files first; the first file that fails is the error.
Loaded<Evaluation> evaluate_policy_files(const std::vector<std::string>& policy_paths,
                                         const std::vector<std::string>& map_paths,
                                         grid::Objective objective = grid::Objective::Performance,
                                         grid::ExactSolverLimits limits = {});

}  // namespace eurosim::workbench
