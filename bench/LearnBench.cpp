// Training and solving benchmarks on the thesis maps. Baseline: episodes of the random policy in the same
// environment (no features, no learning), so "training episodes/s ÷ random episodes/s" is what learning costs.
#include <benchmark/benchmark.h>

#include "core/grid/GridSolver.h"
#include "core/learn/Recipes.h"
#include "core/learn/SarsaTrainer.h"
#include "core/world/MapFile.h"

namespace {

eurosim::GridSpec thesis_map(const std::string& name) {
  eurosim::MapLoadResult r = eurosim::load_map_file(std::string(EUROSIM_MAPS_DIR) + "/thesis/" + name + ".json");
  if (!r.ok()) std::abort();
  return r.map->grid;
}

void BM_BaselineRandomEpisodes(benchmark::State& state, const std::string& map) {
  const eurosim::GridSpec g = thesis_map(map);
  const eurosim::grid::GridEnv env(g);
  std::uint64_t seed = 0;
  std::uint64_t decisions = 0;
  for (auto _ : state) {
    const auto s = eurosim::grid::solve_random(env, eurosim::grid::Objective::Performance, ++seed);
    decisions += s.actions.size();
    benchmark::DoNotOptimize(s.score);
  }
  state.counters["episodes/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["decisions/s"] = benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate);
}

void BM_TrainSarsa(benchmark::State& state, const std::string& map, const std::string& params, eurosim::learn::WeightsMode mode,
                   const std::string& features = "ActionStates",
                   eurosim::learn::Approximator approximator = eurosim::learn::Approximator::Linear, int episodes = 1000) {
  const eurosim::GridSpec g = thesis_map(map);
  std::string error;
  eurosim::learn::TrainConfig c;
  c.features = *eurosim::learn::parse_feature_set(features, error);
  c.params = *eurosim::learn::find_params_preset(params);
  c.weights = mode;
  c.approximator = approximator;
  c.episodes = episodes;
  std::uint64_t decisions = 0;
  for (auto _ : state) {
    c.seed++;
    const auto r = eurosim::learn::train_sarsa({{map, "", g}}, c);
    decisions += r.decisions;
    benchmark::DoNotOptimize(r.q.parameters()[0][0]);
  }
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(episodes) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["decisions/s"] = benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate);
}

/// A whole recipe as `eurosim train --params NAME` trains it (snapshot selection included), for `episodes`.
void BM_TrainRecipe(benchmark::State& state, const std::string& map, const std::string& recipe, int episodes) {
  const eurosim::GridSpec g = thesis_map(map);
  eurosim::learn::TrainConfig c = eurosim::learn::recipe_config(*eurosim::learn::find_recipe(recipe));
  c.episodes = episodes;
  for (auto _ : state) {
    c.seed++;
    benchmark::DoNotOptimize(eurosim::learn::train_sarsa({{map, "", g}}, c).q.parameters()[0][0]);
  }
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(episodes) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SolveSearch(benchmark::State& state, const std::string& map) {
  const eurosim::grid::GridEnv env(thesis_map(map));
  double score = 0.0;
  for (auto _ : state) {
    const eurosim::grid::Solution s = eurosim::grid::solve_search(env, eurosim::grid::Objective::Performance);
    benchmark::DoNotOptimize(s.score);  // a const operand: GCC's "+m,r" on a non-const double can lose the store
    score = s.score;
  }
  state.counters["Pf"] = score;
}

void BM_SolveExact(benchmark::State& state, const std::string& map) {
  const eurosim::grid::GridEnv env(thesis_map(map));
  for (auto _ : state) benchmark::DoNotOptimize(eurosim::grid::solve_exact(env, eurosim::grid::Objective::Performance).score);
}

void BM_SolveGreedyBaseline(benchmark::State& state, const std::string& map) {
  const eurosim::grid::GridEnv env(thesis_map(map));
  for (auto _ : state) benchmark::DoNotOptimize(eurosim::grid::solve_greedy(env, eurosim::grid::Objective::Performance).score);
}

using eurosim::learn::WeightsMode;
BENCHMARK_CAPTURE(BM_BaselineRandomEpisodes, small_1, std::string("small_1"));
BENCHMARK_CAPTURE(BM_TrainSarsa, small_1, std::string("small_1"), std::string("normal"), WeightsMode::Single)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineRandomEpisodes, medium_1, std::string("medium_1"));
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1, std::string("medium_1"), std::string("normal"), WeightsMode::Single)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1_tuned_per_action, std::string("medium_1"), std::string("tuned"), WeightsMode::PerAction)->Unit(benchmark::kMillisecond);
// Issue 9's learners on medium_1: the stable linear and neural recipes (Rollout feature), same 1000 episodes.
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1_stable_linear, std::string("medium_1"), std::string("stable"), WeightsMode::PerAction,
                  std::string("ActionStates+Rollout"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1_neural_no_rollout, std::string("medium_1"), std::string("stable-neural"), WeightsMode::PerAction,
                  std::string("ActionStates"), eurosim::learn::Approximator::Neural)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1_stable_neural, std::string("medium_1"), std::string("stable-neural"), WeightsMode::PerAction,
                  std::string("ActionStates+Rollout"), eurosim::learn::Approximator::Neural)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineRandomEpisodes, large_1, std::string("large_1"));
BENCHMARK_CAPTURE(BM_TrainSarsa, large_1, std::string("large_1"), std::string("normal"), WeightsMode::Single)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SolveGreedyBaseline, medium_1, std::string("medium_1"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveExact, medium_1, std::string("medium_1"))->Unit(benchmark::kMillisecond);
// Issue 17's targets, at their real episode counts (one core; compare with the random-episode baselines):
// the thesis preset for 30,000 episodes on medium_1 and large_1, the stable recipe for 3,000 on large_1.
BENCHMARK_CAPTURE(BM_TrainSarsa, medium_1_thesis_30k, std::string("medium_1"), std::string("normal"), WeightsMode::Single,
                  std::string("ActionStates"), eurosim::learn::Approximator::Linear, 30000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainSarsa, large_1_thesis_30k, std::string("large_1"), std::string("normal"), WeightsMode::Single,
                  std::string("ActionStates"), eurosim::learn::Approximator::Linear, 30000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainRecipe, large_1_stable_3k, std::string("large_1"), std::string("stable"), 3000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SolveSearch, large_1, std::string("large_1"))->Unit(benchmark::kMillisecond);

}  // namespace
