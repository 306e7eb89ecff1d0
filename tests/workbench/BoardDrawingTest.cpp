// What the board's drawing description says (a recording DrawSink, no window): the walkways per the 2015
// rules, stacks with their height, the planned route as numbered legs, overlays kept on the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/core/PolicyUtil.h"
#include "tests/core/TestUtil.h"
#include "core/world/BoardState.h"
#include "core/world/DrawOverlays.h"
#include "workbench/MatchSession.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

struct Drawn {
  enum Kind { PolygonKind, CircleKind, SegmentKind, TextKind } kind;
  DrawRole role;
  Team team;
  bool filled;
  std::vector<Vec2> points;  // polygon vertices, a circle's centre, a segment's ends, a text's place
  double radius;
  std::string text;
};

/// Records every call in order.
class RecordingSink final : public DrawSink {
 public:
  void polygon(const Polygon& poly, DrawRole role, Team team, bool filled) override {
    calls.push_back({Drawn::PolygonKind, role, team, filled, poly.points, 0.0, {}});
  }
  void circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) override {
    calls.push_back({Drawn::CircleKind, role, team, filled, {centre}, radius, {}});
  }
  void segment(Vec2 a, Vec2 b, DrawRole role, Team team) override {
    calls.push_back({Drawn::SegmentKind, role, team, false, {a, b}, 0.0, {}});
  }
  void text(Vec2 at, const std::string& s, DrawRole role) override {
    calls.push_back({Drawn::TextKind, role, Team::Common, false, {at}, 0.0, s});
  }
  std::vector<Drawn> of(Drawn::Kind kind, DrawRole role) const {
    std::vector<Drawn> out;
    for (const Drawn& d : calls) {
      if (d.kind == kind && d.role == role) out.push_back(d);
    }
    return out;
  }
  std::vector<Drawn> calls;
};

const Map& field() { return test::eurobot2015(); }

Rect box(const std::vector<Vec2>& pts) {
  Rect r{pts.front(), pts.front()};
  for (const Vec2& p : pts) {
    r.min = {std::min(r.min.x, p.x), std::min(r.min.y, p.y)};
    r.max = {std::max(r.max.x, p.x), std::max(r.max.y, p.y)};
  }
  return r;
}

bool on_table(Vec2 p, const Map& m) {
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= m.field.width_mm && p.y <= m.field.height_mm;
}

match::MatchConfig with_policy() {
  match::MatchConfig c;
  c.seed = 3;
  c.policy = {&test::field_test_policy(), test::field_policy_features()};
  return c;
}

}  // namespace

// ---- Walkways ----------------------------------------------------------------------------------------------------

TEST(BoardDrawing, WalkwaysAreTheStairsFourSteps100mmWideAtBothSidesOfEachStairway) {
  // 2015 rules: carpets 350 x 100 mm on the walkways, 4 steps of 70 mm tread at the front of the stairs
  // (y 300..580), one walkway at each side of a team's stairway (yellow x 967..1500, green 1500..2033).
  RecordingSink sink;
  draw_map(field(), sink);
  std::vector<Rect> walkways;
  for (const Drawn& d : sink.of(Drawn::PolygonKind, DrawRole::Border)) {
    const Rect r = box(d.points);
    if (d.team != Team::Common && r.max.y <= 580.0 && r.min.x >= 967.0 && r.max.x <= 2033.0) walkways.push_back(r);
  }
  ASSERT_EQ(walkways.size(), 4u);
  std::sort(walkways.begin(), walkways.end(), [](const Rect& a, const Rect& b) { return a.min.x < b.min.x; });
  const double x_min[] = {967.0, 1400.0, 1500.0, 1933.0};
  for (std::size_t i = 0; i < walkways.size(); ++i) {
    EXPECT_NEAR(walkways[i].max.x - walkways[i].min.x, 100.0, 1e-9) << i;
    EXPECT_NEAR(walkways[i].min.x, x_min[i], 1e-9) << i;
    EXPECT_NEAR(walkways[i].min.y, 300.0, 1e-9) << i;
    EXPECT_NEAR(walkways[i].max.y, 580.0, 1e-9) << i;
  }
}

// ---- Stacks ------------------------------------------------------------------------------------------------------

TEST(BoardDrawing, AStackOfThreeStandsIsDrawnWithItsHeight) {
  const Map& m = field();
  BoardState b = initial_board(m);
  const Vec2 at{250.0, 1000.0};
  int level = 0;
  for (std::size_t i = 0; i < m.elements.size() && level < 3; ++i) {
    if (m.elements[i].type != ElementType::Stand || m.elements[i].team != Team::Yellow) continue;
    b.elements[i].position_mm = at;
    b.elements[i].stack = 0;
    b.elements[i].level = level++;
  }
  RecordingSink sink;
  draw_board(m, b, sink);
  const std::vector<Drawn> labels = sink.of(Drawn::TextKind, DrawRole::Label);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].text, "3");
  EXPECT_EQ(labels[0].points[0], at);
  std::vector<double> rings;
  for (const Drawn& d : sink.of(Drawn::CircleKind, DrawRole::Border)) {
    if (d.points[0] == at && !d.filled) rings.push_back(d.radius);
  }
  ASSERT_EQ(rings.size(), 2u);  // height 3: two rings around the stand
  EXPECT_DOUBLE_EQ(rings[0], 30.0 + kStackRingStepMm);
  EXPECT_DOUBLE_EQ(rings[1], 30.0 + 2.0 * kStackRingStepMm);
  // The number is drawn after the stands it stands for (on top of them).
  const auto last_stand = std::find_if(sink.calls.rbegin(), sink.calls.rend(), [](const Drawn& d) { return d.role == DrawRole::Stand; });
  const auto label = std::find_if(sink.calls.rbegin(), sink.calls.rend(), [](const Drawn& d) { return d.kind == Drawn::TextKind; });
  EXPECT_LT(label - sink.calls.rbegin(), last_stand - sink.calls.rbegin());
}

TEST(BoardDrawing, SingleStandsHaveNoHeightAndAStackWithABulbCountsItsLevel) {
  const Map& m = field();
  RecordingSink plain;
  draw_board(m, initial_board(m), plain);
  EXPECT_TRUE(plain.of(Drawn::TextKind, DrawRole::Label).empty());
  // Two stands and a bulb on top: three levels.
  BoardState b = initial_board(m);
  const Vec2 at{1500.0, 1900.0};
  std::vector<std::size_t> levels;
  for (std::size_t i = 0; i < m.elements.size(); ++i) {
    if (levels.size() < 2 && m.elements[i].type == ElementType::Stand && m.elements[i].team == Team::Green) levels.push_back(i);
  }
  for (std::size_t i = 0; i < m.elements.size(); ++i) {
    if (m.elements[i].type == ElementType::Bulb) {
      levels.push_back(i);
      break;
    }
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    b.elements[levels[k]].position_mm = at;
    b.elements[levels[k]].stack = 4;
    b.elements[levels[k]].level = static_cast<int>(k);
  }
  RecordingSink sink;
  draw_board(m, b, sink);
  const std::vector<Drawn> labels = sink.of(Drawn::TextKind, DrawRole::Label);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].text, "3");
  for (const Drawn& d : sink.of(Drawn::CircleKind, DrawRole::Border)) {
    if (d.points[0] == at) {
      EXPECT_EQ(d.team, Team::Green);  // the rings in the colour of the base stand's team
    }
  }
}

// ---- The planned route -------------------------------------------------------------------------------------------

TEST(BoardDrawing, TheRouteIsNumberedLegsInPlanOrderFromTheRobot) {
  MatchSession s(field(), with_policy());
  // A tick in the middle of a plan with at least three actions left.
  bool found = false;
  for (double t = 0.5; t < 60.0 && !found; t += 0.5) {
    s.seek(t);
    const match::RobotSnapshot& r = s.tick().ours;
    if (r.decision < 0) continue;
    const auto& plan = s.decisions()[static_cast<std::size_t>(r.decision)].plan;
    found = r.plan_step >= 0 && plan.steps.size() >= static_cast<std::size_t>(r.plan_step) + 3;
  }
  ASSERT_TRUE(found) << "no plan with three steps left";
  const match::RobotSnapshot& r = s.tick().ours;
  const std::size_t left = s.decisions()[static_cast<std::size_t>(r.decision)].plan.steps.size() - static_cast<std::size_t>(r.plan_step);
  MatchLayers only_route{false, false, true, false, false, 10.0};
  only_route.board = false;
  RecordingSink sink;
  s.draw(only_route, {}, sink);
  const std::vector<Drawn> numbers = sink.of(Drawn::TextKind, DrawRole::Route);
  const std::vector<Drawn> lines = sink.of(Drawn::SegmentKind, DrawRole::Route);
  ASSERT_EQ(numbers.size(), left);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().points[0], r.pose.position_mm);  // leg 1 starts at the robot
  for (std::size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].points[0], lines[i - 1].points[1]) << "the route is one chain, segment " << i;
  }
  // Leg k's number is at the end of a route segment, the numbers in drawing order 1, 2, 3 ..., and the legs
  // are drawn in plan order: each number comes after the segment that ends at it and before the next leg's.
  std::size_t seg = 0;
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    EXPECT_EQ(numbers[k].text, std::to_string(k + 1));
    while (seg < lines.size() && !(lines[seg].points[1] == numbers[k].points[0])) ++seg;
    ASSERT_LT(seg, lines.size()) << "number " << k + 1 << " is not at the end of a later segment";
    ++seg;
  }
  // The same legs as the session describes them: each leg's target is a point of the route.
  const std::vector<Vec2> route = s.route(r.decision, r.plan_step);
  for (const Drawn& n : numbers) EXPECT_NE(std::find(route.begin(), route.end(), n.points[0]), route.end());
}

// ---- Overlays on the table ---------------------------------------------------------------------------------------

TEST(BoardDrawing, TheTableClipShortensOverlaysAndLeavesTheFieldAlone) {
  RecordingSink out;
  TableClipSink clip(out, Rect{{0, 0}, {3000, 2000}});
  clip.segment({2500, 1000}, {3500, 1000}, DrawRole::SensorRay, Team::Common);    // crosses the right border
  clip.segment({-100, -100}, {-50, 500}, DrawRole::Path, Team::Yellow);          // all outside: dropped
  clip.segment({100, 100}, {200, 200}, DrawRole::Trail, Team::Yellow);           // inside: unchanged
  clip.circle({3100, 1000}, 12.0, DrawRole::SensorHit, Team::Common, true);      // a hit off the table: dropped
  clip.circle({2950, 1000}, 150.0, DrawRole::Robot, Team::Yellow, true);         // robots pass
  clip.segment({2950, 1000}, {3100, 1000}, DrawRole::Heading, Team::Yellow);     // so do their headings
  ASSERT_EQ(out.calls.size(), 4u);
  EXPECT_EQ(out.calls[0].points[0], (Vec2{2500, 1000}));
  EXPECT_EQ(out.calls[0].points[1], (Vec2{3000, 1000}));
  EXPECT_EQ(out.calls[1].points[1], (Vec2{200, 200}));
  EXPECT_EQ(out.calls[2].role, DrawRole::Robot);
  EXPECT_EQ(out.calls[3].points[1], (Vec2{3100, 1000}));
}

TEST(BoardDrawing, NoSensorRayEndsOffTheTableDuringAMatch) {
  const Map& m = field();
  MatchSession s(m, with_policy());
  MatchLayers rays{true, false, false, false, false, 10.0};
  rays.board = false;
  int rays_seen = 0;
  int cut_at_border = 0;
  for (double t = 0.0; t <= 90.0; t += 0.5) {
    s.seek(t);
    RecordingSink sink;
    s.draw(rays, {}, sink);
    for (const Drawn& d : sink.of(Drawn::SegmentKind, DrawRole::SensorRay)) {
      ++rays_seen;
      EXPECT_TRUE(on_table(d.points[0], m) && on_table(d.points[1], m))
          << "t = " << t << ": (" << d.points[0].x << ", " << d.points[0].y << ") to (" << d.points[1].x << ", " << d.points[1].y << ")";
      const Vec2 e = d.points[1];
      cut_at_border += (e.x <= 1e-9 || e.y <= 1e-9 || e.x >= m.field.width_mm - 1e-9 || e.y >= m.field.height_mm - 1e-9);
    }
    for (const Drawn& d : sink.of(Drawn::CircleKind, DrawRole::SensorHit)) EXPECT_TRUE(on_table(d.points[0], m)) << t;
  }
  EXPECT_EQ(rays_seen, 3 * 181);
  EXPECT_GT(cut_at_border, 0) << "no ray reached the border: the check above proves nothing";
}
