#include "learn/SarsaTrainer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/Random.h"
#include "world/Scoring.h"

namespace eurosim::learn {
namespace {

/// Per-map state of a training run: environment and extractor built once, reused every episode.
struct MapContext {
  explicit MapContext(const TrainMap& m, const TrainConfig& c) : env(m.grid, c.rewards), fx(env, c.features) {}
  grid::GridEnv env;
  FeatureExtractor fx;
};

/// ε-greedy choice; writes the chosen action's features into `f`.
grid::GridAction choose(const LinearQ& q, const FeatureExtractor& fx, const grid::GridState& s,
                        const std::vector<grid::GridAction>& legal, double rho, Rng& rng, std::vector<double>& f) {
  grid::GridAction a;
  if (rng.uniform() < rho) {
    a = legal[rng.below(legal.size())];
  } else {
    a = greedy_action(q, fx, s, legal);
  }
  fx.extract(s, a, f.data());
  return a;
}

/// The eligibility traces of a run: one vector per weight vector, cleared at every episode's start.
class EligibilityTraces {
 public:
  EligibilityTraces(const LinearQ& q, const SarsaParams& p) : decay_(p.gamma * p.lambda), kind_(p.traces) {
    for (const Eigen::VectorXd& w : q.weights()) e_.push_back(Eigen::VectorXd::Zero(w.size()));
  }
  void clear() {
    for (Eigen::VectorXd& e : e_) e.setZero();
  }
  /// One SARSA(λ) step for action `a` with features `f`: decays every trace, adds ∇Q(s, a) and moves the
  /// weights by α·δ·e. With λ = 0 the traces are exactly [1, F(s, a)] and 0, so this is SARSA(0)'s update.
  void step(LinearQ& q, grid::GridAction a, const double* f, double alpha_delta) {
    const std::size_t k = q.mode() == WeightsMode::Single ? 0 : static_cast<std::size_t>(LinearQ::type_index(a));
    for (Eigen::VectorXd& e : e_) e *= decay_;
    Eigen::VectorXd& e = e_[k];
    if (kind_ == Traces::Accumulating) {
      e[0] += 1.0;
      e.tail(q.features()) += Eigen::Map<const Eigen::VectorXd>(f, q.features());
    } else {
      e[0] = 1.0;
      for (int i = 0; i < q.features(); ++i) {
        if (f[i] != 0.0) e[i + 1] = f[i];
      }
    }
    for (std::size_t v = 0; v < e_.size(); ++v) q.weights()[v] += alpha_delta * e_[v];
  }

 private:
  double decay_;
  Traces kind_;
  std::vector<Eigen::VectorXd> e_;
};

}  // namespace

const char* to_string(Traces t) { return t == Traces::Replacing ? "replacing" : "accumulating"; }

std::optional<Traces> parse_traces(const std::string& name) {
  if (name == "replacing") return Traces::Replacing;
  if (name == "accumulating") return Traces::Accumulating;
  return std::nullopt;
}

std::optional<SarsaParams> find_params_preset(const std::string& name) {
  if (name == "normal") return SarsaParams{0.1, 0.6, 0.05, 0.0};
  if (name == "multi") return SarsaParams{0.3, 0.6, 0.05, 0.0};
  if (name == "initial") return SarsaParams{0.7, 0.3, 0.2, 0.0};
  // Not from the thesis: a far-sighted discount and a small step, which per-action weights need to learn
  // to fill the robot before delivering (see the note of the decision-policy issue for the measurements).
  if (name == "tuned") return SarsaParams{0.02, 0.99, 0.1, 0.0};
  return std::nullopt;
}

grid::GridAction greedy_action(const LinearQ& q, const FeatureExtractor& fx, const grid::GridState& s,
                               const std::vector<grid::GridAction>& legal, std::vector<double>* q_values) {
  double f[kMaxFeatures];
  grid::GridAction best = legal.front();
  double best_q = -INFINITY;
  if (q_values) q_values->clear();
  for (grid::GridAction a : legal) {
    fx.extract(s, a, f);
    const double v = q.value(a, f);
    if (q_values) q_values->push_back(v);
    if (v > best_q) {
      best_q = v;
      best = a;
    }
  }
  return best;
}

grid::GridState play_greedy(const LinearQ& q, const grid::GridEnv& env, const FeatureSet& features,
                            std::vector<grid::GridAction>* actions) {
  const FeatureExtractor fx(env, features);
  grid::GridState s = env.initial_state();
  std::vector<grid::GridAction> legal;
  while (!env.is_terminal(s)) {
    env.legal_actions(s, legal);
    const grid::GridAction a = greedy_action(q, fx, s, legal);
    if (actions) actions->push_back(a);
    env.step(s, a);
  }
  return s;
}

int curve_bucket_episodes(const TrainConfig& config) {
  return std::max(1, config.episodes / std::max(1, config.curve_points));
}

TrainResult train_sarsa(const std::vector<TrainMap>& maps, const TrainConfig& config, TrainProgress progress) {
  TrainResult result;
  result.q = LinearQ(config.features.size(), config.weights);
  std::vector<std::unique_ptr<MapContext>> contexts;
  for (const TrainMap& m : maps) contexts.push_back(std::make_unique<MapContext>(m, config));
  Rng rng(config.seed);
  const int bucket = curve_bucket_episodes(config);
  double bucket_sum = 0.0;
  int bucket_count = 0;
  std::vector<double> f(static_cast<std::size_t>(config.features.size()));
  std::vector<double> f_next(f.size());
  std::vector<grid::GridAction> legal;
  EligibilityTraces traces(result.q, config.params);
  for (int e = 0; e < config.episodes; ++e) {
    // Step 0. Cancellation is checked between episodes only, so a cancelled run stops with whole episodes.
    if (progress.cancel && progress.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      result.message = "cancelled after " + std::to_string(e) + " of " + std::to_string(config.episodes) + " episodes";
      break;
    }
    // Step 1. The episode's map: the only one, or a uniformly random one of several.
    const MapContext& ctx = *contexts[maps.size() == 1 ? 0 : rng.below(maps.size())];
    const double alpha = config.params.alpha / (1.0 + config.params.alpha_decay * e);
    grid::GridState s = ctx.env.initial_state();
    if (ctx.env.is_terminal(s)) continue;
    const std::vector<Eigen::VectorXd> episode_start = result.q.weights();
    traces.clear();
    ctx.env.legal_actions(s, legal);
    grid::GridAction a = choose(result.q, ctx.fx, s, legal, config.params.rho, rng, f);
    for (;;) {
      // Step 2. Act, observe the reward and the next state.
      const double q_sa = result.q.value(a, f.data());
      const grid::StepResult r = ctx.env.step(s, a);
      ++result.decisions;
      // Step 3. δ = r + γ Q(s', a') − Q(s, a), or r − Q(s, a) at a terminal state; e ← γλe + ∇Q(s, a);
      // w += α δ e (with λ = 0: w += α δ [1, F(s, a)]).
      double delta = r.reward - q_sa;
      grid::GridAction next{};
      if (!r.done) {
        ctx.env.legal_actions(s, legal);
        next = choose(result.q, ctx.fx, s, legal, config.params.rho, rng, f_next);
        delta += config.params.gamma * result.q.value(next, f_next.data());
      }
      traces.step(result.q, a, f.data(), alpha * delta);
      if (!std::isfinite(delta) || !result.q.finite()) {
        result.q.weights() = episode_start;  // keep the last finite weights, from before this episode
        result.diverged = true;
        result.message = "weights became non-finite at episode " + std::to_string(e + 1) + " of " +
                         std::to_string(config.episodes) + " (alpha " + std::to_string(alpha) +
                         " is too high for these features)";
        result.episodes_run = e + 1;
        return result;
      }
      if (r.done) break;
      a = next;
      f.swap(f_next);
    }
    // Step 4. Learning curve and progress.
    bucket_sum += performance(s.outcome);
    if (++bucket_count == bucket) {
      result.curve.push_back(bucket_sum / bucket_count);
      bucket_sum = 0.0;
      bucket_count = 0;
    }
    result.episodes_run = e + 1;
    if (progress.callback && progress.every > 0 && (e + 1) % progress.every == 0) {
      progress.callback(progress.user, e + 1, config.episodes, result.curve.empty() ? 0.0 : result.curve.back());
    }
  }
  if (bucket_count > 0) result.curve.push_back(bucket_sum / bucket_count);
  return result;
}

}  // namespace eurosim::learn
