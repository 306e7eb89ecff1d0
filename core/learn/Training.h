#pragma once
/// The training service every front end shares — `eurosim train`, the experiment runner and the workbench's
/// training job: grid maps and policy files loaded at the boundary, R independent runs of one configuration
/// with derived seeds on one or two threads, and the policy file of a finished run. Nothing here draws,
/// prints or keeps state between calls.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/AtomicFile.h"
#include "core/common/Loaded.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/SarsaTrainer.h"
#include "core/world/Map.h"

namespace eurosim::learn {

// ---------------------------------------------------------------------------------------------------------
// Files: validated at the boundary, every error names the file.

/// The training form of a grid map: name, content hash of its canonical text (recorded in policy files) and
/// grid. `map` must be a grid map.
TrainMap to_train_map(const Map& map);

/// Loads a grid map for training or evaluation; a field map is an error.
Loaded<TrainMap> load_train_map(const std::string& path);

/// Loads a policy file (load_policy_file with its problems formatted).
Loaded<Policy> load_policy(const std::string& path);

/// Saves a policy atomically; on failure `error` names the file and the operating system's reason.
WriteResult save_policy(const std::string& path, const Policy& policy);

// ---------------------------------------------------------------------------------------------------------
// The policy file of a run: one filling of learn::Policy for every trainer (grid and field).

/// How a run was trained, in the terms of its policy file.
struct PolicyRecipe {
  FeatureSet features;
  std::string params_name;
  SarsaParams params;
  grid::GridRewardConfig rewards;       ///< grid runs; the field keeps the defaults
  std::uint64_t seed = 0;               ///< the run's own seed (run_seed)
  int select_every = 0;
  std::vector<PolicyMapRef> maps;       ///< the training maps: name and content hash
  std::vector<std::string> opponents;   ///< field runs: the training opponents
  double match_s = 0.0;                 ///< field runs: the longest training match [Units: s]
};

/// The recipe of a grid run: `config.seed` is the run's own seed.
PolicyRecipe grid_recipe(const TrainConfig& config, const std::vector<TrainMap>& maps);

/// The policy file contents of a finished run (the field's trainer returns the same TrainResult), stamped
/// with this program's version.
Policy make_policy(const PolicyRecipe& recipe, const TrainResult& result);

// ---------------------------------------------------------------------------------------------------------
// Runs: R independent trainings of one configuration.

/// Seed of run `run` of a job whose base seed is `base_seed`: an independent stream derived from it
/// (Rng::derive), so run r is the same whether one run or many are trained, on one thread or two.
std::uint64_t run_seed(std::uint64_t base_seed, int run);

/// Mean Pf of the greedy policy over `maps` (the training maps), one deterministic episode each.
double greedy_pf(const QFunction& q, const FeatureSet& features, const std::vector<TrainMap>& maps);

struct RunResult {
  int run = 0;
  std::uint64_t seed = 0;      ///< run_seed(config.seed, run)
  TrainResult result;          ///< `cancelled` with 0 episodes for a run cancelled before it started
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
std::vector<RunResult> train_runs(const std::vector<TrainMap>& maps, const TrainConfig& config, int runs,
                                  int threads, const RunCallbacks& callbacks = {},
                                  const std::atomic<bool>* cancel = nullptr);

// ---------------------------------------------------------------------------------------------------------
// Weights side by side (thesis figure 5.1).

/// Weight vectors of several policies side by side, for a heat map: one row per weight (the bias "w0" first,
/// then the features; per-action policies stack "PickBox: …" over "Deliver: …" rows), one column per policy.
struct WeightMatrix {
  std::vector<std::string> row_names;
  std::vector<int> column_runs;   ///< run index of each column (training jobs); else 0, 1, 2, ...
  Eigen::MatrixXd values;         ///< row_names.size() × column_runs.size()
};

/// The matrix of `policies`, which must share their feature set and weights mode (asserted). Empty (no
/// rows) when a policy is neural: its parameters have no meaning per feature.
WeightMatrix weight_matrix(const std::vector<Policy>& policies, std::vector<int> column_runs = {});

}  // namespace eurosim::learn
