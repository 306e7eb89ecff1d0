// Every scoring action of the 2015 field on hand-made positions: preconditions, effects, points, durations
// against the motion model; capabilities; time awareness; and the domain's points against the match's score.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/PlannerUtil.h"
#include "tests/core/TestUtil.h"
#include "core/common/Random.h"
#include "core/field/FieldModel.h"
#include "core/goap/FieldDomain.h"
#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"
#include "core/motion/MotionModel.h"

using namespace eurosim;
using namespace eurosim::goap;

namespace {

const Map& shipped() { return test::eurobot2015(); }

int target(const FieldDomain& d, ActionKind k, const std::string& name) {
  for (int t = 0; t < d.target_count(k); ++t) {
    if (d.target({k, t}).name == name) return t;
  }
  ADD_FAILURE() << "no " << to_string(k) << " target " << name;
  return -1;
}

PlanAction act(const FieldDomain& d, ActionKind k, const std::string& name) { return {k, target(d, k, name)}; }

/// A state with the robot standing at `p` facing +x at time `t`.
WorldState at(const FieldDomain& d, Vec2 p, double t = 0.0) {
  WorldState s = d.initial_state();
  s.robot = p;
  s.heading_rad = 0.0;
  s.time = t;
  return s;
}

Map with_capabilities(RobotCapabilities c) {
  Map m = shipped();
  m.robots[0].capabilities = c;
  return m;
}

}  // namespace

TEST(FieldActions, TheShippedRobotHasEveryActionButClimbing) {
  const FieldDomain d(shipped());
  EXPECT_EQ(d.target_count(ActionKind::PickStand), 8);
  EXPECT_EQ(d.target_count(ActionKind::PickBulb), 1);  // the bulb on the yellow start platform only
  EXPECT_EQ(d.target(act(d, ActionKind::PickBulb, "bulb.1")).name, "bulb.1");
  EXPECT_EQ(d.target_count(ActionKind::BuildSpotlight), 2);  // the start area and the common zone
  EXPECT_EQ(d.target_count(ActionKind::PickCup), 5);
  EXPECT_EQ(d.target_count(ActionKind::CollectPopcorn), 2);  // the yellow machines
  EXPECT_EQ(d.target_count(ActionKind::DeliverCup), 3);     // the three yellow cinemas
  EXPECT_EQ(d.target_count(ActionKind::EmptyPopcorn), 1);
  EXPECT_EQ(d.target_count(ActionKind::FlipClapper), 3);
  EXPECT_EQ(d.target_count(ActionKind::LayCarpet), 2);
  EXPECT_EQ(d.target_count(ActionKind::Climb), 0);
  EXPECT_EQ(d.initial_state().carpets_left, 2);
}

TEST(FieldActions, MapsWithoutCapabilitiesKeepTheRobotEuroSimHadBefore) {
  const Map old = with_capabilities(RobotCapabilities{});
  const FieldDomain d(old);
  EXPECT_EQ(d.target_count(ActionKind::PickStand), 8);
  EXPECT_EQ(d.target_count(ActionKind::PickCup), 5);
  EXPECT_EQ(d.target_count(ActionKind::FlipClapper), 3);
  for (ActionKind k : {ActionKind::PickBulb, ActionKind::CollectPopcorn, ActionKind::EmptyPopcorn, ActionKind::LayCarpet,
                       ActionKind::Climb}) {
    EXPECT_EQ(d.target_count(k), 0) << to_string(k);
  }
}

TEST(FieldActions, PickStandFillsTheStackUpToTheCapacityAndTakesTheMotionModelsTime) {
  const FieldDomain d(shipped());
  const PlanAction a = act(d, ActionKind::PickStand, "stand.yellow.4");
  WorldState s = at(d, {600, 1300});
  ASSERT_TRUE(d.applicable(s, a));
  // Straight travel to the approach point, a final drive into the stand, 1.5 s of grippers.
  const Vec2 to = d.target_point(s, a);
  const double turn_then_drive = d.travel_time(s.robot, s.heading_rad, to);
  const double expected = turn_then_drive + d.final_drive_s(s, a, std::atan2(to.y - s.robot.y, to.x - s.robot.x)) + 1.5;
  EXPECT_NEAR(d.duration(s, a), expected, 1e-12);
  const motion::MotionParams m = motion::MotionParams::from(shipped().robots[0]);
  EXPECT_NEAR(turn_then_drive, motion::travel_time(m, {s.robot, 0.0}, {to}), 1e-9);
  const ActionOutcome o = d.apply(s, a);
  EXPECT_EQ(o.reward, 0.0);
  EXPECT_EQ(s.carried, 1);
  EXPECT_EQ(s.box_available[static_cast<std::size_t>(a.target)], 0);
  EXPECT_EQ(s.robot, d.finish_point(d.initial_state(), a));
  EXPECT_FALSE(d.applicable(s, a));  // taken
  s.carried = 4;
  EXPECT_FALSE(d.applicable(s, act(d, ActionKind::PickStand, "stand.yellow.6")));  // the stack is full
  RobotCapabilities one_stand;
  one_stand.stand_capacity = 1;
  const Map small_map = with_capabilities(one_stand);
  const FieldDomain small(small_map);
  WorldState one = at(small, {600, 1300});
  small.apply(one, act(small, ActionKind::PickStand, "stand.yellow.4"));
  EXPECT_FALSE(small.applicable(one, act(small, ActionKind::PickStand, "stand.yellow.6")));
}

TEST(FieldActions, ASpotlightScoresThreePerStandOncePerStartAreaAndEveryTimeInTheCommonZone) {
  const FieldDomain d(shipped());
  const PlanAction start_area = act(d, ActionKind::BuildSpotlight, "start.yellow");
  const PlanAction common = act(d, ActionKind::BuildSpotlight, "building.common");
  WorldState s = at(d, {300, 1000});
  s.carried = 4;
  EXPECT_EQ(d.points(s, start_area), 8.0);  // plain stands: 2 each
  s.carried_bulb = 1;
  EXPECT_EQ(d.points(s, start_area), 20.0);  // topped by the bulb: +3 per stand
  EXPECT_EQ(d.apply(s, start_area).reward, 20.0);
  EXPECT_EQ(s.carried, 0);
  EXPECT_EQ(s.carried_bulb, 0);
  EXPECT_EQ(s.delivered, 4);
  s.carried = 2;
  s.carried_bulb = 1;  // a second spotlight in the same start area: only the better one counts
  EXPECT_EQ(d.points(s, start_area), 4.0);
  s.carried = 4;
  EXPECT_EQ(d.points(s, start_area), 8.0);
  EXPECT_EQ(d.points(s, common), 20.0);  // in the common zone every spotlight counts
  WorldState empty = at(d, {300, 1000});
  EXPECT_FALSE(d.applicable(empty, start_area));  // nothing to set down
  empty.carried_bulb = 1;
  EXPECT_FALSE(d.applicable(empty, start_area));  // a bulb alone is no spotlight
}

TEST(FieldActions, LoadsSetDownInOneZoneGoToItsSlotsInsideIt) {
  const FieldDomain d(shipped());
  const PlanAction a = act(d, ActionKind::BuildSpotlight, "start.yellow");
  const Zone& zone = shipped().zones[static_cast<std::size_t>(d.target(a).zone)];
  WorldState s = at(d, {300, 1000});
  std::vector<Vec2> seen;
  for (int k = 0; k < 4; ++k) {
    s.carried = 1;
    const Vec2 p = d.drop_point(s, a);
    EXPECT_TRUE(zone.contains(p)) << k;
    for (const Vec2& q : seen) EXPECT_GE(distance(p, q), 119.0);  // stacks never stand on each other
    seen.push_back(p);
    d.apply(s, a);
  }
  // A cup set down in the same zone (a starting area is a cinema too) takes the next slot.
  s.carried_cups = 1;
  s.carried_popcorn = 4;
  const Vec2 cup = d.drop_point(s, act(d, ActionKind::DeliverCup, "start.yellow"));
  for (const Vec2& q : seen) EXPECT_GE(distance(cup, q), 119.0);
}

TEST(FieldActions, CupsCollectPopcornFromTheTeamsMachinesUpToTheirCapacity) {
  const FieldDomain d(shipped());
  const PlanAction machine = act(d, ActionKind::CollectPopcorn, "popcorn_machine.1");
  WorldState s = at(d, {600, 1000});
  EXPECT_FALSE(d.applicable(s, machine));  // no cup held
  d.apply(s, act(d, ActionKind::PickCup, "cup.2"));
  EXPECT_EQ(s.carried_cups, 1);
  EXPECT_EQ(s.carried_popcorn, 4);
  ASSERT_TRUE(d.applicable(s, machine));
  EXPECT_EQ(d.apply(s, machine).reward, 0.0);
  EXPECT_EQ(s.carried_popcorn, 9);
  EXPECT_EQ(s.machine_popcorn[static_cast<std::size_t>(machine.target)], 0);
  EXPECT_FALSE(d.applicable(s, machine));  // empty now
  d.apply(s, act(d, ActionKind::CollectPopcorn, "popcorn_machine.2"));
  EXPECT_EQ(s.carried_popcorn, 14);
  EXPECT_FALSE(d.applicable(s, act(d, ActionKind::PickCup, "cup.1")));  // one cup at a time
  // The cup holds 14: a smaller holder leaves popcorn in the machine.
  RobotCapabilities c = shipped().robots[0].capabilities;
  c.cup_capacity_popcorn = 6;
  const Map small_map = with_capabilities(c);
  const FieldDomain small(small_map);
  WorldState t = at(small, {600, 1000});
  small.apply(t, act(small, ActionKind::PickCup, "cup.2"));
  small.apply(t, act(small, ActionKind::CollectPopcorn, "popcorn_machine.1"));
  EXPECT_EQ(t.carried_popcorn, 6);
  EXPECT_EQ(t.machine_popcorn[0], 3);
}

TEST(FieldActions, ACupScoresItsPopcornInACinemaOrTheBasket) {
  const FieldDomain d(shipped());
  WorldState s = at(d, {600, 1000});
  d.apply(s, act(d, ActionKind::PickCup, "cup.2"));
  const PlanAction cinema = act(d, ActionKind::DeliverCup, "cinema.yellow.front");
  EXPECT_EQ(d.points(s, cinema), 4.0);
  WorldState t = s;
  EXPECT_EQ(d.apply(t, cinema).reward, 4.0);
  EXPECT_EQ(t.carried_cups, 0);
  EXPECT_FALSE(d.applicable(t, cinema));  // only the fullest cup of a cinema counts: one per cinema
  const PlanAction basket = act(d, ActionKind::EmptyPopcorn, "basket.yellow");
  EXPECT_EQ(d.apply(s, basket).reward, 4.0);
  EXPECT_EQ(s.carried_cups, 0);
  EXPECT_EQ(s.carried_popcorn, 0);
  EXPECT_FALSE(d.applicable(s, basket));  // nothing left to pour
}

TEST(FieldActions, ClapperboardsAndCarpetsScoreOnceEach) {
  const FieldDomain d(shipped());
  WorldState s = at(d, {1200, 1200});
  const PlanAction clapper = act(d, ActionKind::FlipClapper, "clapperboard.yellow.2");
  EXPECT_EQ(d.apply(s, clapper).reward, 5.0);
  EXPECT_FALSE(d.applicable(s, clapper));
  const PlanAction w1 = act(d, ActionKind::LayCarpet, "walkway.yellow.1");
  const PlanAction w2 = act(d, ActionKind::LayCarpet, "walkway.yellow.2");
  EXPECT_EQ(d.apply(s, w1).reward, 12.0);  // 4 steps of 2, +4 for the whole walkway
  EXPECT_FALSE(d.applicable(s, w1));
  EXPECT_EQ(s.carpets_left, 1);
  EXPECT_EQ(d.apply(s, w2).reward, 12.0);
  EXPECT_EQ(s.carpets_left, 0);
}

TEST(FieldActions, ARobotThatCanClimbEndsOnTheStairs) {
  RobotCapabilities c = shipped().robots[0].capabilities;
  c.climb = true;
  const Map climber = with_capabilities(c);
  const FieldDomain d(climber);
  ASSERT_EQ(d.target_count(ActionKind::Climb), 2);
  WorldState s = at(d, {1200, 1200});
  const PlanAction climb{ActionKind::Climb, 0};
  ASSERT_TRUE(d.applicable(s, climb));
  const ActionOutcome o = d.apply(s, climb);
  EXPECT_EQ(o.reward, 15.0);
  EXPECT_TRUE(o.ended);
  EXPECT_TRUE(d.terminal(s));
  EXPECT_GT(s.robot.y, 0.0);
  EXPECT_LT(s.robot.y, 580.0);  // on the stairs
}

TEST(FieldActions, NothingStartsThatCannotFinishAndNothingIsPickedThatCannotBeSetDown) {
  const FieldDomain d(shipped());
  const PlanAction pick = act(d, ActionKind::PickStand, "stand.yellow.6");
  WorldState s = at(d, {1000, 1400});
  const double pick_s = d.duration(s, pick);
  s.time = 90.0 - pick_s - 0.01;  // the pick itself would fit, the way back to a building area not
  EXPECT_FALSE(d.applicable(s, pick));
  s.time = 10.0;
  EXPECT_TRUE(d.applicable(s, pick));
  const PlanAction clapper = act(d, ActionKind::FlipClapper, "clapperboard.yellow.2");
  s.time = 90.0 - d.duration(s, clapper) + 0.01;
  EXPECT_FALSE(d.applicable(s, clapper));
  s.time = 90.0 - d.duration(s, clapper) - 0.01;
  EXPECT_TRUE(d.applicable(s, clapper));  // it scores by itself
  // Random states: every candidate finishes in time and leaves the robot able to set its load down.
  Rng rng(5);
  std::vector<PlanAction> c;
  for (int i = 0; i < 300; ++i) {
    const WorldState r = test::random_state(d, rng, static_cast<int>(rng.below(20)));
    d.candidates(r, c);
    for (const PlanAction a : c) EXPECT_LE(r.time + d.duration(r, a), 90.0 + 1e-9);
  }
}

TEST(FieldActions, TheMatchScoresWhatTheDomainPromisesForRandomPlans) {
  // Random legal plans of the match's own model, played in the match engine (a static opponent): every step
  // runs, and the final score is the domain's points plus the 5 for not forfeiting.
  const field::FieldModel model(shipped());
  const FieldDomain& d = model.domain();
  match::NavMeshNavigatorFactory navigators;
  Rng rng(17);
  int plans = 0;
  for (int i = 0; i < 40; ++i) {
    WorldState s = d.initial_state();
    std::vector<PlanAction> plan;
    std::vector<PlanAction> c;
    for (d.candidates(s, c); !c.empty(); d.candidates(s, c)) {
      plan.push_back(c[rng.below(c.size())]);
      d.apply(s, plan.back());
    }
    match::MatchConfig mc;
    mc.strategy = match::Strategy::Plan;
    mc.plan = plan;
    match::Match m(shipped(), mc, std::ref(navigators));
    m.run();
    bool stopped = false;
    for (const match::MatchEvent& e : m.events()) {
      stopped = stopped || e.kind == "emergency_stop";  // the static opponent stood in the way: the plan is late
      if (e.kind == "skip" && !stopped) ADD_FAILURE() << "plan " << i << ": " << e.t << " " << e.detail;
    }
    if (stopped) continue;
    ++plans;
    std::string timeline;
    for (const match::MatchEvent& e : m.events()) {
      if (e.kind != "state" && e.kind != "replan") timeline += std::to_string(e.t) + " " + e.kind + " " + e.detail + "\n";
    }
    for (const auto& [name, pts] : m.score(Team::Yellow).rows()) timeline += name + " " + std::to_string(pts) + "\n";
    EXPECT_EQ(m.score(Team::Yellow).total, static_cast<int>(s.score) + 5) << "plan " << i << "\n" << timeline;
    for (const match::ActionTiming& t : m.action_timings()) {
      EXPECT_NEAR(t.actual_s, t.estimated_s, 0.01 * t.estimated_s) << t.action;
    }
  }
  EXPECT_GE(plans, 30);
}
