// A full 90 s match headless on maps/eurobot2015.json, per opponent behaviour, planned by A* goal by goal
// (no policy) and by the shipped field policy. Baseline in the same run: the
// same number of controller ticks with the planner and navigation taken out (poses, sensors, collision
// check and record only), so the ratio is what deciding costs.
#include <benchmark/benchmark.h>

#include <functional>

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

/// Plays one match per iteration (seeds 1, 2, ...) with `c`, on one navigator factory.
void play_matches(benchmark::State& state, match::MatchConfig c) {
  match::NavMeshNavigatorFactory navigators;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    c.seed = ++seed;
    match::Match m(field(), c, std::ref(navigators));
    m.run();
    benchmark::DoNotOptimize(m.score(Team::Yellow).total);
  }
  state.counters["x_real_time"] = benchmark::Counter(90.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_FullMatch(benchmark::State& state, match::OpponentKind kind) {
  match::MatchConfig c;
  c.opponent = kind;
  play_matches(state, c);
}

void BM_FullMatchPolicy(benchmark::State& state, match::OpponentKind kind) {
  static const learn::PolicyLoadResult policy = learn::load_policy_file(std::string(EUROSIM_ASSETS_DIR) + "/policies/default.json");
  if (!policy.ok()) {
    state.SkipWithError("assets/policies/default.json does not load");
    return;
  }
  match::MatchConfig c;
  c.opponent = kind;
  c.strategy = match::Strategy::Policy;
  c.policy = {&policy.policy->q, policy.policy->features};
  play_matches(state, c);
}
BENCHMARK_CAPTURE(BM_FullMatchPolicy, static_opponent, match::OpponentKind::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullMatchPolicy, rival, match::OpponentKind::Rival)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_FullMatch, static_opponent, match::OpponentKind::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullMatch, random_walk, match::OpponentKind::RandomWalk)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullMatch, rival, match::OpponentKind::Rival)->Unit(benchmark::kMillisecond);

/// Baseline: a navigator that never finds a path, so the robot plans once, stands still and only ticks.
class NoPaths final : public match::Navigator {
 public:
  match::NavPath path(Vec2, Vec2) override { return {}; }
  Vec2 nearest_free(Vec2 p) override { return p; }
  void set_opponent(std::optional<Disc>) override {}
  std::vector<Disc> sync_elements(const BoardState&) override { return {}; }
};

void BM_BaselineTicksOnly(benchmark::State& state) {
  match::MatchConfig c;
  for (auto _ : state) {
    match::Match m(field(), c, [](const Map&, double, Team) { return std::make_unique<NoPaths>(); });
    m.run();
    benchmark::DoNotOptimize(m.record().size());
  }
}
BENCHMARK(BM_BaselineTicksOnly)->Unit(benchmark::kMillisecond);

}  // namespace
