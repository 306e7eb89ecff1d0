// The emulated MotorController without sockets: queued moves run back to back with the motion model.
#include <gtest/gtest.h>

#include <cmath>

#include "net/EmulatedMotors.h"

namespace eurosim::net {
namespace {

const motion::MotionParams kParams{};
const Pose kStart{{500.0, 500.0}, 0.0};

telemetry::Request req(telemetry::Command c) { return {7, std::move(c)}; }

TEST(EmulatedMotors, MoveToRotatesThenDrivesAndArrivesAfterThePlannedTime) {
  EmulatedMotors m(kParams, kStart);
  const telemetry::Reply r = m.handle(req(telemetry::MoveTo{{500.0, 1500.0}}), 0.0);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.id, 7);
  const double t = motion::travel_time(kParams, kStart, {{500.0, 1500.0}});
  m.advance_to(t * 0.5);
  EXPECT_TRUE(m.driving());
  EXPECT_NEAR(m.pose().theta_rad, M_PI / 2, 1e-9);  // the rotation is over, it drives
  m.advance_to(t + 1e-6);
  EXPECT_FALSE(m.driving());
  EXPECT_NEAR(m.pose().position_mm.y, 1500.0, 1e-6);
}

TEST(EmulatedMotors, QueuedTargetsChainWithoutGapsAndStopClearsTheQueue) {
  EmulatedMotors m(kParams, kStart);
  m.handle(req(telemetry::MoveTo{{1500.0, 500.0}}), 0.0);
  m.handle(req(telemetry::MoveTo{{1500.0, 1500.0}}), 0.0);
  EXPECT_EQ(m.queue_length(), 1);
  const double first = motion::travel_time(kParams, kStart, {{1500.0, 500.0}});
  const double second = motion::travel_time(kParams, {{1500.0, 500.0}, 0.0}, {{1500.0, 1500.0}});
  m.advance_to(first + second + 1e-6);  // looked at only once: the second move still started at `first`
  EXPECT_NEAR(m.pose().position_mm.y, 1500.0, 1e-6);
  m.handle(req(telemetry::MoveTo{{500.0, 1500.0}}), 100.0);
  m.handle(req(telemetry::MoveTo{{500.0, 500.0}}), 100.0);
  m.advance_to(101.0);
  const Pose halted = m.handle(req(telemetry::Stop{}), 101.0).ok ? m.pose() : Pose{};
  EXPECT_FALSE(m.driving());
  EXPECT_EQ(m.queue_length(), 0);
  m.advance_to(200.0);
  EXPECT_EQ(m.pose().position_mm, halted.position_mm);
}

TEST(EmulatedMotors, RotateToTurnsOnTheSpotTheShortWay) {
  EmulatedMotors m(kParams, kStart);
  m.handle(req(telemetry::RotateTo{-M_PI / 2}), 0.0);
  m.advance_to(0.05);
  EXPECT_LT(m.pose().theta_rad, 0.0);
  m.advance_to(10.0);
  EXPECT_NEAR(m.pose().theta_rad, -M_PI / 2, 1e-9);
  EXPECT_EQ(m.pose().position_mm, kStart.position_mm);
}

TEST(EmulatedMotors, ActuatorsAndGetState) {
  EmulatedMotors m(kParams, kStart);
  m.handle(req(telemetry::SetActuator{"gripper", 0.8}), 0.0);
  m.handle(req(telemetry::SetActuator{"gripper", 0.4}), 0.0);
  const telemetry::Reply r = m.handle(req(telemetry::GetState{}), 0.0);
  ASSERT_TRUE(r.state.has_value());
  ASSERT_EQ(r.state->actuators.size(), 1u);
  EXPECT_DOUBLE_EQ(r.state->actuators[0].second, 0.4);
  EXPECT_EQ(r.state->pose.position_mm, kStart.position_mm);
}

TEST(EmulatedMotors, TheQueueAndTheActuatorsAreBoundedWithARefusal) {
  EmulatedMotors m(kParams, kStart);
  // The first move starts at once (it leaves the queue), then kMaxMotionQueue more are queued.
  for (int i = 0; i <= telemetry::kMaxMotionQueue; ++i) {
    ASSERT_TRUE(m.handle(req(telemetry::MoveTo{{1500.0 - (i % 2) * 1000.0, 500.0}}), 0.0).ok) << i;
  }
  EXPECT_EQ(m.queue_length(), telemetry::kMaxMotionQueue);
  const telemetry::Reply full = m.handle(req(telemetry::RotateTo{1.0}), 0.0);
  EXPECT_FALSE(full.ok);
  EXPECT_EQ(full.id, 7);
  EXPECT_EQ(full.error, "rotate_to: queue full (1000 moves queued, at most 1000; send stop or wait)");
  EXPECT_EQ(m.queue_length(), telemetry::kMaxMotionQueue);
  EXPECT_TRUE(m.handle(req(telemetry::Stop{}), 0.0).ok);  // stop always works, and makes room
  EXPECT_TRUE(m.handle(req(telemetry::MoveTo{{900.0, 900.0}}), 0.0).ok);
  for (std::size_t i = 0; i < telemetry::kMaxActuators; ++i) {
    ASSERT_TRUE(m.handle(req(telemetry::SetActuator{"a" + std::to_string(i), 0.1}), 0.0).ok);
  }
  const telemetry::Reply more = m.handle(req(telemetry::SetActuator{"one more", 0.1}), 0.0);
  EXPECT_FALSE(more.ok);
  EXPECT_EQ(more.error, "set_actuator: name: \"one more\" would be actuator 33; this robot has at most 32");
  EXPECT_TRUE(m.handle(req(telemetry::SetActuator{"a0", 0.9}), 0.0).ok);  // a known one still moves
  EXPECT_EQ(m.actuator("a0"), 0.9);
}

}  // namespace
}  // namespace eurosim::net
