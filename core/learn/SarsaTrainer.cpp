#include "core/learn/SarsaTrainer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>

#include "core/common/Random.h"
#include "core/learn/EligibilityTraces.h"
#include "core/learn/Recipes.h"
#include "core/world/Scoring.h"

namespace eurosim::learn {
namespace {

/// Per-map state of a training run: environment and extractor built once, reused every episode.
struct MapContext {
  explicit MapContext(const TrainMap& m, const TrainConfig& c) : env(m.grid, c.rewards), fx(env, c.features) {}
  grid::GridEnv env;
  FeatureExtractor fx;
};

/// Index in `legal` of the greedy action (highest Q, first on ties); `rows` receives every candidate's
/// features (FeatureExtractor::extract_all) and `q_values`, when given, every candidate's Q.
std::size_t greedy_index(const QFunction& q, const FeatureExtractor& fx, const grid::GridState& s,
                         const std::vector<grid::GridAction>& legal, std::vector<double>& rows,
                         std::vector<double>* q_values = nullptr) {
  const std::size_t nf = static_cast<std::size_t>(fx.size());
  rows.resize(legal.size() * nf);
  fx.extract_all(s, legal, rows.data());
  std::size_t best = 0;
  double best_q = -INFINITY;
  if (q_values) q_values->resize(legal.size());
  for (std::size_t i = 0; i < legal.size(); ++i) {
    const double v = q.value(legal[i], rows.data() + i * nf);
    if (q_values) (*q_values)[i] = v;
    if (v > best_q) {
      best_q = v;
      best = i;
    }
  }
  return best;
}

/// ε-greedy choice; writes the chosen action's features into `f` and its Q into `q_chosen`.
grid::GridAction choose(const QFunction& q, const FeatureExtractor& fx, const grid::GridState& s,
                        const std::vector<grid::GridAction>& legal, double rho, Rng& rng, std::vector<double>& f,
                        std::vector<double>& rows, std::vector<double>& q_values, double& q_chosen) {
  if (rng.uniform() < rho) {
    const grid::GridAction a = legal[rng.below(legal.size())];
    fx.extract(s, a, f.data());
    q_chosen = q.value(a, f.data());
    return a;
  }
  const std::size_t i = greedy_index(q, fx, s, legal, rows, &q_values);
  std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>(i * f.size()), f.size(), f.begin());
  q_chosen = q_values[i];  // the greedy scan's Q of the same action, features and weights
  return legal[i];
}

/// Mean greedy Pf over the selection maps.
double greedy_mean_pf(const QFunction& q, const std::vector<std::unique_ptr<MapContext>>& maps) {
  double sum = 0.0;
  for (const auto& m : maps) sum += performance(play_greedy(q, m->env, m->fx).outcome);
  return maps.empty() ? 0.0 : sum / static_cast<double>(maps.size());
}

}  // namespace

const char* to_string(Traces t) { return t == Traces::Replacing ? "replacing" : "accumulating"; }

std::optional<Traces> parse_traces(const std::string& name) {
  if (name == "replacing") return Traces::Replacing;
  if (name == "accumulating") return Traces::Accumulating;
  return std::nullopt;
}

std::optional<SarsaParams> find_params_preset(const std::string& name) {
  const Recipe* r = find_recipe(name);
  if (!r) return std::nullopt;
  return r->params;
}

grid::GridAction greedy_action(const QFunction& q, const FeatureExtractor& fx, const grid::GridState& s,
                               const std::vector<grid::GridAction>& legal, std::vector<double>* q_values) {
  thread_local std::vector<double> rows;
  return legal[greedy_index(q, fx, s, legal, rows, q_values)];
}

grid::GridState play_greedy(const QFunction& q, const grid::GridEnv& env, const FeatureSet& features,
                            std::vector<grid::GridAction>* actions) {
  return play_greedy(q, env, FeatureExtractor(env, features), actions);
}

grid::GridState play_greedy(const QFunction& q, const grid::GridEnv& env, const FeatureExtractor& fx,
                            std::vector<grid::GridAction>* actions) {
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
  const int nf = config.features.size();
  // The network's initial weights come from their own stream, so they do not shift the episodes' draws.
  result.q = config.approximator == Approximator::Neural
                 ? QFunction::neural(nf, config.weights, config.hidden, config.output_scale,
                                     Rng::derive(config.seed, 0x6e6e))
                 : QFunction(nf, config.weights);
  if (!config.initial_weights.empty() && config.approximator == Approximator::Linear) {
    assert(static_cast<int>(config.initial_weights.size()) == nf + 1 && "one weight per feature plus the bias");
    for (Eigen::VectorXd& w : result.q.parameters()) {
      w = Eigen::Map<const Eigen::VectorXd>(config.initial_weights.data(), nf + 1);
    }
  }
  const double unit = result.q.output_scale();
  std::vector<std::unique_ptr<MapContext>> contexts;
  for (const TrainMap& m : maps) contexts.push_back(std::make_unique<MapContext>(m, config));
  std::vector<std::unique_ptr<MapContext>> selection;
  if (config.select_every > 0) {
    for (const TrainMap& m : config.select_maps.empty() ? maps : config.select_maps) {
      selection.push_back(std::make_unique<MapContext>(m, config));
    }
  }
  std::vector<Eigen::VectorXd> best = result.q.parameters();
  double best_pf = -INFINITY;
  const auto consider_snapshot = [&](int episodes_done) {
    const double pf = greedy_mean_pf(result.q, selection);
    if (pf >= best_pf) {
      best_pf = pf;
      best = result.q.parameters();
      result.selected_episode = episodes_done;
      result.selected_pf = pf;
    }
  };
  Rng rng(config.seed);
  CurveBuckets curve(curve_bucket_episodes(config));
  std::vector<double> f(static_cast<std::size_t>(nf));
  std::vector<double> f_next(f.size());
  Eigen::VectorXd grad(result.q.parameter_count());
  std::vector<double> rows;      // features of every candidate of a decision
  std::vector<double> q_values;  // and their Q
  std::vector<grid::GridAction> legal;
  grid::GridState s;             // the episode's state, its storage reused from episode to episode
  std::vector<Eigen::VectorXd> episode_start = result.q.parameters();
  EligibilityTraces traces(result.q, config.params);
  const SarsaParams& p = config.params;
  for (int e = 0; e < config.episodes; ++e) {
    // Step 0. Cancellation is checked between episodes only, so a cancelled run stops with whole episodes.
    if (progress.cancel && progress.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      result.message = "cancelled after " + std::to_string(e) + " of " + std::to_string(config.episodes) + " episodes";
      break;
    }
    // Step 1. The episode's map: the only one, or a uniformly random one of several.
    const MapContext& ctx = *contexts[maps.size() == 1 ? 0 : rng.below(maps.size())];
    const double alpha = p.alpha / (1.0 + p.alpha_decay * e);
    const double rho = p.rho_decay > 0.0 ? p.rho / (1.0 + p.rho_decay * e) : p.rho;
    ctx.env.reset(s);
    if (ctx.env.is_terminal(s)) continue;
    episode_start = result.q.parameters();  // same sizes: copied without allocating
    traces.clear();
    ctx.env.legal_actions(s, legal);
    double q_next = 0.0;  // Q(s', a') of the action chosen next, from the weights it was chosen with
    grid::GridAction a = choose(result.q, ctx.fx, s, legal, rho, rng, f, rows, q_values, q_next);
    for (;;) {
      // Step 2. Act, observe the reward and the next state.
      const double q_sa = result.q.gradient(a, f.data(), grad.data()) * unit;
      const grid::StepResult r = ctx.env.step(s, a);
      ++result.decisions;
      // Step 3. δ = r + γ Q(s', a') − Q(s, a), or r − Q(s, a) at a terminal state; e ← γλe + ∇Q(s, a);
      // θ += α δ e (with λ = 0: θ += α δ ∇Q). The network learns Q / output_scale, so δ is taken in
      // those units.
      double delta = r.reward - q_sa;
      grid::GridAction next{};
      if (!r.done) {
        ctx.env.legal_actions(s, legal);
        next = choose(result.q, ctx.fx, s, legal, rho, rng, f_next, rows, q_values, q_next);
        delta += p.gamma * q_next;
      }
      if (unit != 1.0) delta /= unit;
      if (p.delta_clip > 0.0) delta = std::clamp(delta, -p.delta_clip, p.delta_clip);
      const double step_alpha = p.normalised_step ? alpha / grad.squaredNorm() : alpha;
      traces.step(result.q, static_cast<std::size_t>(result.q.head(a)), grad, step_alpha * delta);
      if (!std::isfinite(delta) || !result.q.finite()) {
        result.q.parameters() = episode_start;  // keep the last finite weights, from before this episode
        result.diverged = true;
        result.message = "weights became non-finite at episode " + std::to_string(e + 1) + " of " +
                         std::to_string(config.episodes) + " (alpha " + std::to_string(alpha) +
                         " is too high for these features)";
        result.episodes_run = e + 1;
        if (config.select_every > 0 && result.selected_episode > 0) result.q.parameters() = best;
        return result;
      }
      if (r.done) break;
      a = next;
      f.swap(f_next);
    }
    // Step 4. Learning curve, snapshot selection and progress.
    curve.add(performance(s.outcome), result.curve);
    result.episodes_run = e + 1;
    if (config.select_every > 0 && (e + 1) % config.select_every == 0) consider_snapshot(e + 1);
    if (progress.callback && progress.every > 0 && (e + 1) % progress.every == 0) {
      progress.callback(progress.user, e + 1, config.episodes, result.curve.empty() ? 0.0 : result.curve.back());
    }
  }
  curve.flush(result.curve);
  if (config.select_every > 0) {
    if (result.episodes_run % config.select_every != 0 || result.episodes_run == 0) consider_snapshot(result.episodes_run);
    result.q.parameters() = best;
  }
  return result;
}

}  // namespace eurosim::learn
