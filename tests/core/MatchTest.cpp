// Full matches on the 2015 field: invariants over many seeded matches, determinism, the FSM and scoring.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/core/TestUtil.h"
#include "core/match/Match.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"

using namespace eurosim;
using namespace eurosim::match;

namespace {

const Map& field() { return test::eurobot2015(); }

/// The field with a patrolling opponent (the map's own opponent is static).
const Map& patrol_field() {
  static const Map m = [] {
    Map p = field();
    p.opponent->behaviour = OpponentBehaviour::Patrol;
    p.opponent->waypoints_mm = {{2300, 1500}, {1500, 1300}, {700, 1500}, {1500, 1300}};
    return p;
  }();
  return m;
}

#ifndef EUROSIM_MATCH_RUNS
#define EUROSIM_MATCH_RUNS 1000
#endif

bool inside_forbidden(const Map& m, Team team, Vec2 p) {
  for (const Zone& z : m.zones) {
    if (z.forbidden_to == team && z.contains(p)) return true;
  }
  return false;
}

/// Fixed things our footprint must never touch: the map's obstacles, the popcorn machines and the border.
bool touches_fixed_obstacle(const Map& m, Vec2 p, double radius, std::string& what) {
  const double r = radius - 1.0;  // 1 mm of slack for the raster
  if (p.x < r || p.y < r || p.x > m.field.width_mm - r || p.y > m.field.height_mm - r) {
    what = "the border";
    return true;
  }
  for (const Obstacle& o : m.obstacles) {
    if (overlaps_disc(o.shape, p, r)) {
      what = o.name;
      return true;
    }
  }
  for (const Element& e : m.elements) {
    if (e.type == ElementType::PopcornMachine && overlaps_disc(footprint(e), p, r)) {
      what = e.name;
      return true;
    }
  }
  return false;
}

void check_invariants(const Map& map, OpponentKind kind, int runs) {
  NavMeshNavigatorFactory navigators;
  MatchConfig c;
  c.opponent = kind;
  int collisions = 0;
  std::vector<ElementId> avoided;  // stands, cups and bulbs lying on the table at the start
  for (std::uint32_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const bool pickable = e.type == ElementType::Stand || e.type == ElementType::Cup || e.type == ElementType::Bulb;
    if (pickable && e.held_by.empty()) avoided.push_back({i});
  }
  ASSERT_EQ(avoided.size(), 25u);
  for (int seed = 1; seed <= runs; ++seed) {
    c.seed = static_cast<std::uint64_t>(seed);
    Match m(map, c, std::ref(navigators));
    // Game elements in their place on the table that our robot touches (checked tick by tick: the board
    // changes as robots pick).
    std::vector<char> touching(avoided.size(), 0);
    std::string what;
    while (!m.finished()) {
      m.step();
      const TickRecord& r = m.record().back();
      const Vec2 p = r.ours.pose.position_mm;
      ASSERT_FALSE(inside_forbidden(map, r.ours.team, p)) << "seed " << seed << " t " << r.t;
      ASSERT_FALSE(touches_fixed_obstacle(map, p, r.ours.radius_mm, what)) << "seed " << seed << " t " << r.t << " " << what;
      ASSERT_GE(r.score_ours, 0);
      ASSERT_GE(r.score_opponent, 0);
      // Paths go round the elements: a new contact begins only on the final drive into a target.
      for (std::size_t i = 0; i < avoided.size(); ++i) {
        const Element& e = map.element(avoided[i]);
        const ElementState& now = m.board().elements[avoided[i].index];
        const bool in_place = now.on_table() && now.stack < 0 && !now.placed && now.position_mm == e.position_mm;
        const bool touch = in_place && overlaps_disc(footprint(e), p, r.ours.radius_mm - 1.0);
        if (touch && !touching[i] && r.ours.moving) {
          ASSERT_TRUE(r.ours.final_drive) << "seed " << seed << " t " << r.t << ": drove into " << e.name
                                          << " on the way to " << r.ours.target;
        }
        touching[i] = touch;
      }
    }
    const auto& rec = m.record();
    ASSERT_FALSE(rec.empty());
    EXPECT_DOUBLE_EQ(rec.back().t, 90.0);
    // Nothing moves after 90 s: the last record is the end state with every robot done.
    EXPECT_EQ(rec.back().ours.state, ControllerState::Done);
    EXPECT_FALSE(rec.back().ours.moving);
    collisions += m.collisions();
  }
  if (kind == OpponentKind::Static || kind == OpponentKind::Patrol) {
    EXPECT_EQ(collisions, 0) << to_string(kind);
  }
  ::testing::Test::RecordProperty(std::string("collisions_") + to_string(kind), collisions);
}

}  // namespace

TEST(Match, InvariantsAgainstAStaticOpponent) { check_invariants(field(), OpponentKind::Static, EUROSIM_MATCH_RUNS); }
TEST(Match, InvariantsAgainstAPatrollingOpponent) { check_invariants(patrol_field(), OpponentKind::Patrol, EUROSIM_MATCH_RUNS); }
TEST(Match, InvariantsAgainstARandomWalk) { check_invariants(field(), OpponentKind::RandomWalk, EUROSIM_MATCH_RUNS); }
TEST(Match, InvariantsAgainstTheRival) { check_invariants(field(), OpponentKind::Rival, EUROSIM_MATCH_RUNS); }

TEST(Match, TheControllerGoesThroughItsStatesAndScores) {
  Match m(field(), MatchConfig{}, make_navmesh_navigator);
  m.run();
  bool planned = false;
  bool performed = false;
  bool done = false;
  int picks = 0;
  int deliveries = 0;
  for (const MatchEvent& e : m.events()) {
    planned = planned || (e.kind == "state" && e.detail.rfind("CalculatePlan", 0) == 0);
    performed = performed || (e.kind == "state" && e.detail.rfind("PerformPlan", 0) == 0);
    done = done || (e.kind == "state" && e.detail.rfind("Done", 0) == 0);
    picks += e.kind == "pick";
    deliveries += e.kind == "deliver";
  }
  EXPECT_TRUE(planned && performed && done);
  EXPECT_GT(picks, 0);
  EXPECT_GT(deliveries, 0);
  EXPECT_GT(m.score(Team::Yellow).total, 5);  // more than the non-forfeit bonus
}

TEST(Match, ClapperboardsAreFlippedByDrivingAlongTheBorderWithTheArmOut) {
  // Without stands and cups left to take, the planner turns to the clapperboards.
  static const Map only_clappers = [] {
    Map m = field();
    std::vector<Element> kept;
    for (const Element& e : m.elements) {
      if (e.type != ElementType::Stand && e.type != ElementType::Cup) kept.push_back(e);
    }
    m.elements = kept;
    return m;
  }();
  Match m(only_clappers, MatchConfig{}, make_navmesh_navigator);
  const double sweep_y = only_clappers.field.height_mm - goap::FieldPlanningConfig{}.clapper_offset_mm;
  int sweep_ticks = 0;
  double swept_mm = 0.0;
  Vec2 last{};
  bool was_sweeping = false;
  while (!m.finished()) {
    m.step();
    const RobotSnapshot& r = m.record().back().ours;
    const bool sweeping = r.arm_out && r.moving;
    if (sweeping) {
      ++sweep_ticks;
      EXPECT_NEAR(r.pose.position_mm.y, sweep_y, 1.0) << "t " << m.time();  // along the border
      const double step = was_sweeping ? distance(last, r.pose.position_mm) : 0.0;
      if (step > 0.1) {
        EXPECT_NEAR(std::abs(std::cos(r.pose.theta_rad)), 1.0, 1e-6);  // driving along it (it turns first)
      }
      swept_mm += step;
    }
    EXPECT_TRUE(!r.arm_out || r.target.rfind("clapperboard", 0) == 0) << r.target;
    last = r.pose.position_mm;
    was_sweeping = sweeping;
  }
  int flips = 0;
  for (const MatchEvent& e : m.events()) flips += e.kind == "flip";
  EXPECT_EQ(flips, 3);
  EXPECT_GT(sweep_ticks, 3);
  EXPECT_GT(swept_mm, 250.0);  // three sweeps of up to 200 mm, partly between ticks
  EXPECT_EQ(m.score(Team::Yellow).clapperboards, 15);
}

TEST(Match, NavigatorAvoidsElementsOnTheTableUntilTheyLeave) {
  const Map& map = field();
  const std::unique_ptr<Navigator> nav = make_navmesh_navigator(map, 150.0, Team::Yellow);
  // stand.yellow.6 lies on the straight line between these two points.
  const Vec2 a{1300.0, 1150.0};
  const Vec2 b{1280.0, 1650.0};
  ASSERT_EQ(nav->nearest_free(a), a);
  ASSERT_EQ(nav->nearest_free(b), b);
  BoardState board = initial_board(map);
  EXPECT_TRUE(nav->sync_elements(board).empty());  // nothing moved yet
  const NavPath around = nav->path(a, b);
  ASSERT_TRUE(around.found);
  EXPECT_GT(around.length_mm, distance(a, b) + 5.0);
  const ElementId stand = map.find_element("stand.yellow.6");
  board.elements[stand.index].held_by = "main";
  const std::vector<Disc> freed = nav->sync_elements(board);
  ASSERT_EQ(freed.size(), 1u);
  EXPECT_EQ(freed[0].center, map.element(stand).position_mm);
  EXPECT_GE(freed[0].radius, 30.0 + 170.0);  // the stand's radius and the inflation at least
  const NavPath straight = nav->path(a, b);
  ASSERT_TRUE(straight.found);
  EXPECT_NEAR(straight.length_mm, distance(a, b), 0.5);  // the corridor method: straight up to portal rounding
  EXPECT_TRUE(nav->sync_elements(board).empty());  // removed once
}

TEST(Match, TwoMatchesWithTheSameSeedSideBySideAreIdentical) {
  MatchConfig c;
  c.opponent = OpponentKind::RandomWalk;
  c.seed = 42;
  Match a(field(), c, make_navmesh_navigator);
  Match b(field(), c, make_navmesh_navigator);
  while (!a.finished()) {
    a.step();
    b.step();
  }
  const RecordHeader h{"eurobot2015", 42, "random", "test"};
  EXPECT_EQ(record_to_jsonl(a, h), record_to_jsonl(b, h));
  c.seed = 43;
  Match other(field(), c, make_navmesh_navigator);
  other.run();
  EXPECT_NE(record_to_jsonl(other, h), record_to_jsonl(a, h));
}

TEST(Match, GoldenHashOfAReferenceMatch) {
  MatchConfig c;
  c.opponent = OpponentKind::Rival;
  c.seed = 7;
  Match m(field(), c, make_navmesh_navigator);
  m.run();
  const std::string record = record_to_jsonl(m, {"eurobot2015", 7, "rival", "golden"});
  const std::string hash = record_hash(record);
  // pinned: any change of the engine, planner or NavMesh shows here (re-pinned when records gained the team,
  // again when they gained the element and score topics, and when they gained our robot's plan)
  EXPECT_EQ(hash, "6874b33f0f3db33e") << hash;
  // Without the topics added since, the record is the one pinned before them: the match itself did not change.
  EXPECT_EQ(record_hash(test::without_topics(record, {"plan"})), "31a0b8a52d773486");
  EXPECT_EQ(record_hash(test::without_topics(record, {"element", "score", "plan"})), "e9d7a9835b13f0d4");
}

TEST(Match, MatchesSharingAFactoryAreTheMatchesOfFreshOnes) {
  // The factory shares paths between its navigators (PathMemo): a match must not depend on the matches
  // played before it with the same factory, in any order.
  for (OpponentKind kind : {OpponentKind::Static, OpponentKind::RandomWalk, OpponentKind::Rival}) {
    MatchConfig c;
    c.opponent = kind;
    NavMeshNavigatorFactory shared;
    for (std::uint64_t seed : {2u, 1u, 2u}) {
      c.seed = seed;
      Match a(field(), c, std::ref(shared));
      a.run();
      NavMeshNavigatorFactory fresh;
      Match b(field(), c, std::ref(fresh));
      b.run();
      const RecordHeader h{"eurobot2015", seed, "any", "test"};
      EXPECT_EQ(record_hash(record_to_jsonl(a, h)), record_hash(record_to_jsonl(b, h))) << seed;
    }
  }
}

TEST(Match, ThePlannersTimeEstimatesAgreeWithExecutionWithinOnePercent) {
  NavMeshNavigatorFactory navigators;
  int checked = 0;
  for (OpponentKind kind : {OpponentKind::Static, OpponentKind::Rival}) {
    MatchConfig c;
    c.opponent = kind;
    Match m(field(), c, std::ref(navigators));
    m.run();
    for (const ActionTiming& a : m.action_timings()) {
      EXPECT_NEAR(a.actual_s, a.estimated_s, 0.01 * a.estimated_s) << a.robot << " " << a.action;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(Match, ScoresOnTheBoardMatchTheEvents) {
  Match m(field(), MatchConfig{}, make_navmesh_navigator);
  m.run();
  int delivered_stands = 0;
  for (std::size_t i = 0; i < field().elements.size(); ++i) {
    const Element& e = field().elements[i];
    const ElementState& s = m.board().elements[i];
    if (e.type == ElementType::Stand && e.team == Team::Yellow && s.stack >= 0) ++delivered_stands;
    if (s.stack >= 0) {
      EXPECT_TRUE(s.on_table());
    }
  }
  const ScoreBreakdown score = m.score(Team::Yellow);
  EXPECT_EQ(score.stands, 2 * delivered_stands);  // every delivery went to a building area of ours
  EXPECT_EQ(m.record().back().score_ours, score.total);
}

TEST(MatchRecord, APlanMessageComesWithEachNewRouteOrActionNotWithEachWaypointReached) {
  PlanMessages plans;
  RobotSnapshot r;
  r.name = "main";
  r.target = "stand.yellow.1";
  r.decision = 0;
  r.plan_step = 0;
  r.path = {{500, 500}, {800, 600}, {900, 900}};
  const auto first = plans.next(r, nullptr);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->robot, "main");
  EXPECT_EQ(first->target, "stand.yellow.1");
  EXPECT_EQ(first->steps, std::vector<std::string>{"stand.yellow.1"});
  ASSERT_EQ(first->path_mm.size(), 3u);
  EXPECT_FALSE(plans.next(r, nullptr)) << "nothing changed";
  r.path.erase(r.path.begin());
  EXPECT_FALSE(plans.next(r, nullptr)) << "a waypoint reached is the same plan";
  r.path = {{700, 700}, {900, 900}};
  EXPECT_TRUE(plans.next(r, nullptr)) << "a new route to the same target (replanned round the opponent)";
  r.plan_step = 1;
  r.target = "clapper.yellow.1";
  r.path = {{300, 1800}};
  const auto second = plans.next(r, nullptr);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->target, "clapper.yellow.1");
  // A green robot's match is played on the mirror image: the path is sent in table coordinates.
  std::string error;
  const std::optional<Map> green_table = play_as(test::eurobot2015(), Team::Green, error);
  ASSERT_TRUE(green_table) << error;
  const OwnFrame frame = own_frame(*green_table);
  PlanMessages green;
  const auto mirrored = green.next(r, &frame);
  ASSERT_TRUE(mirrored);
  EXPECT_NEAR(mirrored->path_mm[0].x, frame.point({300, 1800}).x, 1e-9);
  EXPECT_NE(mirrored->path_mm[0].x, 300.0);
  r.target.clear();
  r.plan_step = 2;
  EXPECT_FALSE(green.next(r, &frame)) << "no target: nothing to follow";
}
