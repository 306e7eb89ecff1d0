// The exact solver against brute-force enumeration, and its action sequence replayed in the environment.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "common/Random.h"
#include "grid/GridSolver.h"
#include "grid/MapGenerator.h"
#include "world/MapValidation.h"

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
