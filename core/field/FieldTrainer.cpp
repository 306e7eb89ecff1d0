#include "core/field/FieldTrainer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/common/Hash.h"
#include "core/common/Random.h"
#include "core/goap/FieldFeatures.h"
#include "core/learn/EligibilityTraces.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/MapFile.h"

namespace eurosim::field {
namespace {

/// Our robot's decisions during one training match: ε-greedy on Q, and the SARSA(λ) step of the previous
/// decision once its reward (the score gained since) is known.
class Learner final : public match::Decider {
 public:
  Learner(learn::QFunction& q, const FieldTrainConfig& c, Rng& rng, learn::EligibilityTraces& traces)
      : q_(q), c_(c), rng_(rng), traces_(traces), grad_(q.parameter_count()) {}

  void begin(double rho, double alpha, double score) {
    rho_ = rho;
    alpha_ = alpha;
    last_score_ = score;
    has_previous_ = false;
    traces_.clear();
  }

  goap::PlanAction choose(const match::Match& m, const goap::FieldDomain& domain, const goap::WorldState& s,
                          const std::vector<goap::PlanAction>& candidates, Vec2 opponent) override {
    if (fx_ == nullptr || &fx_->domain() != &domain) fx_ = std::make_unique<goap::FieldFeatureExtractor>(domain, c_.features);
    // Step 1. ε-greedy among the candidates (the first of equal values: deterministic).
    const int n = fx_->size();
    features_.resize(candidates.size() * static_cast<std::size_t>(n));
    std::size_t pick = 0;
    double best = -INFINITY;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      double* f = &features_[i * static_cast<std::size_t>(n)];
      fx_->extract(s, candidates[i], opponent, f);
      const double v = q_.value(goap::field_kind_index(candidates[i].kind), f);
      if (v > best) {
        best = v;
        pick = i;
      }
    }
    if (rng_.uniform() < rho_) pick = static_cast<std::size_t>(rng_.below(candidates.size()));
    const goap::PlanAction a = candidates[pick];
    const double* f = &features_[pick * static_cast<std::size_t>(n)];
    // Step 2. The previous decision's update, with the score gained since and this decision's value.
    const double score = m.score(m.our_team()).total;
    if (has_previous_) update(score - last_score_ + c_.params.gamma * q_.value(goap::field_kind_index(a.kind), f));
    // Step 3. Remember this decision: its gradient, value and head.
    ++decisions_;
    previous_q_ = q_.gradient(goap::field_kind_index(a.kind), f, grad_.data()) * q_.output_scale();
    previous_head_ = static_cast<std::size_t>(q_.head(goap::field_kind_index(a.kind)));
    previous_grad_ = grad_;
    has_previous_ = true;
    last_score_ = score;
    return a;
  }

  /// The last decision's update at the end of the match: δ = r − Q(s, a).
  void end(double final_score) {
    if (has_previous_) update(final_score - last_score_);
    has_previous_ = false;
  }

  bool finite() const { return finite_; }
  std::uint64_t decisions() const { return decisions_; }

 private:
  void update(double target) {
    double delta = target - previous_q_;
    const double unit = q_.output_scale();
    if (unit != 1.0) delta /= unit;
    if (c_.params.delta_clip > 0.0) delta = std::clamp(delta, -c_.params.delta_clip, c_.params.delta_clip);
    const double step = c_.params.normalised_step ? alpha_ / previous_grad_.squaredNorm() : alpha_;
    traces_.step(q_, previous_head_, previous_grad_, step * delta);
    finite_ = finite_ && std::isfinite(delta);
  }

  learn::QFunction& q_;
  const FieldTrainConfig& c_;
  Rng& rng_;
  learn::EligibilityTraces& traces_;
  std::unique_ptr<goap::FieldFeatureExtractor> fx_;
  std::vector<double> features_;
  Eigen::VectorXd grad_, previous_grad_;
  double rho_ = 0.0, alpha_ = 0.0, last_score_ = 0.0, previous_q_ = 0.0;
  std::size_t previous_head_ = 0;
  bool has_previous_ = false;
  bool finite_ = true;
  std::uint64_t decisions_ = 0;
};

double mean_score(const Map& map, const learn::QFunction& q, const learn::FeatureSet& features, match::OpponentKind opponent,
                  int matches, std::uint64_t seed, double match_s, match::NavMeshNavigatorFactory& navigators) {
  double sum = 0.0;
  for (int i = 0; i < matches; ++i) {
    match::MatchConfig c;
    c.strategy = match::Strategy::Policy;
    c.policy = {&q, features};
    c.opponent = opponent;
    c.seed = seed + static_cast<std::uint64_t>(i);
    c.duration_s = match_s;
    match::Match m(map, c, std::ref(navigators));
    m.run();
    sum += m.score(m.our_team()).total;
  }
  return matches > 0 ? sum / matches : 0.0;
}

}  // namespace

learn::SarsaParams field_params() {
  learn::SarsaParams p{0.1, 1.0, 0.1, 0.0};
  p.normalised_step = true;
  p.lambda = 0.5;
  p.traces = learn::Traces::Accumulating;
  return p;
}

double mean_field_score(const Map& map, const learn::QFunction& q, const learn::FeatureSet& features,
                        match::OpponentKind opponent, int matches, std::uint64_t seed, double match_s) {
  match::NavMeshNavigatorFactory navigators;
  return mean_score(map, q, features, opponent, matches, seed, match_s, navigators);
}

FieldTrainResult train_field(const Map& map, const FieldTrainConfig& config, learn::TrainProgress progress) {
  FieldTrainResult result;
  const int nf = config.features.size();
  result.q = config.approximator == learn::Approximator::Neural
                 ? learn::QFunction::neural(nf, config.weights, config.hidden, config.output_scale,
                                            Rng::derive(config.seed, 0x6e6e), learn::kFieldActionTypes)
                 : learn::QFunction(nf, config.weights, learn::kFieldActionTypes);
  Rng rng(config.seed);
  learn::EligibilityTraces traces(result.q, config.params);
  Learner learner(result.q, config, rng, traces);
  match::NavMeshNavigatorFactory navigators;
  learn::CurveBuckets curve(std::max(1, config.episodes / std::max(1, config.curve_points)));
  std::vector<Eigen::VectorXd> best = result.q.parameters();
  double best_score = -INFINITY;
  const auto consider_snapshot = [&](int episodes_done) {
    double sum = 0.0;
    for (match::OpponentKind o : config.opponents) {
      for (double d : config.durations) sum += mean_score(map, result.q, config.features, o, config.select_matches, config.seed, d, navigators);
    }
    const double score = sum / static_cast<double>(config.opponents.size() * config.durations.size());
    if (score >= best_score) {
      best_score = score;
      best = result.q.parameters();
      result.selected_episode = episodes_done;
      result.selected_pf = score;
    }
  };
  const learn::SarsaParams& p = config.params;
  for (int e = 0; e < config.episodes; ++e) {
    if (progress.cancel && progress.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      result.message = "cancelled after " + std::to_string(e) + " of " + std::to_string(config.episodes) + " episodes";
      break;
    }
    // Step 1. The episode's match: the next training opponent; the rival plays the policy as it is now.
    const std::vector<Eigen::VectorXd> episode_start = result.q.parameters();
    const learn::QFunction rival_policy = result.q;
    match::MatchConfig mc;
    mc.strategy = match::Strategy::External;
    mc.decider = &learner;
    mc.policy = {&rival_policy, config.features};
    const std::size_t n = config.opponents.size();
    mc.opponent = config.opponents[static_cast<std::size_t>(e) % n];
    mc.seed = rng.next();
    mc.duration_s = config.durations[(static_cast<std::size_t>(e) / n) % config.durations.size()];
    match::Match m(map, mc, std::ref(navigators));
    // Step 2. Play it; the learner updates at every decision and once more at the end.
    learner.begin(p.rho_decay > 0.0 ? p.rho / (1.0 + p.rho_decay * e) : p.rho, p.alpha / (1.0 + p.alpha_decay * e),
                  m.score(m.our_team()).total);
    m.run();
    const double score = m.score(m.our_team()).total;
    learner.end(score);
    if (!learner.finite() || !result.q.finite()) {
      result.q.parameters() = episode_start;
      result.diverged = true;
      result.message = "weights became non-finite at episode " + std::to_string(e + 1) + " of " +
                       std::to_string(config.episodes) + " (alpha " + std::to_string(p.alpha) + " is too high)";
      result.episodes_run = e + 1;
      break;
    }
    // Step 3. Learning curve, snapshots, progress.
    curve.add(score, result.curve);
    result.episodes_run = e + 1;
    if (config.select_every > 0 && (e + 1) % config.select_every == 0) consider_snapshot(e + 1);
    if (progress.callback && progress.every > 0 && (e + 1) % progress.every == 0) {
      progress.callback(progress.user, e + 1, config.episodes, result.curve.empty() ? 0.0 : result.curve.back());
    }
  }
  curve.flush(result.curve);
  result.decisions = learner.decisions();
  if (config.select_every > 0 && !result.diverged) {
    if (result.episodes_run % config.select_every != 0 || result.episodes_run == 0) consider_snapshot(result.episodes_run);
    result.q.parameters() = best;
  }
  return result;
}

learn::PolicyRecipe field_recipe(const FieldTrainConfig& config, const Map& file_map) {
  learn::PolicyRecipe r;
  r.features = config.features;
  r.params_name = config.params_name;
  r.params = config.params;
  r.seed = config.seed;
  r.select_every = config.select_every;
  r.maps.push_back({file_map.name, content_hash(serialize_map(file_map))});
  for (match::OpponentKind o : config.opponents) r.opponents.push_back(match::to_string(o));
  r.match_s = config.durations.empty() ? 0.0 : *std::max_element(config.durations.begin(), config.durations.end());
  return r;
}

}  // namespace eurosim::field
