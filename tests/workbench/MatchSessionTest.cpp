// The workbench's match player without a window: playback, exact step-back, decisions, previews, drawing.
#include <gtest/gtest.h>

#include <map>

#include "tests/core/PolicyUtil.h"
#include "tests/core/TestUtil.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/SarsaTrainer.h"
#include "workbench/MatchSession.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

const Map& field() { return test::eurobot2015(); }

match::MatchConfig with_policy(match::OpponentKind opponent = match::OpponentKind::Static) {
  match::MatchConfig c;
  c.opponent = opponent;
  c.seed = 3;
  c.policy = {&test::field_test_policy(), test::field_policy_features()};  // decisions carry explanations
  return c;
}

void expect_same_snapshot(const match::RobotSnapshot& a, const match::RobotSnapshot& b) {
  EXPECT_EQ(a.pose.position_mm, b.pose.position_mm);
  EXPECT_EQ(a.pose.theta_rad, b.pose.theta_rad);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.moving, b.moving);
  EXPECT_EQ(a.gripper_closed, b.gripper_closed);
  EXPECT_EQ(a.arm_out, b.arm_out);
  EXPECT_EQ(a.decision, b.decision);
  EXPECT_EQ(a.plan_step, b.plan_step);
}

void expect_same_board(const BoardState& a, const BoardState& b) {
  ASSERT_EQ(a.elements.size(), b.elements.size());
  for (std::size_t i = 0; i < a.elements.size(); ++i) {
    const ElementState& x = a.elements[i];
    const ElementState& y = b.elements[i];
    EXPECT_EQ(x.held_by, y.held_by) << i;
    if (x.on_table()) {
      EXPECT_EQ(x.position_mm, y.position_mm) << i;
    }
    EXPECT_EQ(x.stack, y.stack) << i;
    EXPECT_EQ(x.level, y.level) << i;
    EXPECT_EQ(x.closed, y.closed) << i;
    EXPECT_EQ(x.placed, y.placed) << i;
  }
}

/// Counts draw calls per role.
class CountingSink final : public DrawSink {
 public:
  void polygon(const Polygon&, DrawRole role, Team, bool) override { ++count[role]; }
  void circle(Vec2, double, DrawRole role, Team, bool) override { ++count[role]; }
  void segment(Vec2, Vec2, DrawRole role, Team) override { ++count[role]; }
  void text(Vec2, const std::string&, DrawRole role) override { ++count[role]; }
  std::map<DrawRole, int> count;
};

}  // namespace

TEST(MatchSession, SteppingBackReturnsToTheExactRecordedState) {
  MatchSession s(field(), with_policy(match::OpponentKind::Rival));
  for (int i = 0; i < 600; ++i) ASSERT_TRUE(s.step());
  EXPECT_EQ(s.cursor(), 600u);
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(s.step_back());
  ASSERT_EQ(s.cursor(), 300u);
  // A fresh match stepped 300 ticks is where the session shows us.
  match::MatchConfig c = with_policy(match::OpponentKind::Rival);
  c.record_decisions = true;
  match::NavMeshNavigatorFactory navigators;
  match::Match fresh(field(), c, std::ref(navigators));
  for (int i = 0; i < 300; ++i) fresh.step();
  const match::TickRecord& t = s.tick();
  const match::TickRecord& f = fresh.record().back();
  EXPECT_EQ(t.t, f.t);
  expect_same_snapshot(t.ours, f.ours);
  expect_same_snapshot(t.opponent, f.opponent);
  EXPECT_EQ(t.sensors, f.sensors);
  EXPECT_EQ(t.score_ours, f.score_ours);
  expect_same_board(s.board(), fresh.board());
  EXPECT_EQ(s.score(Team::Yellow).total, fresh.score(Team::Yellow).total);
  EXPECT_EQ(s.decisions_shown(), fresh.decisions().size());
  // Forward again through the history: the same ticks, nothing simulated twice.
  const std::size_t recorded = s.recorded();
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(s.step());
  EXPECT_EQ(s.recorded(), recorded);
  EXPECT_FALSE(s.step_back() && s.cursor() != 599u);
}

TEST(MatchSession, PlaybackFollowsTheSpeedAndStopsAtTheEnd) {
  MatchSession s(field(), match::MatchConfig{});
  s.update(1.0);
  EXPECT_EQ(s.cursor(), 0u);  // paused
  s.play();
  s.update(1.0);  // 1 s of match time: 16 ticks of 60 ms, 40 ms owed
  EXPECT_EQ(s.cursor(), 16u);
  s.update(0.02);  // the owed 40 ms + 20 ms make one more tick
  EXPECT_EQ(s.cursor(), 17u);
  s.set_speed(10.0);
  s.update(0.6);  // 6 s: 100 ticks
  EXPECT_EQ(s.cursor(), 117u);
  s.set_speed(1000.0);  // clamped to 100x
  EXPECT_EQ(s.speed(), 100.0);
  s.set_speed(0.0);  // as fast as possible: a tick budget per update, to the end
  while (s.playing()) s.update(0.016);
  EXPECT_TRUE(s.at_end());
  EXPECT_DOUBLE_EQ(s.time(), 90.0);
  EXPECT_EQ(s.tick().ours.state, match::ControllerState::Done);
  EXPECT_FALSE(s.step());
}

TEST(MatchSession, SeekAndNextDecisionLandOnTheRightTicks) {
  MatchSession s(field(), with_policy());
  s.seek(45.0);
  EXPECT_LE(s.time(), 45.0 + 1e-9);
  EXPECT_GT(s.time() + 0.06, 45.0);
  s.seek(10.0);  // back through the history
  EXPECT_NEAR(s.time(), 9.96, 1e-9);
  // Every decision of the match, one call each, then none.
  s.finish();
  const std::size_t total = s.decisions().size();
  ASSERT_GT(total, 0u);
  s.seek(0.0);
  for (std::size_t k = 0; k < total; ++k) {
    ASSERT_TRUE(s.step_to_next_decision()) << k;
    ASSERT_EQ(s.decisions_shown(), k + 1);
    EXPECT_NEAR(s.decisions()[k].t, s.time(), 1e-9);
  }
  const std::size_t last = s.cursor();
  EXPECT_FALSE(s.step_to_next_decision());
  EXPECT_EQ(s.cursor(), last);  // stays where it was
  // Restarting with another seed starts over.
  match::MatchConfig c = s.config();
  c.seed = 99;
  s.restart(c);
  EXPECT_EQ(s.cursor(), 0u);
  EXPECT_EQ(s.recorded(), 1u);
  EXPECT_EQ(s.config().seed, 99u);
}

TEST(MatchSession, DecisionsExplainEveryCandidateAndPreviewTheirPaths) {
  MatchSession s(field(), with_policy());
  ASSERT_TRUE(s.step_to_next_decision());
  const int d = static_cast<int>(s.decisions_shown()) - 1;
  const match::MatchDecision& dec = s.decisions()[static_cast<std::size_t>(d)];
  ASSERT_TRUE(dec.explanation.has_value());
  ASSERT_GT(dec.explanation->candidates.size(), 5u);
  ASSERT_GE(dec.explanation->chosen, 0);
  EXPECT_EQ(dec.explanation->candidates[static_cast<std::size_t>(dec.explanation->chosen)].action,
            dec.plan.steps.front().action);
  int previews = 0;
  for (std::size_t c = 0; c < dec.explanation->candidates.size(); ++c) {
    const std::vector<Vec2> p = s.preview(d, static_cast<int>(c));
    if (p.empty()) continue;
    ++previews;
    EXPECT_EQ(p.front(), dec.pose.position_mm);
    const goap::FieldDomain& domain = s.match().domain_of(dec.robot);
    EXPECT_EQ(p.back(), domain.finish_point(dec.state, dec.explanation->candidates[c].action));
  }
  EXPECT_EQ(previews, static_cast<int>(dec.explanation->candidates.size()));  // every candidate is reachable
  EXPECT_TRUE(s.preview(d, 999).empty());
  EXPECT_TRUE(s.preview(-1, 0).empty());
  // The route runs through every remaining step's points.
  EXPECT_GE(s.route(d, 0).size(), dec.plan.steps.size());
}

TEST(MatchSession, DrawingHasTheLayersThatAreOn) {
  MatchSession s(field(), with_policy());
  s.seek(3.0);  // driving to the first target
  ASSERT_FALSE(s.tick().ours.path.empty());
  MatchLayers all;
  all.navmesh = true;
  CountingSink on;
  s.draw(all, {}, on);
  EXPECT_GT(on.count[DrawRole::Path], 0);
  EXPECT_EQ(on.count[DrawRole::Target], 1);
  EXPECT_GT(on.count[DrawRole::Route], 0);
  EXPECT_GT(on.count[DrawRole::Trail], 10);
  EXPECT_EQ(on.count[DrawRole::SensorRay], 3);
  EXPECT_EQ(on.count[DrawRole::NavRect], static_cast<int>(s.navmesh_edges().size()));
  EXPECT_EQ(on.count[DrawRole::NavPortal], static_cast<int>(s.navmesh().portals().size()));
  EXPECT_EQ(on.count[DrawRole::Robot], 1);
  EXPECT_EQ(on.count[DrawRole::Opponent], 1);
  MatchLayers none{false, false, false, false, false, 10.0};
  CountingSink off;
  s.draw(none, {}, off);
  for (DrawRole r : {DrawRole::Path, DrawRole::Route, DrawRole::Trail, DrawRole::SensorRay, DrawRole::NavRect}) {
    EXPECT_EQ(off.count[r], 0);
  }
}

TEST(MatchSession, TheNavMeshOverlayFollowsTheBoardBothWays) {
  MatchSession s(field(), with_policy());
  const std::size_t start_rects = s.navmesh().rects().size();
  s.finish();
  s.seek(89.0);
  int removed = 0;
  for (std::size_t i = 0; i < s.navmesh().removable_count(); ++i) removed += s.navmesh().obstacle_removed(static_cast<int>(i));
  EXPECT_GT(removed, 0);  // picked elements are gone from the overlay
  s.seek(0.0);
  removed = 0;
  for (std::size_t i = 0; i < s.navmesh().removable_count(); ++i) removed += s.navmesh().obstacle_removed(static_cast<int>(i));
  EXPECT_EQ(removed, 0);
  EXPECT_EQ(s.navmesh().rects().size(), start_rects);
}

TEST(MatchSession, TheNavMeshOverlayOutlinesEveryRectangleOnce) {
  MatchSession s(field(), match::MatchConfig{});
  const auto& edges = s.navmesh_edges();
  const auto on_edge = [&](Vec2 p) {
    int hits = 0;
    for (const auto& [a, b] : edges) {
      const bool horizontal = a.y == b.y;
      if (horizontal ? (std::abs(p.y - a.y) < 1e-9 && p.x > a.x && p.x < b.x)
                     : (std::abs(p.x - a.x) < 1e-9 && p.y > a.y && p.y < b.y)) {
        ++hits;
      }
    }
    return hits;
  };
  const double cell = s.navmesh().config().cell_mm;
  const double half = cell / 2.0;
  for (const nav::NavRect& r : s.navmesh().rects()) {
    const Rect& m = r.mm;
    // Cell midpoints on every side (next to each corner and in the middle) lie inside exactly one edge.
    const double mid_x = m.min.x + std::floor((m.max.x - m.min.x) / cell / 2.0) * cell + half;
    const double mid_y = m.min.y + std::floor((m.max.y - m.min.y) / cell / 2.0) * cell + half;
    for (const Vec2 p : {Vec2{m.min.x + half, m.min.y}, Vec2{mid_x, m.max.y}, Vec2{m.max.x - half, m.max.y},
                         Vec2{m.min.x, m.min.y + half}, Vec2{m.max.x, mid_y}, Vec2{m.max.x, m.max.y - half}}) {
      ASSERT_EQ(on_edge(p), 1) << "(" << p.x << ", " << p.y << ")";
    }
  }
}
