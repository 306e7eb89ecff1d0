// The exact solver against brute-force enumeration, and its action sequence replayed in the environment.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "tests/core/LearnFixtures.h"
#include "core/common/Random.h"
#include "core/grid/GreedyCompletion.h"
#include "core/grid/GridSolver.h"
#include "core/grid/MapGenerator.h"
#include "core/world/MapFile.h"
#include "core/world/MapValidation.h"

using namespace eurosim;
using namespace eurosim::grid;

namespace {

/// Best objective over every legal action sequence (depth-first over copies of the state).
double brute_force(const GridEnv& env, const GridState& s, Objective obj) {
  if (env.is_terminal(s)) return objective_value(s.outcome, obj);
  std::vector<GridAction> legal;
  env.legal_actions(s, legal);
  double best = -std::numeric_limits<double>::infinity();
  for (GridAction a : legal) {
    GridState next = s;
    env.step(next, a);
    best = std::max(best, brute_force(env, next, obj));
  }
  return best;
}

/// A random small map with every variant mixed in: time limits, opponents, carried boxes, walls.
GridSpec random_small_map(Rng& rng) {
  GenerateOptions o;
  o.preset = {"test", 4 + static_cast<int>(rng.below(5)), 3 + static_cast<int>(rng.below(4)),
              1 + static_cast<int>(rng.below(7)), 1 + static_cast<int>(rng.below(2))};
  o.seed = rng.next();
  o.opponent = rng.below(3) == 0;
  o.blocked_cells = static_cast<int>(rng.below(3));
  if (rng.below(3) == 0) o.time_limit_updates = 4 + static_cast<int>(rng.below(20));
  EXPECT_TRUE(preset_fits(o.preset, o.blocked_cells));
  Map m = generate_grid_map(o);
  m.grid.capacity = 1 + static_cast<int>(rng.below(5));
  if (rng.below(4) == 0) m.grid.carried_boxes = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.grid.capacity) + 1));
  return m.grid;
}

}  // namespace

TEST(GridSolver, ExactAgreesWithBruteForceOnTwoHundredRandomMaps) {
  Rng rng(20150);
  int with_limit = 0;
  int with_opponent = 0;
  for (int i = 0; i < 200; ++i) {
    const GridSpec g = random_small_map(rng);
    with_limit += g.time_limit_updates ? 1 : 0;
    with_opponent += g.opponent ? 1 : 0;
    const GridEnv env(g);
    for (Objective obj : {Objective::Performance, Objective::GameScore}) {
      SCOPED_TRACE("map " + std::to_string(i));
      const Solution sol = solve_exact(env, obj);
      ASSERT_EQ(sol.status, SolveStatus::Optimal);
      EXPECT_DOUBLE_EQ(sol.score, brute_force(env, env.initial_state(), obj));
      GridState end;
      ASSERT_TRUE(replay(env, sol.actions, end));
      EXPECT_TRUE(env.is_terminal(end));
      EXPECT_DOUBLE_EQ(objective_value(end.outcome, obj), sol.score);
    }
  }
  EXPECT_GT(with_limit, 30);
  EXPECT_GT(with_opponent, 30);
}

TEST(GridSolver, HandComputedOptimumOnACorridor) {
  // start (0,0), boxes at x = 1 and 3, stand at x = 4: pick, pick, deliver = 2 + 3 + 2 = 7 updates.
  GridSpec g;
  g.width_cells = 5;
  g.height_cells = 1;
  g.start = {0, 0};
  g.boxes = {{3, 0}, {1, 0}};
  g.stands = {{4, 0}};
  const Solution sol = solve_exact(GridEnv(g), Objective::Performance);
  EXPECT_DOUBLE_EQ(sol.score, 60 + 20 - 0.5 * 7);
  ASSERT_EQ(sol.actions.size(), 3u);
  EXPECT_EQ(sol.actions[0], (GridAction{GridAction::Kind::PickBox, 1}));
  EXPECT_EQ(sol.outcome.updates, 7);
}

TEST(GridSolver, GreedyAndRandomBaselinesAreLegalAndNeverBeatTheOptimum) {
  Rng rng(7);
  for (int i = 0; i < 50; ++i) {
    const GridSpec g = random_small_map(rng);
    const GridEnv env(g);
    const double best = solve_exact(env, Objective::Performance).score;
    for (const Solution& s : {solve_greedy(env, Objective::Performance), solve_random(env, Objective::Performance, 5)}) {
      GridState end;
      ASSERT_TRUE(replay(env, s.actions, end));
      EXPECT_DOUBLE_EQ(objective_value(end.outcome, Objective::Performance), s.score);
      EXPECT_LE(s.score, best + 1e-9);
    }
  }
}

TEST(GridSolver, TooLargeMapsAreReportedNotAttempted) {
  Map m = generate_grid_map({*find_preset("large"), 1, std::nullopt, false, 0});
  const Solution s = solve_exact(GridEnv(m.grid), Objective::Performance);
  EXPECT_EQ(s.status, SolveStatus::TooLarge);
}

TEST(MapGenerator, SameSeedSameMapAndEveryPresetIsValid) {
  for (const char* name : {"small", "medium", "large"}) {
    const GridPreset p = *find_preset(name);
    const Map a = generate_grid_map({p, 42, std::nullopt, true, 0});
    const Map b = generate_grid_map({p, 42, std::nullopt, true, 0});
    EXPECT_EQ(a.grid.boxes, b.grid.boxes);
    EXPECT_EQ(static_cast<int>(a.grid.boxes.size()), p.boxes);
    EXPECT_EQ(static_cast<int>(a.grid.stands.size()), p.stands);
    Diagnostics d;
    validate_map(a, d);
    EXPECT_TRUE(d.empty()) << name << ": " << (d.empty() ? "" : d.items()[0].what);
    const Map c = generate_grid_map({p, 43, std::nullopt, true, 0});
    EXPECT_NE(a.grid.boxes, c.grid.boxes);
  }
}

TEST(GridSolver, UpperBoundHoldsAndBeamNeverExceedsTheOptimum) {
  Rng rng(99);
  for (int i = 0; i < 100; ++i) {
    const GridSpec g = random_small_map(rng);
    const GridEnv env(g);
    for (Objective obj : {Objective::Performance, Objective::GameScore}) {
      const double opt = solve_exact(env, obj).score;
      EXPECT_GE(upper_bound_of(env, obj) + 1e-9, opt) << "map " << i;
      const Solution beam = solve_beam(env, obj, 16);
      GridState end;
      ASSERT_TRUE(replay(env, beam.actions, end));
      EXPECT_DOUBLE_EQ(objective_value(end.outcome, obj), beam.score);
      EXPECT_LE(beam.score, opt + 1e-9);
      EXPECT_GE(beam.upper_bound + 1e-9, opt);
    }
  }
}

// ---- The greedy baseline and its fast completion ----------------------------------------------------------

namespace {

/// A state reached by `steps` random legal actions from the start (fewer when the episode ends first).
GridState random_state(const GridEnv& env, Rng& rng, int steps) {
  GridState s = env.initial_state();
  std::vector<GridAction> legal;
  for (int i = 0; i < steps && !env.is_terminal(s); ++i) {
    env.legal_actions(s, legal);
    env.step(s, legal[rng.below(legal.size())]);
  }
  return s;
}

OutcomeGain reference_gain(const GridEnv& env, GridState s) {
  const GridOutcome before = s.outcome;
  std::vector<GridAction> legal;
  complete_greedily(env, s, legal);
  return {s.outcome.delivered - before.delivered, s.outcome.picked - before.picked, s.outcome.updates - before.updates};
}

}  // namespace

TEST(GreedyCompletion, EqualsTheReferenceGreedyOnRandomStatesAndFromItsCache) {
  Rng rng(1717);
  std::vector<GridSpec> maps;
  for (int i = 0; i < 60; ++i) maps.push_back(random_small_map(rng));
  for (const char* preset : {"medium", "large"}) {
    for (const bool opponent : {false, true}) {
      GenerateOptions o{*find_preset(preset), rng.next(), std::nullopt, opponent, 0};
      maps.push_back(generate_grid_map(o).grid);
      o.time_limit_updates = 40 + static_cast<int>(rng.below(200));
      maps.push_back(generate_grid_map(o).grid);
    }
  }
  int compared = 0;
  std::uint64_t hits = 0;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    SCOPED_TRACE("map " + std::to_string(i));
    const GridEnv env(maps[i]);
    const GreedyCompletion fast(env);
    // Twice over the same states: the second pass is answered (at least partly) from the cache.
    Rng states(i);
    for (int pass = 0; pass < 2; ++pass) {
      states.reseed(i);
      for (int k = 0; k < 20; ++k) {
        const GridState s = random_state(env, states, static_cast<int>(states.below(12)));
        const OutcomeGain want = reference_gain(env, s);
        const OutcomeGain got = fast.complete(s);
        ASSERT_EQ(got.delivered, want.delivered);
        ASSERT_EQ(got.picked, want.picked);
        ASSERT_EQ(got.updates, want.updates);
        std::vector<GridAction> legal;
        env.legal_actions(s, legal);
        for (const GridAction a : legal) {
          GridState t = s;
          const GridOutcome before = s.outcome;
          env.step(t, a);
          const OutcomeGain rest = reference_gain(env, t);
          const OutcomeGain after = fast.complete_after(s, a);
          ASSERT_EQ(after.delivered, t.outcome.delivered - before.delivered + rest.delivered);
          ASSERT_EQ(after.picked, t.outcome.picked - before.picked + rest.picked);
          ASSERT_EQ(after.updates, t.outcome.updates - before.updates + rest.updates);
          ++compared;
        }
      }
    }
    hits += fast.cache_hits();
  }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(hits, 1000u);
}

TEST(GridSolver, GreedyBaselineRespectsTheTimeLimit) {
  // Edge case A: 5 updates left, 3 boxes carried, next to a stand, every box too far to fetch and deliver in
  // time. The old rule went for the nearest box and lost the load (Pf 7.5); the optimum delivers (87.5).
  for (const char* name : {"edge_a", "edge_b"}) {
    const MapLoadResult m = load_map_file(std::string(EUROSIM_MAPS_DIR) + "/thesis/" + name + ".json");
    ASSERT_TRUE(m.ok());
    const GridEnv env(m.map->grid);
    const Solution greedy = solve_greedy(env, Objective::Performance);
    EXPECT_EQ(greedy.actions.front().kind, GridAction::Kind::Deliver) << name;
    EXPECT_DOUBLE_EQ(greedy.score, solve_exact(env, Objective::Performance).score) << name;
  }
  // On time-limited random maps the greedy episode stays legal and never above the optimum.
  Rng rng(33);
  for (int i = 0; i < 40; ++i) {
    GridSpec g = random_small_map(rng);
    g.time_limit_updates = 6 + static_cast<int>(rng.below(30));
    const GridEnv env(g);
    const Solution s = solve_greedy(env, Objective::GameScore);
    GridState end;
    ASSERT_TRUE(replay(env, s.actions, end));
    EXPECT_LE(s.score, solve_exact(env, Objective::GameScore).score + 1e-9);
  }
}

TEST(GridSolver, TwentyBoxesWithTwoStandsFitTheExactSolversDefaultLimit) {
  GridPreset p = *find_preset("medium");
  p.boxes = 20;
  const Map m = generate_grid_map({p, 1, std::nullopt, false, 0});
  const std::uint64_t states = exact_state_count(m.grid);
  EXPECT_LE(states, ExactSolverLimits{}.max_states);
  EXPECT_LE(states * 4, std::uint64_t{1} << 30);  // 4 bytes per entry: at most 1 GB
  // The reachable-only table of a Medium map is a small part of the dense one it replaced.
  const Map medium = generate_grid_map({*find_preset("medium"), 1, std::nullopt, false, 0});
  EXPECT_LT(exact_state_count(medium.grid) * 4, (std::uint64_t{1} << 16) * 17 * 6);
}

// ---- Beyond the exact solver: bound, beam, local search ----------------------------------------------------

TEST(GridSearch, EqualsTheExactOptimumOnSmallMapsAndNeverExceedsTheBound) {
  Rng rng(4242);
  SearchOptions o;
  o.beam_width = 8;
  o.iterations = 3000;
  int optimal_by_bound = 0;
  for (int i = 0; i < 100; ++i) {
    const GridSpec g = random_small_map(rng);
    const GridEnv env(g);
    for (Objective obj : {Objective::Performance, Objective::GameScore}) {
      SCOPED_TRACE("map " + std::to_string(i));
      const double opt = solve_exact(env, obj).score;
      const double bound = upper_bound_of(env, obj);
      EXPECT_GE(bound + 1e-9, opt);
      for (const Solution& s : {solve_beam(env, obj, 8), solve_search(env, obj, o)}) {
        GridState end;
        ASSERT_TRUE(replay(env, s.actions, end));
        EXPECT_TRUE(env.is_terminal(end));
        EXPECT_DOUBLE_EQ(objective_value(end.outcome, obj), s.score);
        EXPECT_LE(s.score, opt + 1e-9);
        EXPECT_GE(s.upper_bound + 1e-9, opt);
        // Optimal is claimed exactly when the score meets the bound, and then it is the optimum.
        EXPECT_EQ(s.status == SolveStatus::Optimal, s.score >= s.upper_bound - 1e-9);
        if (s.status == SolveStatus::Optimal) {
          EXPECT_DOUBLE_EQ(s.score, opt);
          ++optimal_by_bound;
        }
      }
      EXPECT_DOUBLE_EQ(solve_search(env, obj, o).score, opt);
    }
  }
  EXPECT_GT(optimal_by_bound, 20);
}

TEST(GridSearch, WithinOnePercentOfTheOptimumOnMediumMapsItNeverSaw) {
  // Generated Medium maps (14 boxes, 2 stands) the search was not tuned on, solved by the search as if they
  // were too large for the exact solver, against the exact optimum.
  double worst = 1.0;
#ifdef EUROSIM_SANITIZED_BUILD
  const std::uint64_t last = 9002;  // 10-20x slower there
#else
  const std::uint64_t last = 9006;
#endif
  for (std::uint64_t seed = 9001; seed <= last; ++seed) {
    const GridEnv env(generate_grid_map({*find_preset("medium"), seed, std::nullopt, false, 0}).grid);
    ExactSolverLimits never_exact;
    never_exact.auto_max_states = 0;
    const Solution s = solve_best(env, Objective::Performance, never_exact);
    const double opt = solve_exact(env, Objective::Performance).score;
    EXPECT_LE(s.score, opt + 1e-9);
    worst = std::min(worst, s.score / opt);
  }
  EXPECT_GE(worst, 0.99);
}

TEST(GridSearch, DeterministicPerSeedAndStartsFromGivenEpisodes) {
  const GridEnv env(generate_grid_map({*find_preset("large"), 77, std::nullopt, false, 0}).grid);
  SearchOptions o;
  o.beam_width = 4;
  o.iterations = 4000;
  const Solution a = solve_search(env, Objective::Performance, o);
  const Solution b = solve_search(env, Objective::Performance, o);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.iterations, 4000u);
  EXPECT_FALSE(a.stopped_by_time);
  const Solution greedy = solve_greedy(env, Objective::Performance);
  EXPECT_GE(a.score, greedy.score);
  EXPECT_GE(solve_beam(env, Objective::Performance, 4).score, greedy.score);
  // A given start is used: the search's own best episode given back as a start cannot make it worse, and
  // an illegal start (every action twice) is repaired instead of rejected.
  SearchOptions with_start = o;
  with_start.iterations = 0;
  with_start.starts = {a.actions};
  EXPECT_DOUBLE_EQ(solve_search(env, Objective::Performance, with_start).score, a.score);
  std::vector<GridAction> doubled;
  for (const GridAction act : a.actions) doubled.insert(doubled.end(), {act, act});
  with_start.starts = {doubled};
  EXPECT_DOUBLE_EQ(solve_search(env, Objective::Performance, with_start).score, a.score);
  // A time limit stops it and says so.
  SearchOptions quick = o;
  quick.iterations = 1'000'000'000;
  quick.time_limit_s = 0.05;
  const Solution q = solve_search(env, Objective::Performance, quick);
  EXPECT_TRUE(q.stopped_by_time);
  EXPECT_LT(q.iterations, quick.iterations);
}

TEST(GridSearch, TighterBoundOnTheCorridorAndGameScoreOptimalWhenItMeetsTheBound) {
  // start (0,0), box (3,0), stand (4,0): the path start -> box -> stand takes 4 + 2 = 6 updates, and the bound
  // charges the box 1 + (1 + 3)/2, the stand 1 + (1 + 4)/2, the robot 3/2, minus the largest second-nearest
  // distance 4/2: 3 + 3.5 + 1.5 - 2 = 6 updates, so Pf 30 + 10 - 3 = 37 is proven optimal by the bound.
  const GridEnv env(learn::corridor().grid);
  EXPECT_DOUBLE_EQ(upper_bound_of(env, Objective::Performance), 37.0);
  const Solution s = solve_beam(env, Objective::Performance);
  EXPECT_EQ(s.status, SolveStatus::Optimal);
  EXPECT_DOUBLE_EQ(s.score, 37.0);
  // Large maps in Gs: every stand filled is the bound, and the search reports it as optimal.
  const GridEnv large(generate_grid_map({*find_preset("large"), 5, std::nullopt, false, 0}).grid);
  const Solution gs = solve_beam(large, Objective::GameScore, 4);
  EXPECT_DOUBLE_EQ(gs.score, 30.0 * 35);
  EXPECT_EQ(gs.status, SolveStatus::Optimal);
}
