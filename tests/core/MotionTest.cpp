// Rotate-then-drive motion against the closed-form trapezoidal profiles.
#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/MotionModel.h"

using namespace eurosim;
using namespace eurosim::motion;

TEST(Motion, ProfileTimesAreTheClosedForms) {
  // Trapezoid: 1000 mm at 500 mm/s, 800 mm/s²: accelerate 0.625 s over 156.25 mm, cruise, decelerate.
  EXPECT_DOUBLE_EQ(profile_time(1000, 500, 800), 1000.0 / 500 + 500.0 / 800);
  // Triangle: 200 mm never reaches the top speed: 2·sqrt(d/a).
  EXPECT_DOUBLE_EQ(profile_time(200, 500, 800), 2.0 * std::sqrt(200.0 / 800));
  EXPECT_DOUBLE_EQ(profile_time(0, 500, 800), 0.0);
}

TEST(Motion, ProfilePositionFollowsAccelerationCruiseAndDeceleration) {
  const double total = profile_time(1000, 500, 800);
  EXPECT_DOUBLE_EQ(profile_position(0.5, 1000, 500, 800), 0.5 * 800 * 0.25);      // accelerating
  EXPECT_DOUBLE_EQ(profile_position(1.0, 1000, 500, 800), 156.25 + 500 * 0.375);  // cruising
  EXPECT_NEAR(profile_position(total - 0.25, 1000, 500, 800), 1000 - 0.5 * 800 * 0.0625, 1e-9);
  EXPECT_DOUBLE_EQ(profile_position(total + 1, 1000, 500, 800), 1000.0);
  EXPECT_NEAR(profile_position(total / 2, 1000, 500, 800), 500.0, 1e-9);  // symmetric
  // Triangle apex at half time, half distance.
  EXPECT_NEAR(profile_position(profile_time(200, 500, 800) / 2, 200, 500, 800), 100.0, 1e-9);
}

TEST(Motion, PlansRotateFirstThenDrive) {
  MotionParams p;  // 500 mm/s, 800 mm/s², 3 rad/s, 6 rad/s²
  const MotionPlan plan(p, Pose{{0, 0}, 0.0}, {{0, 1000}, {1000, 1000}});
  ASSERT_EQ(plan.segments().size(), 4u);
  EXPECT_EQ(plan.segments()[0].kind, MotionSegment::Kind::Rotate);
  const double quarter = profile_time(M_PI / 2, 3, 6);
  EXPECT_NEAR(plan.segments()[0].duration_s, quarter, 1e-12);
  EXPECT_NEAR(plan.segments()[1].duration_s, profile_time(1000, 500, 800), 1e-12);
  EXPECT_NEAR(plan.segments()[2].end.theta_rad, 0.0, 1e-12);  // turned right, back to +x
  EXPECT_NEAR(plan.duration_s(), 2 * quarter + 2 * profile_time(1000, 500, 800), 1e-12);
  EXPECT_DOUBLE_EQ(travel_time(p, Pose{{0, 0}, 0.0}, {{0, 1000}, {1000, 1000}}), plan.duration_s());
  // While rotating the robot stays put; half-way through the first drive it is half-way up.
  const Pose mid_turn = plan.pose_at(quarter / 2);
  EXPECT_DOUBLE_EQ(mid_turn.position_mm.x, 0.0);
  EXPECT_NEAR(mid_turn.theta_rad, M_PI / 4, 1e-9);
  EXPECT_EQ(plan.driving_at(quarter / 2), 0);
  const Pose mid_drive = plan.pose_at(quarter + profile_time(1000, 500, 800) / 2);
  EXPECT_NEAR(mid_drive.position_mm.y, 500.0, 1e-9);
  EXPECT_EQ(plan.driving_at(quarter + 0.1), 1);
  const Pose end = plan.pose_at(100.0);
  EXPECT_DOUBLE_EQ(end.position_mm.x, 1000.0);
  EXPECT_DOUBLE_EQ(end.position_mm.y, 1000.0);
}

TEST(Motion, TurnsTakeTheShortWayRound) {
  EXPECT_NEAR(angle_between(3.0, -3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(angle_between(-3.0, 3.0), -(2 * M_PI - 6.0), 1e-12);
  EXPECT_NEAR(angle_between(0.0, M_PI), M_PI, 1e-12);
  MotionParams p;
  const MotionPlan plan(p, Pose{{0, 0}, 3.0}, {{-1000, -10}});  // target just past −π: a small turn
  EXPECT_LT(plan.segments()[0].duration_s, 0.5);
}
