// Full matches on the 2015 field: invariants over many seeded matches, determinism, the FSM and scoring.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "TestUtil.h"
#include "match/Match.h"
#include "match/MatchRecord.h"
#include "match/NavMeshNavigator.h"

using namespace eurosim;
using namespace eurosim::match;

namespace {

const Map& field() {
  static const Map m = test::load_valid(test::maps_dir() + "/eurobot2015.json");
  return m;
}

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

void check_invariants(const Map& map, OpponentKind kind, int runs) {
  NavMeshNavigatorFactory navigators;
  MatchConfig c;
  c.opponent = kind;
  int collisions = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    c.seed = static_cast<std::uint64_t>(seed);
    Match m(map, c, std::ref(navigators));
    m.run();
    ASSERT_TRUE(m.finished());
    const auto& rec = m.record();
    ASSERT_FALSE(rec.empty());
    EXPECT_DOUBLE_EQ(rec.back().t, 90.0);
    for (const TickRecord& r : rec) {
      const Vec2 p = r.ours.pose.position_mm;
      ASSERT_FALSE(inside_forbidden(map, r.ours.team, p)) << "seed " << seed << " t " << r.t;
      for (const Obstacle& o : map.obstacles) {
        ASSERT_FALSE(overlaps_disc(o.shape, p, r.ours.radius_mm - 1.0)) << "seed " << seed << " t " << r.t << " " << o.name;
      }
      ASSERT_GE(r.score_ours, 0);
      ASSERT_GE(r.score_opponent, 0);
    }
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
  const std::string hash = record_hash(record_to_jsonl(m, {"eurobot2015", 7, "rival", "golden"}));
  EXPECT_EQ(hash, "a7e1bad9331a02b1") << hash;  // pinned: any change of the engine, planner or NavMesh shows here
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
