// Learning beyond the thesis: the network (gradient check, attribution), neural SARSA (determinism, λ = 0
// equals a plain semi-gradient SARSA(0) bit for bit), neural policy files, the stabilisers (normalised
// step, clipped TD error, snapshot selection) and EuroSim's features (Stand, Rollout).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/core/LearnFixtures.h"
#include "tests/core/TestUtil.h"
#include "core/goap/FieldDomain.h"
#include "core/common/Random.h"
#include "core/goap/GridDomain.h"
#include "core/goap/GridPolicyRater.h"
#include "core/grid/GridSolver.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/PolicyFile.h"
#include "core/world/Scoring.h"

using namespace eurosim;
using namespace eurosim::learn;

namespace {

TrainMap generated(int seed, const char* preset = "medium") {
  const Map m = grid::generate_grid_map({*grid::find_preset(preset), static_cast<std::uint64_t>(seed), std::nullopt, false, 0});
  return {m.name, "", m.grid};
}

std::vector<double> random_vector(Rng& rng, int n, double lo, double hi) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& x : v) x = lo + (hi - lo) * rng.uniform();
  return v;
}

TrainConfig neural_config(const std::string& features, int episodes, std::uint64_t seed) {
  TrainConfig c = config(features, episodes, seed);
  c.approximator = Approximator::Neural;
  c.hidden = {8, 6};
  c.weights = WeightsMode::PerAction;
  c.params = *find_params_preset("stable-neural");
  return c;
}

}  // namespace

// ---- The network ---------------------------------------------------------------------------------------------

TEST(Mlp, GradientsMatchCentralFiniteDifferences) {
  Rng rng(11);
  for (const std::vector<int>& hidden : {std::vector<int>{5}, std::vector<int>{8, 6}, std::vector<int>{4, 3, 5}}) {
    const Mlp net(7, hidden);
    std::vector<double> theta(static_cast<std::size_t>(net.parameter_count()));
    net.initialise(theta.data(), 3);
    for (double& t : theta) t += 0.1 * (rng.uniform() - 0.5);  // non-zero biases too
    const std::vector<double> x = random_vector(rng, 7, 0.0, 1.0);
    std::vector<double> g_theta(theta.size()), g_x(x.size());
    const double y = net.gradient(theta.data(), x.data(), g_theta.data(), g_x.data());
    EXPECT_DOUBLE_EQ(y, net.value(theta.data(), x.data()));
    const double h = 1e-6;
    for (std::size_t i = 0; i < theta.size(); ++i) {
      std::vector<double> up = theta, down = theta;
      up[i] += h;
      down[i] -= h;
      const double numeric = (net.value(up.data(), x.data()) - net.value(down.data(), x.data())) / (2 * h);
      EXPECT_NEAR(g_theta[i], numeric, 1e-7 * std::max(1.0, std::abs(numeric))) << net.describe() << " parameter " << i;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<double> up = x, down = x;
      up[i] += h;
      down[i] -= h;
      const double numeric = (net.value(theta.data(), up.data()) - net.value(theta.data(), down.data())) / (2 * h);
      EXPECT_NEAR(g_x[i], numeric, 1e-7 * std::max(1.0, std::abs(numeric))) << net.describe() << " input " << i;
    }
  }
}

TEST(Mlp, LayoutAndHiddenLayerSpecs) {
  EXPECT_EQ(Mlp(3, {4}).parameter_count(), 4 * 3 + 4 + 4 + 1);
  EXPECT_EQ(Mlp(17, {32, 32}).parameter_count(), 32 * 17 + 32 + 32 * 32 + 32 + 32 + 1);
  std::vector<int> h;
  std::string error;
  ASSERT_TRUE(parse_hidden_layers("32x16", h, error));
  EXPECT_EQ(h, (std::vector<int>{32, 16}));
  ASSERT_TRUE(parse_hidden_layers("8,8,4", h, error));
  EXPECT_EQ(h, (std::vector<int>{8, 8, 4}));
  for (const char* bad : {"", "0x3", "abc", "32x", "1x2x3x4", "300", "4.5"}) {
    EXPECT_FALSE(parse_hidden_layers(bad, h, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  parse_hidden_layers("300", h, error);
  EXPECT_NE(error.find("from 1 to 256"), std::string::npos) << error;
}

TEST(QFunction, AttributionSumsToTheValueForBothApproximators) {
  Rng rng(5);
  QFunction linear(6, WeightsMode::PerAction);
  for (auto& w : linear.parameters()) {
    for (int i = 0; i < w.size(); ++i) w[i] = rng.uniform() - 0.5;
  }
  const QFunction neural = QFunction::neural(6, WeightsMode::PerAction, {7, 5}, 100.0, 9);
  for (const QFunction* q : std::vector<const QFunction*>{&linear, &neural}) {
    for (const auto kind : {grid::GridAction::Kind::PickBox, grid::GridAction::Kind::Deliver}) {
      const std::vector<double> f = random_vector(rng, 6, 0.0, 1.0);
      double w[6];
      const double bias = q->attribution({kind, 0}, f.data(), w);
      double sum = bias;
      for (int i = 0; i < 6; ++i) sum += w[i] * f[static_cast<std::size_t>(i)];
      EXPECT_NEAR(sum, q->value({kind, 0}, f.data()), 1e-9) << to_string(q->approximator());
    }
  }
  // Linear: the attribution weights are the weights themselves.
  double w[6];
  const std::vector<double> f(6, 0.5);
  EXPECT_EQ(linear.attribution({grid::GridAction::Kind::Deliver, 0}, f.data(), w), linear.parameters()[1][0]);
  EXPECT_EQ(w[3], linear.parameters()[1][4]);
}

TEST(QFunction, PlannerExplainsANeuralPolicyByGradientTimesInput) {
  const TrainMap m = generated(3);
  TrainConfig c = neural_config("ActionStates", 200, 4);
  const TrainResult r = train_sarsa({m}, c);
  const grid::GridEnv env(m.grid);
  const goap::GridDomain domain(env);
  const goap::GridPolicyRater rater(domain, r.q, c.features);
  const goap::WorldState s = domain.initial_state();
  std::vector<goap::PlanAction> actions;
  domain.candidates(s, actions);
  ASSERT_FALSE(actions.empty());
  for (const goap::PlanAction a : actions) {
    double bias = 0.0;
    std::vector<goap::ActionRater::Term> terms;
    rater.terms(s, a, bias, terms);
    ASSERT_EQ(static_cast<int>(terms.size()), c.features.size());
    double sum = bias;
    for (const auto& t : terms) {
      EXPECT_NEAR(t.contribution, t.weight * t.value, 1e-12);
      sum += t.contribution;
    }
    EXPECT_NEAR(sum, rater.q(s, a), 1e-9);
  }
}

// ---- Neural SARSA ----------------------------------------------------------------------------------------------

TEST(NeuralSarsa, SameSeedSameNetworkAndAGoldenHash) {
  const TrainMap m = generated(1);
  const TrainConfig c = neural_config("ActionStates", 400, 7);
  const TrainResult a = train_sarsa({m}, c);
  const TrainResult b = train_sarsa({m}, c);
  ASSERT_FALSE(a.diverged) << a.message;
  EXPECT_EQ(hash_weights(a.q), hash_weights(b.q));
  EXPECT_EQ(a.curve, b.curve);
  // Evaluation is deterministic too: the same greedy episode.
  const grid::GridEnv env(m.grid);
  std::vector<grid::GridAction> first, second;
  play_greedy(a.q, env, c.features, &first);
  play_greedy(b.q, env, c.features, &second);
  EXPECT_EQ(first, second);
  TrainConfig other = c;
  other.seed = 8;
  EXPECT_NE(hash_weights(train_sarsa({m}, other).q), hash_weights(a.q));
  // Pinned: any change of the network, its initialisation, neural SARSA or the features shows up here.
  EXPECT_EQ(hash_weights(a.q), 11797525656100710471ULL) << hash_weights(a.q);
}

namespace {

/// Semi-gradient SARSA(0) for the network written out plainly (Sutton and Barto 10.1): θ ← θ + α·δ·∇y with δ
/// in output-scale units. λ = 0 must reproduce it bit for bit.
QFunction reference_neural_sarsa0(const std::vector<TrainMap>& maps, const TrainConfig& c) {
  QFunction q = QFunction::neural(c.features.size(), c.weights, c.hidden, c.output_scale, Rng::derive(c.seed, 0x6e6e));
  std::vector<std::unique_ptr<grid::GridEnv>> envs;
  std::vector<std::unique_ptr<FeatureExtractor>> fxs;
  for (const TrainMap& m : maps) {
    envs.push_back(std::make_unique<grid::GridEnv>(m.grid, c.rewards));
    fxs.push_back(std::make_unique<FeatureExtractor>(*envs.back(), c.features));
  }
  Rng rng(c.seed);
  std::vector<double> f(static_cast<std::size_t>(c.features.size())), f_next(f.size());
  std::vector<double> g(static_cast<std::size_t>(q.parameter_count()));
  std::vector<grid::GridAction> legal;
  auto choose = [&](const FeatureExtractor& fx, const grid::GridState& s, std::vector<double>& out) {
    const grid::GridAction a = rng.uniform() < c.params.rho ? legal[rng.below(legal.size())] : greedy_action(q, fx, s, legal);
    fx.extract(s, a, out.data());
    return a;
  };
  for (int e = 0; e < c.episodes; ++e) {
    const std::size_t m = maps.size() == 1 ? 0 : rng.below(maps.size());
    grid::GridState s = envs[m]->initial_state();
    envs[m]->legal_actions(s, legal);
    grid::GridAction a = choose(*fxs[m], s, f);
    for (;;) {
      const double q_sa = q.gradient(a, f.data(), g.data()) * c.output_scale;
      const grid::StepResult r = envs[m]->step(s, a);
      double delta = r.reward - q_sa;
      grid::GridAction next{};
      if (!r.done) {
        envs[m]->legal_actions(s, legal);
        next = choose(*fxs[m], s, f_next);
        delta += c.params.gamma * q.value(next, f_next.data());
      }
      delta = std::clamp(delta / c.output_scale, -c.params.delta_clip, c.params.delta_clip);
      Eigen::VectorXd& theta = q.parameters()[static_cast<std::size_t>(q.head(a))];
      for (int i = 0; i < theta.size(); ++i) theta[i] += (c.params.alpha * delta) * g[static_cast<std::size_t>(i)];
      if (r.done) break;
      a = next;
      f.swap(f_next);
    }
  }
  return q;
}

}  // namespace

TEST(NeuralSarsa, LambdaZeroIsPlainSemiGradientSarsaZeroBitForBit) {
  const std::vector<TrainMap> maps = {generated(2), generated(3, "small")};
  for (const Traces t : {Traces::Replacing, Traces::Accumulating}) {
    TrainConfig c = neural_config("ActionStates+Stand", 150, 5);
    c.params.traces = t;
    c.params.lambda = 0.0;
    const TrainResult r = train_sarsa(maps, c);
    ASSERT_FALSE(r.diverged);
    EXPECT_EQ(hash_weights(r.q), hash_weights(reference_neural_sarsa0(maps, c))) << to_string(t);
  }
}

TEST(NeuralSarsa, TracesAreDeterministicAndChangeWhatIsLearnt) {
  const TrainMap m = generated(1);
  TrainConfig c = neural_config("ActionStates", 150, 3);
  c.params.lambda = 0.7;
  c.params.traces = Traces::Accumulating;
  const TrainResult a = train_sarsa({m}, c);
  EXPECT_EQ(hash_weights(a.q), hash_weights(train_sarsa({m}, c).q));
  TrainConfig zero = c;
  zero.params.lambda = 0.0;
  EXPECT_NE(hash_weights(a.q), hash_weights(train_sarsa({m}, zero).q));
}

// ---- Neural policy files -----------------------------------------------------------------------------------------

TEST(NeuralPolicyFile, RoundTripsBitForBitAndNamesBadFields) {
  const TrainMap m = generated(4);
  TrainConfig c = neural_config("ActionStates+Rollout", 60, 2);
  c.select_every = 20;
  const TrainResult r = train_sarsa({m}, c);
  Policy p;
  p.features = c.features;
  p.q = r.q;
  p.params = c.params;
  p.params_name = "stable-neural";
  p.program_version = "test";
  p.select_every = c.select_every;
  p.selected_episode = r.selected_episode;
  p.selected_pf = r.selected_pf;
  const std::string text = serialize_policy(p);
  const PolicyLoadResult back = parse_policy(text);
  ASSERT_TRUE(back.ok()) << back.problems.format("policy").front();
  EXPECT_EQ(back.policy->q.approximator(), Approximator::Neural);
  EXPECT_EQ(back.policy->q.network().hidden(), (std::vector<int>{8, 6}));
  EXPECT_EQ(hash_weights(back.policy->q), hash_weights(p.q));
  EXPECT_EQ(back.policy->params.delta_clip, 1.0);
  EXPECT_EQ(back.policy->selected_episode, r.selected_episode);
  EXPECT_EQ(serialize_policy(*back.policy), text);

  const auto error_of = [](const std::string& t) {
    const PolicyLoadResult bad = parse_policy(t);
    EXPECT_FALSE(bad.ok());
    return bad.problems.empty() ? std::string() : bad.problems.format("p.json").front();
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(error_of(replaced("\"tanh\"", "\"relu\"")).find("network.activation"), std::string::npos);
  EXPECT_NE(error_of(replaced("\"hidden\": [\n      8,", "\"hidden\": [\n      0,")).find("network.hidden[0]"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"hidden\": [\n      8,", "\"hidden\": [\n      9,")).find("network parameters"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"approximator\": \"neural\"", "\"approximator\": \"cnn\"")).find("approximator"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"approximator\": \"neural\"", "\"approximator\": \"linear\"")).find("network"),
            std::string::npos);
}

// ---- Stabilisers -------------------------------------------------------------------------------------------------

TEST(Stabilisers, NormalisedStepDividesByTheGradientsSquaredNorm) {
  TrainConfig c = config("PosBoard", 1, 1);
  c.params = {0.5, 0.6, 0.0, 0.0};
  c.params.normalised_step = true;
  c.weights = WeightsMode::PerAction;
  const TrainResult r = train_sarsa({corridor()}, c);
  // PickBox: F1 = [1 | 0, 3/4, 1/4, 0, 1/5, 0, 0, 4/6], δ1 = 8, ‖F1‖² = 1 + 9/16 + 1/16 + 1/25 + 16/36.
  const double norm2 = 1.0 + 9.0 / 16 + 1.0 / 16 + 1.0 / 25 + 16.0 / 36;
  EXPECT_DOUBLE_EQ(r.q.parameters()[0][0], 0.5 * 8.0 / norm2);
  EXPECT_DOUBLE_EQ(r.q.parameters()[0][2], 0.5 * 8.0 / norm2 * 0.75);
  // Deliver: F2 = [1 | 0, 1, 0, 0, 0, 0, 1, 2/6], δ2 = 29.
  EXPECT_DOUBLE_EQ(r.q.parameters()[1][0], 0.5 * 29.0 / (3.0 + 4.0 / 36));
}

TEST(Stabilisers, ClippedTdErrors) {
  TrainConfig c = config("PosBoard", 1, 1);
  c.params = {0.5, 0.6, 0.0, 0.0};
  c.params.delta_clip = 5.0;
  c.weights = WeightsMode::PerAction;
  const TrainResult r = train_sarsa({corridor()}, c);
  EXPECT_DOUBLE_EQ(r.q.parameters()[0][0], 0.5 * 5.0);  // δ1 = 8 clipped to 5
  EXPECT_DOUBLE_EQ(r.q.parameters()[1][0], 0.5 * 5.0);  // δ2 = 29 clipped to 5
}

TEST(Stabilisers, SnapshotSelectionKeepsTheBestGreedySnapshotWithoutChangingTheRun) {
  const TrainMap m = generated(6);
  const TrainMap other = generated(7);
  TrainConfig c = config("ActionStates", 1200, 9);
  c.weights = WeightsMode::PerAction;
  c.params = *find_params_preset("tuned");
  const TrainResult last = train_sarsa({m}, c);
  for (const bool own_maps : {true, false}) {
    TrainConfig s = c;
    s.select_every = 100;
    if (!own_maps) s.select_maps = {other};
    const TrainResult sel = train_sarsa({m}, s);
    EXPECT_EQ(sel.curve, last.curve);  // selection plays greedily: it draws nothing from the generator
    EXPECT_EQ(sel.selected_episode % 100, 0);
    EXPECT_GT(sel.selected_episode, 0);
    const TrainMap& judge = own_maps ? m : other;
    const grid::GridEnv env(judge.grid);
    const double pf = performance(play_greedy(sel.q, env, c.features).outcome);
    EXPECT_EQ(pf, sel.selected_pf);
    // The last weights are one of the snapshots considered, so the kept one is at least as good there.
    EXPECT_GE(pf, performance(play_greedy(last.q, env, c.features).outcome));
  }
}

// ---- EuroSim's features ---------------------------------------------------------------------------------------------

TEST(StableFeatures, StandDistanceAndRolloutOnTheCorridor) {
  const TrainMap m = corridor();
  const grid::GridEnv env(m.grid);
  std::string error;
  const FeatureExtractor fx(env, *parse_feature_set("NoPosition+Stand+Rollout", error));
  ASSERT_EQ(fx.size(), 9);
  double f[kMaxFeatures];
  grid::GridState s = env.initial_state();
  fx.extract(s, {grid::GridAction::Kind::PickBox, 0}, f);
  EXPECT_DOUBLE_EQ(f[7], 1.0 / 6.0);  // box (3,0) to the stand (4,0), D = 5 + 1
  // Pick (10 - 0.5·4) then the greedy completion delivers (30 - 0.5·2): 37 of the map's bound 30 + 10 - 0.5·2.
  EXPECT_DOUBLE_EQ(f[8], 37.0 / 39.0);
  env.step(s, {grid::GridAction::Kind::PickBox, 0});
  fx.extract(s, {grid::GridAction::Kind::Deliver, 0}, f);
  EXPECT_DOUBLE_EQ(f[7], 1.0);  // no other open stand
  EXPECT_DOUBLE_EQ(f[8], 29.0 / 39.0);
}

TEST(StableFeatures, GreedyOverTheRolloutFeatureNeverLosesToTheGreedyBaseline) {
  // The rollout policy of a sequentially consistent base policy is at least as good as the base (Bertsekas):
  // greedy over Q = Rollout alone must match or beat the nearest-first baseline on every map.
  std::string error;
  const FeatureSet set = *parse_feature_set("NoPosition+Rollout", error);
  QFunction q(set.size(), WeightsMode::Single);
  q.parameters()[0][set.size()] = 1.0;
  for (int seed = 1; seed <= 6; ++seed) {
    for (const char* preset : {"small", "medium"}) {
      const TrainMap m = generated(seed, preset);
      const grid::GridEnv env(m.grid);
      const double rollout = performance(play_greedy(q, env, set).outcome);
      const double greedy = grid::solve_greedy(env, grid::Objective::Performance).score;
      EXPECT_GE(rollout, greedy) << preset << " seed " << seed;
    }
  }
}
