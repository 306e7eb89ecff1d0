// SARSA(0): one episode checked against hand-computed δ and weights; determinism of training. SARSA(λ):
// λ = 0 against a plain SARSA(0) bit for bit, one episode with traces by hand.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "core/grid/MapGenerator.h"
#include "core/grid/GridSolver.h"
#include "core/common/Random.h"
#include "core/learn/SarsaTrainer.h"
#include "tests/core/LearnFixtures.h"

using namespace eurosim;
using namespace eurosim::learn;


TEST(Sarsa, OneEpisodeMatchesTheHandComputedUpdates) {
  TrainConfig c = config("PosBoard", 1, 1);
  c.params = {0.5, 0.6, 0.0, 0.0};
  const TrainResult r = train_sarsa({corridor()}, c);
  ASSERT_FALSE(r.diverged);
  // Features: PosNorth, PosWest, PosEast, PosSouth, BoxesCarrying, AvailableBoxes, TowersBuilt, TimeActionComplete.
  // Board features describe the afterstate.
  // Step 1, PickBox to (3,0): F1 = [1 | 0, 3/4, 1/4, 0, 1/5, 0, 0, 4/6], r1 = 10 - 0.5·4 = 8, Q = 0, Q(s',a') = 0:
  //   δ1 = 8, w = 0.5 · 8 · F1 = [4 | 0, 3, 1, 0, 0.8, 0, 0, 8/3].
  // Step 2, Deliver to (4,0): F2 = [1 | 0, 1, 0, 0, 0, 0, 1, 2/6], r2 = 30 - 0.5·2 = 29, terminal:
  //   Q = w·F2 = 4 + 3 + (8/3)(1/3) = 7 + 8/9, δ2 = 29 - Q, w += 0.5 · δ2 · F2.
  const double d2 = 29.0 - (7.0 + 8.0 / 9.0);
  const Eigen::VectorXd& w = r.q.parameters()[0];
  ASSERT_EQ(w.size(), 9);
  EXPECT_DOUBLE_EQ(w[0], 4.0 + 0.5 * d2);
  EXPECT_DOUBLE_EQ(w[1], 0.0);
  EXPECT_DOUBLE_EQ(w[2], 3.0 + 0.5 * d2);
  EXPECT_DOUBLE_EQ(w[3], 1.0);
  EXPECT_DOUBLE_EQ(w[4], 0.0);
  EXPECT_DOUBLE_EQ(w[5], 0.8);
  EXPECT_DOUBLE_EQ(w[6], 0.0);
  EXPECT_DOUBLE_EQ(w[7], 0.5 * d2);
  EXPECT_NEAR(w[8], 8.0 / 3.0 + 0.5 * d2 / 3.0, 1e-12);
  EXPECT_EQ(r.decisions, 2u);
}

TEST(Sarsa, PerActionWeightsUpdateOnlyTheActingType) {
  TrainConfig c = config("PosBoard", 1, 1);
  c.params = {0.5, 0.6, 0.0, 0.0};
  c.weights = WeightsMode::PerAction;
  const TrainResult r = train_sarsa({corridor()}, c);
  ASSERT_EQ(r.q.parameters().size(), 2u);
  EXPECT_DOUBLE_EQ(r.q.parameters()[0][0], 4.0);          // PickBox: δ1 = 8 only
  EXPECT_DOUBLE_EQ(r.q.parameters()[1][0], 0.5 * 29.0);   // Deliver: Q was 0, δ2 = 29
}

TEST(Sarsa, DivergenceStopsTheRunWithAMessage) {
  TrainConfig c = config("ActionStates", 2000, 1);
  c.params = {50.0, 1.0, 0.2, 0.0};
  const Map m = grid::generate_grid_map({*grid::find_preset("medium"), 1, std::nullopt, false, 0});
  const TrainResult r = train_sarsa({{"m", "", m.grid}}, c);
  EXPECT_TRUE(r.diverged);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos) << r.message;
  EXPECT_LT(r.episodes_run, 2000);
}

TEST(Sarsa, SameSeedSameWeightsAndAGoldenHash) {
  const Map m = grid::generate_grid_map({*grid::find_preset("medium"), 1, std::nullopt, false, 0});
  const TrainConfig c = config("ActionStates", 3000, 7);
  const TrainResult a = train_sarsa({{"m", "", m.grid}}, c);
  const TrainResult b = train_sarsa({{"m", "", m.grid}}, c);
  EXPECT_EQ(hash_weights(a.q), hash_weights(b.q));
  EXPECT_EQ(a.curve, b.curve);
  TrainConfig other = c;
  other.seed = 8;
  EXPECT_NE(hash_weights(train_sarsa({{"m", "", m.grid}}, other).q), hash_weights(a.q));
  // Pinned: any change of the environment, features, SARSA or the generator shows up here.
  EXPECT_EQ(hash_weights(a.q), 15820414767744180085ULL) << hash_weights(a.q);
}

TEST(Sarsa, TrainedPolicyBeatsRandomOnAMediumMap) {
  const Map m = grid::generate_grid_map({*grid::find_preset("medium"), 2, std::nullopt, false, 0});
  TrainConfig c = config("ActionStates", 20000, 1);
  c.params = *find_params_preset("tuned");
  c.weights = WeightsMode::PerAction;
  const TrainResult r = train_sarsa({{"m", "", m.grid}}, c);
  const grid::GridEnv env(m.grid);
  const double learned = performance(play_greedy(r.q, env, config("ActionStates", 1, 1).features).outcome);
  const double random = performance(grid::solve_random(env, grid::Objective::Performance, 3).outcome);
  EXPECT_GT(learned, random);
}

// ---- SARSA(λ) -------------------------------------------------------------------------------------------------

namespace {

/// SARSA(0) written out plainly, as train_sarsa did before eligibility traces: the reference that λ = 0 must
/// reproduce bit for bit (same generator draws, same floating-point operations).
QFunction reference_sarsa0(const std::vector<TrainMap>& maps, const TrainConfig& c) {
  QFunction q(c.features.size(), c.weights);
  std::vector<std::unique_ptr<grid::GridEnv>> envs;
  std::vector<std::unique_ptr<FeatureExtractor>> fxs;
  for (const TrainMap& m : maps) {
    envs.push_back(std::make_unique<grid::GridEnv>(m.grid, c.rewards));
    fxs.push_back(std::make_unique<FeatureExtractor>(*envs.back(), c.features));
  }
  Rng rng(c.seed);
  std::vector<double> f(static_cast<std::size_t>(c.features.size())), f_next(f.size());
  std::vector<grid::GridAction> legal;
  auto choose = [&](const FeatureExtractor& fx, const grid::GridState& s, std::vector<double>& out) {
    const grid::GridAction a = rng.uniform() < c.params.rho ? legal[rng.below(legal.size())] : greedy_action(q, fx, s, legal);
    fx.extract(s, a, out.data());
    return a;
  };
  for (int e = 0; e < c.episodes; ++e) {
    const std::size_t m = maps.size() == 1 ? 0 : rng.below(maps.size());
    const double alpha = c.params.alpha / (1.0 + c.params.alpha_decay * e);
    grid::GridState s = envs[m]->initial_state();
    envs[m]->legal_actions(s, legal);
    grid::GridAction a = choose(*fxs[m], s, f);
    for (;;) {
      const double q_sa = q.value(a, f.data());
      const grid::StepResult r = envs[m]->step(s, a);
      double delta = r.reward - q_sa;
      grid::GridAction next{};
      if (!r.done) {
        envs[m]->legal_actions(s, legal);
        next = choose(*fxs[m], s, f_next);
        delta += c.params.gamma * q.value(next, f_next.data());
      }
      Eigen::VectorXd& w = q.parameters()[static_cast<std::size_t>(q.head(a))];  // LinearQ::update
      w[0] += alpha * delta;
      w.tail(c.features.size()) += alpha * delta * Eigen::Map<const Eigen::VectorXd>(f.data(), c.features.size());
      if (r.done) break;
      a = next;
      f.swap(f_next);
    }
  }
  return q;
}

}  // namespace

TEST(SarsaLambda, LambdaZeroIsSarsaZeroBitForBit) {
  const Map m1 = grid::generate_grid_map({*grid::find_preset("medium"), 1, 120, true, 0});
  const Map m2 = grid::generate_grid_map({*grid::find_preset("small"), 2, std::nullopt, false, 0});
  const std::vector<TrainMap> maps = {{"m1", "", m1.grid}, {"m2", "", m2.grid}};
  for (const WeightsMode w : {WeightsMode::Single, WeightsMode::PerAction}) {
    for (const Traces t : {Traces::Replacing, Traces::Accumulating}) {
      TrainConfig c = config("ActionStates+StaticThreat+Time", 800, 5);
      c.weights = w;
      c.params = {0.05, 0.9, 0.1, 0.001, 0.0, t};
      const TrainResult r = train_sarsa(maps, c);
      ASSERT_FALSE(r.diverged);
      EXPECT_EQ(hash_weights(r.q), hash_weights(reference_sarsa0(maps, c))) << to_string(w) << " " << to_string(t);
    }
  }
}

TEST(SarsaLambda, OneEpisodeWithTracesMatchesTheHandComputedUpdates) {
  // The corridor episode of OneEpisodeMatchesTheHandComputedUpdates with λ = 0.5 (γλ = 0.3): step 1 is the same
  // (e1 = F1, w = 4·F1); at step 2 the trace still holds 0.3·F1, so the second update also moves F1's weights.
  const double d2 = 29.0 - (7.0 + 8.0 / 9.0);
  const double s2 = 0.5 * d2;  // α δ2
  TrainConfig c = config("PosBoard", 1, 1);
  c.params = {0.5, 0.6, 0.0, 0.0, 0.5, Traces::Accumulating};
  const Eigen::VectorXd acc = train_sarsa({corridor()}, c).q.parameters()[0];
  // F1 = [1 | 0, 3/4, 1/4, 0, 1/5, 0, 0, 4/6], F2 = [1 | 0, 1, 0, 0, 0, 0, 1, 2/6]; e2 = 0.3·F1 + F2.
  EXPECT_DOUBLE_EQ(acc[0], 4.0 + s2 * 1.3);
  EXPECT_DOUBLE_EQ(acc[2], 3.0 + s2 * (0.3 * 0.75 + 1.0));
  EXPECT_DOUBLE_EQ(acc[3], 1.0 + s2 * 0.3 * 0.25);
  EXPECT_DOUBLE_EQ(acc[5], 0.8 + s2 * 0.3 * 0.2);
  EXPECT_DOUBLE_EQ(acc[7], s2);
  EXPECT_NEAR(acc[8], 8.0 / 3.0 + s2 * (0.3 * 4.0 / 6.0 + 2.0 / 6.0), 1e-12);
  // Replacing: where F2 ≠ 0 the trace is F2 itself, elsewhere 0.3·F1.
  c.params.traces = Traces::Replacing;
  const Eigen::VectorXd rep = train_sarsa({corridor()}, c).q.parameters()[0];
  EXPECT_DOUBLE_EQ(rep[0], 4.0 + s2);
  EXPECT_DOUBLE_EQ(rep[2], 3.0 + s2);
  EXPECT_DOUBLE_EQ(rep[3], 1.0 + s2 * 0.3 * 0.25);
  EXPECT_DOUBLE_EQ(rep[5], 0.8 + s2 * 0.3 * 0.2);
  EXPECT_NEAR(rep[8], 8.0 / 3.0 + s2 / 3.0, 1e-12);
}

TEST(SarsaLambda, TracesAreDeterministicAndChangeWhatIsLearnt) {
  const Map m = grid::generate_grid_map({*grid::find_preset("medium"), 1, std::nullopt, false, 0});
  TrainConfig c = config("ActionStates", 1500, 3);
  c.weights = WeightsMode::PerAction;
  c.params = {0.02, 0.99, 0.1, 0.0, 0.7, Traces::Replacing};
  const TrainResult a = train_sarsa({{"m", "", m.grid}}, c);
  EXPECT_EQ(hash_weights(a.q), hash_weights(train_sarsa({{"m", "", m.grid}}, c).q));
  TrainConfig zero = c;
  zero.params.lambda = 0.0;
  EXPECT_NE(hash_weights(a.q), hash_weights(train_sarsa({{"m", "", m.grid}}, zero).q));
}
