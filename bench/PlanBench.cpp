// Replanning latency: 1,000 random mid-game states of large_1 and of maps/eurobot2015.json, planned with the
// policy heuristic (to the end) and with A* (next tower, 2k-node budget), beside a plain breadth-first
// planner (next tower, same budget) on the same states. Reported as p50/p99 in microseconds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <deque>

#include "core/common/Random.h"
#include "core/field/FieldModel.h"
#include "core/field/FieldTrainer.h"
#include "core/goap/FieldDomain.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/goap/GridDomain.h"
#include "core/goap/GridPolicyRater.h"
#include "core/goap/Planner.h"
#include "core/learn/SarsaTrainer.h"
#include "core/match/Match.h"
#include "core/world/MapFile.h"

namespace {

using namespace eurosim;

struct Fixture {
  GridSpec grid;
  grid::GridEnv env;
  goap::GridDomain domain;
  learn::FeatureSet features;
  learn::TrainResult trained;
  std::vector<goap::WorldState> states;

  explicit Fixture(const std::string& map)
      : grid(load(map)), env(grid), domain(env) {
    std::string error;
    features = *learn::parse_feature_set("ActionStates", error);
    learn::TrainConfig c;
    c.features = features;
    c.weights = learn::WeightsMode::PerAction;
    c.params = *learn::find_params_preset("tuned");
    c.episodes = 2000;
    trained = learn::train_sarsa({{map, "", grid}}, c);
    Rng rng(1);
    std::vector<goap::PlanAction> cand;
    while (states.size() < 1000) {
      goap::WorldState s = domain.initial_state();
      const int k = static_cast<int>(rng.below(40));
      for (int i = 0; i < k && !domain.terminal(s); ++i) {
        domain.candidates(s, cand);
        domain.apply(s, cand[rng.below(cand.size())]);
      }
      if (!domain.terminal(s)) states.push_back(s);
    }
  }
  static GridSpec load(const std::string& name) {
    MapLoadResult r = load_map_file(std::string(EUROSIM_MAPS_DIR) + "/thesis/" + name + ".json");
    if (!r.ok()) std::abort();
    return r.map->grid;
  }
};

Fixture& large() {
  static Fixture f("large_1");
  return f;
}

/// Plain breadth-first search to the goal with a node budget: the baseline planner.
std::size_t bfs_plan(const goap::Domain& d, const goap::WorldState& start, const goap::Goal& goal, std::size_t budget) {
  std::deque<std::pair<goap::WorldState, std::size_t>> queue{{start, 0}};
  std::vector<goap::PlanAction> cand;
  std::size_t expanded = 0;
  while (!queue.empty() && expanded < budget) {
    auto [s, depth] = std::move(queue.front());
    queue.pop_front();
    ++expanded;
    d.candidates(s, cand);
    for (goap::PlanAction a : cand) {
      goap::WorldState child = s;
      d.apply(child, a);
      if (goal.satisfied(d, start, child)) return depth + 1;
      queue.emplace_back(std::move(child), depth + 1);
    }
  }
  return 0;
}

/// CPU time of the calling thread: a plan's own cost, without the time the thread waited for a core (on a
/// shared machine the wall clock's tail is the scheduler's, not the planner's). [Units: us]
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}

/// Plans once from each of the fixture's states and reports the latency percentiles (thread CPU time).
template <typename Fx, typename F>
void measure(benchmark::State& state, Fx& f, F&& plan_one, std::size_t count = 1000) {
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (std::size_t i = 0; i < std::min(count, f.states.size()); ++i) {
      const goap::WorldState& s = f.states[i];
      const double t0 = thread_cpu_us();
      plan_one(f, s);
      us.push_back(thread_cpu_us() - t0);
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
}

template <typename F>
void latency(benchmark::State& state, F&& plan_one) {
  measure(state, large(), plan_one);
}

void BM_ReplanPolicyWholeEpisode_large_1(benchmark::State& state) {
  latency(state, [](Fixture& f, const goap::WorldState& s) {
    const goap::GridPolicyRater rater(f.domain, f.trained.q, f.features);
    goap::PlanRequest req;
    req.heuristic = goap::HeuristicKind::Policy;
    req.rater = &rater;
    benchmark::DoNotOptimize(goap::plan(f.domain, s, req).steps.size());
  });
}
BENCHMARK(BM_ReplanPolicyWholeEpisode_large_1)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ReplanAStarNextTower_large_1(benchmark::State& state) {
  latency(state, [](Fixture& f, const goap::WorldState& s) {
    goap::PlanRequest req;
    req.goal.kind = goap::Goal::Kind::BuildTower;
    req.budget.max_expanded = 2000;
    benchmark::DoNotOptimize(goap::plan(f.domain, s, req).steps.size());
  });
}
BENCHMARK(BM_ReplanAStarNextTower_large_1)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_BaselineBfsNextTower_large_1(benchmark::State& state) {
  latency(state, [](Fixture& f, const goap::WorldState& s) {
    goap::Goal goal;
    goal.kind = goap::Goal::Kind::BuildTower;
    benchmark::DoNotOptimize(bfs_plan(f.domain, s, goal, 2000));
  });
}
BENCHMARK(BM_BaselineBfsNextTower_large_1)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_BaselineBfsWholeEpisode_large_1(benchmark::State& state) {
  latency(state, [](Fixture& f, const goap::WorldState& s) {
    goap::Goal goal;  // EndOfMatch: breadth first never gets there within the budget
    benchmark::DoNotOptimize(bfs_plan(f.domain, s, goal, 500));
  });
}
BENCHMARK(BM_BaselineBfsWholeEpisode_large_1)->Iterations(1)->Unit(benchmark::kMillisecond);

/// The same measurements on the real field, as the match plans: the field model (NavMesh legs, cached once
/// met) and a policy trained on the field (300 matches against a static opponent).
struct FieldFixture {
  Map map;
  field::FieldModel model;
  const goap::FieldDomain& domain;
  learn::FeatureSet features;
  field::FieldTrainResult trained;
  std::vector<goap::WorldState> states;

  FieldFixture() : map(load()), model(map), domain(model.domain()) {
    std::string error;
    features = *learn::parse_feature_set("Field+Opponent", error);
    field::FieldTrainConfig c;
    c.features = features;
    c.params = field::field_params();
    c.episodes = 300;
    trained = field::train_field(map, c);
    Rng rng(2);
    std::vector<goap::PlanAction> cand;
    while (states.size() < 1000) {
      goap::WorldState s = domain.initial_state();
      const int k = static_cast<int>(rng.below(15));
      for (int i = 0; i < k && !domain.terminal(s); ++i) {
        domain.candidates(s, cand);
        domain.apply(s, cand[rng.below(cand.size())]);
      }
      if (!domain.terminal(s)) states.push_back(s);
    }
    // The legs the plans need are cached in the match as well: plan once from every state before timing.
    const goap::FieldPolicyRater rater(domain, trained.q, features);
    goap::PlanRequest req;
    req.heuristic = goap::HeuristicKind::Policy;
    req.rater = &rater;
    for (const goap::WorldState& s : states) goap::plan(domain, s, req);
  }
  static Map load() {
    MapLoadResult r = load_map_file(std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json");
    if (!r.ok()) std::abort();
    return *r.map;
  }
};

FieldFixture& eurobot() {
  static FieldFixture f;
  return f;
}

template <typename F>
void field_latency(benchmark::State& state, F&& plan_one, std::size_t count = 1000) {
  measure(state, eurobot(), plan_one, count);
}

void BM_ReplanPolicyWholeMatch_eurobot2015(benchmark::State& state) {
  field_latency(state, [](FieldFixture& f, const goap::WorldState& s) {
    const goap::FieldPolicyRater rater(f.domain, f.trained.q, f.features);
    goap::PlanRequest req;
    req.heuristic = goap::HeuristicKind::Policy;
    req.rater = &rater;
    benchmark::DoNotOptimize(goap::plan(f.domain, s, req).steps.size());
  });
}
BENCHMARK(BM_ReplanPolicyWholeMatch_eurobot2015)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ReplanPolicyLookahead2_eurobot2015(benchmark::State& state) {  // what the match plans with
  field_latency(state, [](FieldFixture& f, const goap::WorldState& s) {
    const goap::FieldPolicyRater rater(f.domain, f.trained.q, f.features);
    goap::PlanRequest req;
    req.heuristic = goap::HeuristicKind::Policy;
    req.rater = &rater;
    req.lookahead = match::MatchConfig{}.policy_lookahead;
    benchmark::DoNotOptimize(goap::plan(f.domain, s, req).steps.size());
  });
}
BENCHMARK(BM_ReplanPolicyLookahead2_eurobot2015)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ReplanAStarNextTower_eurobot2015(benchmark::State& state) {
  field_latency(state, [](FieldFixture& f, const goap::WorldState& s) {
    goap::PlanRequest req;
    req.goal.kind = goap::Goal::Kind::BuildTower;
    req.budget.max_expanded = 2000;
    benchmark::DoNotOptimize(goap::plan(f.domain, s, req).steps.size());
  });
}
BENCHMARK(BM_ReplanAStarNextTower_eurobot2015)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_BaselineBfsNextTower_eurobot2015(benchmark::State& state) {
  field_latency(state, [](FieldFixture& f, const goap::WorldState& s) {
    goap::Goal goal;
    goal.kind = goap::Goal::Kind::BuildTower;
    benchmark::DoNotOptimize(bfs_plan(f.domain, s, goal, 2000));
  });
}
BENCHMARK(BM_BaselineBfsNextTower_eurobot2015)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_BaselineBfsWholeMatch_eurobot2015(benchmark::State& state) {
  field_latency(state, [](FieldFixture& f, const goap::WorldState& s) {
    goap::Goal goal;  // EndOfMatch, 500-node budget; the first 100 states only (a whole second per plan)
    benchmark::DoNotOptimize(bfs_plan(f.domain, s, goal, 500));
  }, 100);
}
BENCHMARK(BM_BaselineBfsWholeMatch_eurobot2015)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
