// The workbench's teleop (TeleopSession) through net's ZeroMQ command link to an in-process RobotEmulator on
// loopback: the emulator moves only while the dead-man is held and never faster than the map robot may, an
// autonomous emulator's refusal comes through, a robot that is not there is "never reached" without
// blocking, one started later is reached, and one restarted is "lost" and then reached again.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "net/CommandLinkThread.h"
#include "tests/net/ChildProcess.h"
#include "tests/net/NetTestUtil.h"
#include "workbench/TeleopSession.h"

namespace eurosim::test {
namespace {

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::unique_ptr<workbench::TeleopSession> teleop_to(const std::string& endpoint, double connect_timeout_s = 2.0,
                                                    std::optional<net::ClientCurve> curve = std::nullopt) {
  net::CommandClientOptions o = client_to(endpoint, 300);
  o.curve = std::move(curve);
  std::string error;
  std::unique_ptr<telemetry::CommandLink> link = net::connect_command_link(o, error);
  EXPECT_NE(link, nullptr) << error;
  if (!link) return nullptr;
  workbench::TeleopSessionOptions s;
  s.limits = workbench::teleop_limits_for(field_map());
  s.connect_timeout_s = connect_timeout_s;
  s.lost_after_s = 0.5;
  return std::make_unique<workbench::TeleopSession>(std::move(link), s, steady_s());
}

/// Updates `t` until the robot answered get_state (false after 5 s: an upper bound against hangs).
bool reaches(workbench::TeleopSession& t) {
  return wait_until([&] {
    t.update(steady_s());
    return t.phase() == workbench::TeleopSession::Phase::Connected && t.robot().has_value();
  }, 5.0);
}

/// Updates `t` every 5 ms for `seconds` with `input` held, as the window does once per frame.
void drive(workbench::TeleopSession& t, double seconds, const telemetry::TeleopInput& input = {}) {
  for (const double until = steady_s() + seconds; steady_s() < until;) {
    t.set_input(input);
    t.update(steady_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

TEST(TeleopLink, TheEmulatorMovesOnlyWhileTheDeadmanIsHeldAndNeverBeyondItsSpeedLimit) {
  net::EmulatorOptions eo = loopback_emulator(100.0);
  eo.keep_log = true;
  net::RobotEmulator robot(field_map(), eo);
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  std::unique_ptr<workbench::TeleopSession> t = teleop_to(robot.command_endpoint());
  ASSERT_NE(t, nullptr);
  ASSERT_TRUE(reaches(*t)) << t->status_line();
  const Pose start = robot.pose();
  // Arrow key alone, no dead-man: nothing moves.
  telemetry::TeleopInput keys;
  keys.forward = 1.0;
  drive(*t, 0.3, keys);
  EXPECT_NEAR(robot.pose().position_mm.x, start.position_mm.x, 1e-6);
  EXPECT_EQ(t->sent("move_to"), 0);
  // Held for a second: it drives ahead.
  keys.deadman = true;
  drive(*t, 1.0, keys);
  const Pose at_release = robot.pose();
  EXPECT_GT(std::hypot(at_release.position_mm.x - start.position_mm.x, at_release.position_mm.y - start.position_mm.y), 100.0);
  // Released: stopped at once, and it stays.
  drive(*t, 0.1);
  const Pose stopped = robot.pose();
  drive(*t, 0.5);
  EXPECT_NEAR(robot.pose().position_mm.x, stopped.position_mm.x, 0.5);
  EXPECT_NEAR(robot.pose().position_mm.y, stopped.position_mm.y, 0.5);
  EXPECT_LT(std::hypot(stopped.position_mm.x - at_release.position_mm.x, stopped.position_mm.y - at_release.position_mm.y),
            500.0 * 0.25 + 1.0) << "it runs on by one look-ahead step at most";
  EXPECT_EQ(t->sent("stop"), 1);
  robot.stop();
  // The true poses, 100 a second: never faster than the map robot's top speed.
  const std::vector<net::TruePose> log = robot.true_log();
  ASSERT_GT(log.size(), 100u);
  double fastest = 0.0;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const double dt = log[i].t_s - log[i - 1].t_s;
    if (dt <= 0) continue;
    fastest = std::max(fastest, std::hypot(log[i].pose.position_mm.x - log[i - 1].pose.position_mm.x,
                                           log[i].pose.position_mm.y - log[i - 1].pose.position_mm.y) / dt);
  }
  EXPECT_GT(fastest, 50.0);
  EXPECT_LE(fastest, field_map().robots.front().max_speed_mm_s * 1.001);
}

TEST(TeleopLink, AnAutonomousRobotRefusesAndTheSessionSaysSo) {
  net::EmulatorOptions eo = loopback_emulator(50.0);
  eo.autonomous = true;
  net::RobotEmulator robot(field_map(), eo);
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  std::unique_ptr<workbench::TeleopSession> t = teleop_to(robot.command_endpoint());
  ASSERT_NE(t, nullptr);
  ASSERT_TRUE(reaches(*t)) << t->status_line();
  telemetry::TeleopInput keys;
  keys.forward = 1.0;
  keys.deadman = true;
  drive(*t, 0.3, keys);
  EXPECT_EQ(t->robot_message(), "move_to refused: autonomous: the robot plays a match and takes no motion commands");
  EXPECT_EQ(t->sent("move_to"), 1);
  robot.stop();
}

TEST(TeleopLink, NobodyListeningIsNeverReachedWithoutBlockingAndARobotStartedOrRestartedThereIsReached) {
  // An ipc endpoint: nobody listens there, and unlike a loopback port it cannot be taken meanwhile by a
  // connection's own ephemeral port.
  const std::string endpoint = "ipc://" + temp_path("teleop_link.ipc");
  std::string error;
  std::unique_ptr<workbench::TeleopSession> t = teleop_to(endpoint, 0.4);
  ASSERT_NE(t, nullptr);
  t->update(steady_s());  // get_state leaves
  t->update(steady_s());  // returns at once, the request still waiting for its reply
  EXPECT_FALSE(t->idle());
  EXPECT_EQ(t->phase(), workbench::TeleopSession::Phase::Connecting);
  drive(*t, 0.6);
  EXPECT_EQ(t->phase(), workbench::TeleopSession::Phase::NotReached);
  EXPECT_EQ(t->status_line().rfind("never reached the robot at " + endpoint + " within 0.4 s (no reply from ", 0), 0u)
      << t->status_line();
  // A robot comes up on that endpoint: the next request reaches it.
  net::EmulatorOptions eo = loopback_emulator();
  eo.commands.endpoint = endpoint;
  net::RobotEmulator second(field_map(), eo);
  ASSERT_TRUE(second.start(error)) << error;
  EXPECT_TRUE(reaches(*t)) << t->status_line();
  // It goes away: lost (after 0.5 s here); it comes back on the same endpoint: reached again.
  second.stop();
  drive(*t, 0.8);
  EXPECT_EQ(t->phase(), workbench::TeleopSession::Phase::Lost);
  EXPECT_EQ(t->status_line().rfind("lost the robot at " + endpoint + ": no answer for ", 0), 0u) << t->status_line();
  net::RobotEmulator third(field_map(), eo);
  ASSERT_TRUE(third.start(error)) << error;
  EXPECT_TRUE(reaches(*t)) << t->status_line();
  third.stop();
}

TEST(TeleopLink, WithCurveKeysTheRightClientDrivesAndAStrangerIsNeverReached) {
  const net::KeyPair server = *net::generate_key_pair();
  const net::KeyPair client = *net::generate_key_pair();
  const net::KeyPair stranger = *net::generate_key_pair();
  net::EmulatorOptions eo = loopback_emulator();
  eo.commands.curve = net::ServerCurve{server.secret_z85, {client.public_z85}};
  net::RobotEmulator robot(field_map(), eo);
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  std::unique_ptr<workbench::TeleopSession> ours =
      teleop_to(robot.command_endpoint(), 2.0, net::ClientCurve{client.secret_z85, server.public_z85});
  std::unique_ptr<workbench::TeleopSession> theirs =
      teleop_to(robot.command_endpoint(), 0.4, net::ClientCurve{stranger.secret_z85, server.public_z85});
  ASSERT_TRUE(ours && theirs);
  EXPECT_EQ(ours->endpoint(), robot.command_endpoint() + " (CURVE)");
  ASSERT_TRUE(reaches(*ours)) << ours->status_line();
  telemetry::TeleopInput keys;
  keys.forward = 1.0;
  keys.deadman = true;
  const Pose start = robot.pose();
  drive(*ours, 0.4, keys);
  drive(*theirs, 0.6, keys);
  EXPECT_GT(std::abs(robot.pose().position_mm.x - start.position_mm.x), 20.0);
  EXPECT_EQ(theirs->phase(), workbench::TeleopSession::Phase::NotReached) << theirs->status_line();
  EXPECT_EQ(theirs->sent("move_to"), 0);
  robot.stop();
}

}  // namespace
}  // namespace eurosim::test
