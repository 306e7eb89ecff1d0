// The 2015 field's learning and solving, each beside a simple baseline measured in the same run:
// - training: SARSA(lambda) episodes on the match engine (one match each, learning at every decision) against
//   playing the same number of matches with the planner alone (the shipped policy, no learning);
// - solving: the exact field solver on a 30 s match against its first step alone (beam search), and the
//   anytime search on the full 90 s match within a node budget.
#include <benchmark/benchmark.h>

#include <functional>

#include "core/field/FieldModel.h"
#include "core/field/FieldSolver.h"
#include "core/field/FieldTrainer.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/MapFile.h"

namespace {

using namespace eurosim;

const Map& field() {
  static const Map m = *load_map_file(std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json").map;
  return m;
}

constexpr int kEpisodes = 200;

void BM_FieldTrainEpisodes(benchmark::State& state) {
  std::string error;
  field::FieldTrainConfig c;
  c.features = *learn::parse_feature_set("Field", error);
  c.params = field::field_params();
  c.episodes = kEpisodes;
  c.durations = {90.0, 30.0, 60.0};
  for (auto _ : state) {
    const field::FieldTrainResult r = field::train_field(field(), c);
    benchmark::DoNotOptimize(r.episodes_run);
  }
  state.counters["episodes_per_s"] = benchmark::Counter(kEpisodes * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FieldTrainEpisodes)->Unit(benchmark::kMillisecond);

void BM_BaselinePolicyMatches(benchmark::State& state) {  // the same number of matches, no learning
  static const learn::PolicyLoadResult policy = learn::load_policy_file(std::string(EUROSIM_ASSETS_DIR) + "/policies/default.json");
  if (!policy.ok()) {
    state.SkipWithError("assets/policies/default.json does not load");
    return;
  }
  for (auto _ : state) {
    match::NavMeshNavigatorFactory navigators;
    match::MatchConfig c;
    c.strategy = match::Strategy::Policy;
    c.policy = {&policy.policy->q, policy.policy->features};
    for (int e = 0; e < kEpisodes; ++e) {
      c.seed = static_cast<std::uint64_t>(e + 1);
      c.duration_s = (e % 3 == 0) ? 90.0 : (e % 3 == 1 ? 30.0 : 60.0);
      match::Match m(field(), c, std::ref(navigators));
      m.run();
      benchmark::DoNotOptimize(m.score(Team::Yellow).total);
    }
  }
  state.counters["episodes_per_s"] = benchmark::Counter(kEpisodes * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BaselinePolicyMatches)->Unit(benchmark::kMillisecond);

void BM_FieldSolveExact30s(benchmark::State& state) {
  for (auto _ : state) {
    field::FieldModel model(field(), 0, 30.0);
    const field::FieldSolution s = field::solve_field(model.domain(), model.domain().initial_state());
    benchmark::DoNotOptimize(s.points);
    state.counters["points"] = s.points;
    state.counters["optimal"] = s.optimal ? 1 : 0;
  }
}
BENCHMARK(BM_FieldSolveExact30s)->Unit(benchmark::kMillisecond);

void BM_BaselineBeamOnly30s(benchmark::State& state) {  // step 1 of the solver alone: no proof
  for (auto _ : state) {
    field::FieldModel model(field(), 0, 30.0);
    field::FieldSolveConfig c;
    c.max_nodes = 1;
    const field::FieldSolution s = field::solve_field(model.domain(), model.domain().initial_state(), c);
    benchmark::DoNotOptimize(s.points);
    state.counters["points"] = s.points;
  }
}
BENCHMARK(BM_BaselineBeamOnly30s)->Unit(benchmark::kMillisecond);

void BM_FieldSolveFullMatch100kNodes(benchmark::State& state) {
  for (auto _ : state) {
    field::FieldModel model(field(), 0, 90.0);
    field::FieldSolveConfig c;
    c.max_nodes = 100'000;
    const field::FieldSolution s = field::solve_field(model.domain(), model.domain().initial_state(), c);
    state.counters["points"] = s.points;
    state.counters["bound"] = s.bound;
  }
}
BENCHMARK(BM_FieldSolveFullMatch100kNodes)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
