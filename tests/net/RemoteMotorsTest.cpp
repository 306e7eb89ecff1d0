// The same AI on real drives: a Match whose motors are the emulated robot's MotorController over loopback,
// stepped in real time, picks what the simulation picks and ends where the robot really is.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/net/NetTestUtil.h"
#include "net/RemoteMotors.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"

namespace eurosim::test {
namespace {

TEST(RemoteMotors, TheMatchDrivesTheEmulatedRobotInRealTime) {
  net::RobotEmulator robot(field_map(), loopback_emulator());
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  // The shipped policy plans the first pick (5.4 s in simulation) even in a short match.
  const learn::PolicyLoadResult policy = learn::load_policy_file(EUROSIM_DEFAULT_POLICY);
  ASSERT_TRUE(policy.ok());
  match::MatchConfig c;
  c.policy = {&policy.policy->q, policy.policy->features};
  c.duration_s = 7.0;
  auto motors = std::make_shared<net::RemoteMotors>(client_to(robot.command_endpoint()), field_map().field);
  c.motors = motors;
  match::NavMeshNavigatorFactory navigators;
  match::Match m(field_map(), c, std::ref(navigators));
  const auto start = std::chrono::steady_clock::now();
  for (int k = 1; !m.finished(); ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(k * c.tick_s));
    m.step();
  }
  int actions = 0;
  for (const match::MatchEvent& e : m.events()) {
    EXPECT_NE(e.kind, "motors") << e.detail;  // never lost contact, never refused
    actions += e.kind == "pick" || e.kind == "carpet" || e.kind == "flip";  // an action done on the board
  }
  EXPECT_GE(actions, 1);
  // The match's last pose is what the robot reported: where the emulated robot really is (it was stopped).
  const Pose truth = robot.pose();
  EXPECT_LT(distance(m.record().back().ours.pose.position_mm, truth.position_mm), 5.0);
  double farthest = 0.0;  // it drove: the poses the robot reported went well away from the start
  for (const match::TickRecord& r : m.record()) farthest = std::max(farthest, distance(r.ours.pose.position_mm, field_map().robots[0].start.position_mm));
  EXPECT_GT(farthest, 300.0);
}

TEST(RemoteMotors, AnUnreachableRobotIsReportedNotFatal) {
  net::CommandClientOptions o;
  o.endpoint = "tcp://127.0.0.1:1";  // nothing listens there
  o.timeout_ms = 50;
  net::RemoteMotors motors(o, field_map().field);
  Pose p;
  bool moving = true;
  EXPECT_FALSE(motors.poll(p, moving));
  EXPECT_NE(motors.error().find("tcp://127.0.0.1:1"), std::string::npos) << motors.error();
  EXPECT_FALSE(motors.drive({{500.0, 500.0}}));
}

}  // namespace
}  // namespace eurosim::test
