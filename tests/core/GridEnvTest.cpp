// The grid experiment's rules on small hand-built maps with hand-computed expectations.
#include <gtest/gtest.h>

#include "core/grid/GridEnv.h"

using namespace eurosim;
using grid::GridAction;
using grid::GridEnv;

namespace {

GridSpec corridor() {
  // 5 x 1: start (0,0), box (3,0), stand (4,0).
  GridSpec g;
  g.width_cells = 5;
  g.height_cells = 1;
  g.start = {0, 0};
  g.boxes = {{3, 0}};
  g.stands = {{4, 0}};
  return g;
}

GridAction pick(int b) { return {GridAction::Kind::PickBox, b}; }
GridAction deliver(int s) { return {GridAction::Kind::Deliver, s}; }

}  // namespace

TEST(GridEnv, DurationIsPathLengthPlusOneAndRewardIsTheChangeOfPf) {
  GridEnv env(corridor());
  grid::GridState s = env.initial_state();
  EXPECT_EQ(env.duration(s, pick(0)), 4);
  grid::StepResult r = env.step(s, pick(0));
  EXPECT_EQ(r.duration, 4);
  EXPECT_DOUBLE_EQ(r.reward, 10.0 - 0.5 * 4);
  EXPECT_FALSE(r.done);
  r = env.step(s, deliver(0));
  EXPECT_EQ(r.duration, 2);
  EXPECT_DOUBLE_EQ(r.reward, 30.0 - 0.5 * 2);
  EXPECT_TRUE(r.done);
  EXPECT_EQ(s.updates, 6);
  EXPECT_DOUBLE_EQ(performance(s.outcome), 30 + 10 - 3);
  EXPECT_DOUBLE_EQ(game_score(s.outcome), 30);
}

TEST(GridEnv, CapacityLimitsPicks) {
  GridSpec g;
  g.width_cells = 8;
  g.height_cells = 1;
  g.start = {0, 0};
  g.boxes = {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}};
  g.stands = {{7, 0}};
  GridEnv env(g);
  grid::GridState s = env.initial_state();
  for (int b = 0; b < 5; ++b) env.step(s, pick(b));
  std::vector<GridAction> legal;
  env.legal_actions(s, legal);
  ASSERT_EQ(legal.size(), 1u);  // full: only the delivery is left
  EXPECT_EQ(legal[0], deliver(0));
}

TEST(GridEnv, EachStandTakesOneDelivery) {
  GridSpec g = corridor();
  g.boxes = {{1, 0}, {2, 0}};
  GridEnv env(g);
  grid::GridState s = env.initial_state();
  env.step(s, pick(0));
  env.step(s, deliver(0));
  std::vector<GridAction> legal;
  env.legal_actions(s, legal);
  ASSERT_EQ(legal.size(), 1u);
  EXPECT_EQ(legal[0], pick(1));
  const grid::StepResult r = env.step(s, pick(1));
  EXPECT_TRUE(r.done);  // carrying, but the only stand is closed
  EXPECT_TRUE(env.is_terminal(s));
}

TEST(GridEnv, TimeLimitCutsTheActionShortAndCarriedBoxesScoreNothing) {
  GridSpec g = corridor();
  g.time_limit_updates = 5;
  GridEnv env(g);
  grid::GridState s = env.initial_state();
  env.step(s, pick(0));  // 4 updates
  const grid::StepResult r = env.step(s, deliver(0));  // needs 2, only 1 left
  EXPECT_EQ(r.duration, 1);
  EXPECT_TRUE(r.done);
  EXPECT_TRUE(s.timed_out);
  EXPECT_DOUBLE_EQ(r.reward, -0.5);
  EXPECT_EQ(s.updates, 5);
  EXPECT_DOUBLE_EQ(game_score(s.outcome), 0.0);
}

TEST(GridEnv, PickingAThreatenedBoxIsACrash) {
  GridSpec g = corridor();
  g.boxes = {{1, 0}, {3, 0}};
  g.opponent = GridOpponent{{2, 0}, 1};
  grid::GridRewardConfig rewards;
  rewards.crash_penalty = -50;
  GridEnv env(g, rewards);
  EXPECT_TRUE(env.is_threatened(0));
  EXPECT_TRUE(env.is_threatened(1));
  grid::GridState s = env.initial_state();
  const grid::StepResult r = env.step(s, pick(1));
  EXPECT_TRUE(r.done);
  EXPECT_TRUE(s.crashed);
  EXPECT_DOUBLE_EQ(r.reward, -0.5 * 4 - 50);
  EXPECT_EQ(s.outcome.picked, 0);
}

TEST(GridEnv, BlockedCellsLengthenPaths) {
  // 3 x 3 with the middle column blocked except the bottom row: (0,0) -> (2,0) takes 6 moves.
  GridSpec g;
  g.width_cells = 3;
  g.height_cells = 3;
  g.start = {0, 0};
  g.blocked = {{1, 0}, {1, 1}};
  g.boxes = {{2, 0}};
  g.stands = {{0, 1}};
  GridEnv env(g);
  grid::GridState s = env.initial_state();
  EXPECT_EQ(env.duration(s, pick(0)), 6 + 1);
  env.step(s, pick(0));
  EXPECT_EQ(env.duration(s, deliver(0)), 5 + 1);
}

TEST(GridEnv, FullLoadBonusOfTheBonusVariant) {
  GridSpec g = corridor();
  g.capacity = 1;
  grid::GridRewardConfig rewards;
  rewards.full_stand_bonus = 20;
  GridEnv env(g, rewards);
  grid::GridState s = env.initial_state();
  env.step(s, pick(0));
  EXPECT_DOUBLE_EQ(env.step(s, deliver(0)).reward, 30 - 1 + 20);
}

TEST(GridEnv, BoxesCarriedAtTheStartCanBeDelivered) {
  GridSpec g = corridor();
  g.carried_boxes = 3;
  GridEnv env(g);
  grid::GridState s = env.initial_state();
  env.step(s, deliver(0));
  EXPECT_EQ(s.outcome.delivered, 3);
  EXPECT_EQ(s.outcome.picked, 0);
}
