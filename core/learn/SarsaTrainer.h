#pragma once
/// SARSA(λ) (SARSA(0) by default) with ε-greedy exploration and linear or neural value-function approximation
/// (thesis sections 2.2.4, 4.3, 5.2.5; semi-gradient SARSA(λ), Sutton and Barto 12.7), on one map or a random
/// map per episode from several. Stabilisers beyond the thesis, all off by default: decaying exploration,
/// a step size normalised by the gradient's norm, clipped TD errors, and keeping the best greedy snapshot.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid/GridEnv.h"
#include "core/learn/Features.h"
#include "core/learn/QFunction.h"

namespace eurosim::learn {

/// Eligibility traces of SARSA(λ) (Sutton and Barto, 12.7): e ← γλ·e, then for the weights of the acting
/// action's type, accumulating: e += ∇Q = [1, F(s, a)]; replacing: e_i = ∇Q_i wherever ∇Q_i ≠ 0.
enum class Traces : std::uint8_t { Replacing, Accumulating };
const char* to_string(Traces t);
std::optional<Traces> parse_traces(const std::string& name);

/// Learning parameters. Presets from table 5.2 and section 5.3.1.
struct SarsaParams {
  double alpha = 0.1;        ///< learning rate α [Limit: (0, 1]]
  double gamma = 0.6;        ///< discount per decision γ [Limit: [0, 1]]
  double rho = 0.05;         ///< exploration rate ρ: probability of a random action [Limit: [0, 1]]
  double alpha_decay = 0.0;  ///< α_e = α / (1 + alpha_decay · e) at episode e [Limit: >= 0]
  double lambda = 0.0;       ///< trace decay λ of SARSA(λ); 0 gives SARSA(0) bit for bit [Limit: [0, 1]]
  Traces traces = Traces::Replacing;
  double rho_decay = 0.0;    ///< ρ_e = ρ / (1 + rho_decay · e) at episode e [Limit: >= 0]
  bool normalised_step = false;  ///< α_t = α / ‖∇y‖² (normalised LMS; ‖∇y‖ >= 1 because of the bias)
  double delta_clip = 0.0;   ///< |δ| / output_scale clipped to this; 0: no clipping [Limit: >= 0]
};

/// The SARSA parameters of the recipe `name` (learn/Recipes.h): "normal" (0.1, 0.6, 0.05), "multi" (0.3,
/// 0.6, 0.05), "initial" (0.7, 0.3, 0.2) from the thesis; EuroSim's "tuned" (0.02, 0.99, 0.1), "stable" and
/// "geometry" (0.3, 1, 0.1, normalised step) and "stable-neural" (0.03, 1, 0.1, TD error clipped to ±1).
std::optional<SarsaParams> find_params_preset(const std::string& name);

struct TrainMap {
  std::string name;
  std::string hash;   ///< content hash of the canonical map text
  GridSpec grid;
};

struct TrainConfig {
  FeatureSet features;
  WeightsMode weights = WeightsMode::Single;
  SarsaParams params;
  std::string params_name = "normal";
  grid::GridRewardConfig rewards;
  Approximator approximator = Approximator::Linear;
  std::vector<int> hidden = {32, 32};  ///< hidden layers of the network (neural only)
  double output_scale = 100.0;         ///< Q = output_scale · network output (neural only) [Limit: > 0]
  int episodes = 30000;                ///< [Limit: >= 0; 0: the initial weights, untrained]
  std::uint64_t seed = 1;
  int curve_points = 100;              ///< learning-curve resolution: averages over episodes / curve_points
  /// Snapshot selection: every `select_every` episodes (and at the end) the greedy policy is played on
  /// `select_maps` (the training maps when empty); the result holds the snapshot with the best mean Pf,
  /// the latest on ties. 0: the result is the last weights.
  int select_every = 0;
  std::vector<TrainMap> select_maps;
  /// Linear only: the weights every head starts from, [w0, w1..wn] (empty: zeros). With 0 episodes this is
  /// a fixed, untrained policy (the ablation's "Rollout heuristic": weight 1 on GreedyRollout).
  std::vector<double> initial_weights;
};

/// Episodes averaged into one learning-curve point: max(1, episodes / curve_points).
int curve_bucket_episodes(const TrainConfig& config);

/// A learning curve built episode by episode: the mean of every `episodes` consecutive values is one point
/// (the grid trainer and the field trainer).
class CurveBuckets {
 public:
  explicit CurveBuckets(int episodes) : episodes_(episodes) {}
  /// Adds one episode's value; a full bucket becomes a point of `curve`.
  void add(double value, std::vector<double>& curve) {
    sum_ += value;
    if (++count_ == episodes_) flush(curve);
  }
  /// A last, partly filled bucket becomes a point too (the run ended or stopped early).
  void flush(std::vector<double>& curve) {
    if (count_ > 0) curve.push_back(sum_ / count_);
    sum_ = 0.0;
    count_ = 0;
  }

 private:
  int episodes_;
  double sum_ = 0.0;
  int count_ = 0;
};

struct TrainResult {
  QFunction q;
  std::vector<double> curve;           ///< mean Pf of the episodes in each learning-curve bucket
  int episodes_run = 0;
  std::uint64_t decisions = 0;
  bool diverged = false;               ///< non-finite weights stopped the run; `q` then holds the weights
                                       ///< from the start of the episode in which it happened
  bool cancelled = false;              ///< `TrainProgress::cancel` stopped the run after `episodes_run`
                                       ///< episodes; `q` and `curve` hold what was learnt until then
  std::string message;                 ///< why training stopped early (non-finite weights, cancelled), else empty
  int selected_episode = 0;            ///< with select_every: episodes trained by the kept snapshot
  double selected_pf = 0.0;            ///< with select_every: its mean greedy Pf on the selection maps
};

/// Called after every `every` episodes with (episodes done, mean Pf of the last ones); for progress bars.
/// `recent_pf` is the last complete learning-curve point (0 before the first).
struct TrainProgress {
  int every = 0;
  void (*callback)(void* user, int done, int total, double recent_pf) = nullptr;
  void* user = nullptr;
  /// Read before every episode; when it holds true, training stops there and the result is `cancelled`.
  /// Another thread may set it at any time. Null: never cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

/// Trains one policy. Deterministic: the same config and seed give the same weights bit for bit.
TrainResult train_sarsa(const std::vector<TrainMap>& maps, const TrainConfig& config, TrainProgress progress = {});

/// The greedy policy's choice (highest Q, first on ties) among `legal` in state `s`.
grid::GridAction greedy_action(const QFunction& q, const FeatureExtractor& fx, const grid::GridState& s,
                               const std::vector<grid::GridAction>& legal, std::vector<double>* q_values = nullptr);

/// Plays one episode greedily; returns the final state (outcome, crash, time-out).
grid::GridState play_greedy(const QFunction& q, const grid::GridEnv& env, const FeatureSet& features,
                            std::vector<grid::GridAction>* actions = nullptr);
grid::GridState play_greedy(const QFunction& q, const grid::GridEnv& env, const FeatureExtractor& fx,
                            std::vector<grid::GridAction>* actions = nullptr);

}  // namespace eurosim::learn
