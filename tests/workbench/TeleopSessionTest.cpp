// TeleopSession over a fake command link (a MotorController answering at the next poll): the dead-man rule,
// the emergency-stop latch, refusal while a match plays in the workbench, the robot's own refusal, the link
// never reached, lost and reached again; and the teleop script commands on the WorkbenchModel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tests/cli/CliRun.h"
#include "tests/core/TestUtil.h"
#include "workbench/TeleopSession.h"
#include "workbench/WorkbenchModel.h"

namespace eurosim::workbench {
namespace {

using telemetry::Command;

/// A robot behind a link: every request is answered at the next poll (or not at all while silent).
struct FakeRobot {
  std::vector<Command> requests;  ///< every request, in order
  Pose pose{{1000.0, 1000.0}, 0.0};
  int queue_length = 0;
  bool silent = false;
  std::string refuse_motion;  ///< when set: move_to and rotate_to get ok false with this error
  std::vector<std::pair<std::string, double>> actuators;

  std::string answer(const telemetry::Request& r) {
    telemetry::Reply reply;
    reply.id = r.id;
    const bool motion = std::holds_alternative<telemetry::MoveTo>(r.command) || std::holds_alternative<telemetry::RotateTo>(r.command);
    if (motion && !refuse_motion.empty()) {
      reply.ok = false;
      reply.error = refuse_motion;
    } else if (const auto* a = std::get_if<telemetry::SetActuator>(&r.command)) {
      actuators.emplace_back(a->name, a->angle_rad);
    } else if (std::holds_alternative<telemetry::GetState>(r.command)) {
      reply.state = telemetry::MotorState{pose, queue_length > 0, queue_length, actuators};
    }
    return telemetry::encode_reply(reply);
  }
  int count(const char* name) const {
    int n = 0;
    for (const Command& c : requests) n += std::string(telemetry::command_name(c)) == name;
    return n;
  }
  int motions() const { return count("move_to") + count("rotate_to"); }
};

class FakeLink final : public telemetry::CommandLink {
 public:
  explicit FakeLink(FakeRobot& robot) : robot_(robot) {}
  void send(std::int64_t id, std::string request) override {
    const telemetry::DecodedRequest d = telemetry::decode_request(request, FieldSpec{});
    EXPECT_TRUE(d.request.has_value()) << d.error;
    if (!d.request) return;
    robot_.requests.push_back(d.request->command);
    queued_.push_back({id, !robot_.silent, robot_.silent ? "" : robot_.answer(*d.request),
                       robot_.silent ? "no reply from fake within 500 ms" : ""});
  }
  void poll(std::vector<telemetry::LinkReply>& out) override {
    for (telemetry::LinkReply& r : queued_) out.push_back(std::move(r));
    queued_.clear();
  }
  std::string describe() const override { return "fake"; }

 private:
  FakeRobot& robot_;
  std::vector<telemetry::LinkReply> queued_;
};

TeleopSessionOptions options() {
  TeleopSessionOptions o;
  o.limits.field = FieldSpec{};
  return o;
}

/// A session on a fake robot, updated every 10 ms of a fake clock.
struct Driven {
  FakeRobot robot;
  TeleopSession session{std::make_unique<FakeLink>(robot), options(), 0.0};
  double now_s = 0.0;

  void run(double seconds, const telemetry::TeleopInput& input = {}) {
    for (const double until = now_s + seconds; now_s < until - 1e-9;) {
      now_s += 0.01;
      session.set_input(input);
      session.update(now_s);
    }
  }
};

telemetry::TeleopInput held(double forward, double turn = 0.0) {
  telemetry::TeleopInput in;
  in.forward = forward;
  in.turn = turn;
  in.deadman = true;
  return in;
}

TEST(TeleopSession, ItDrivesOnlyWhileTheDeadmanIsHeldAndStopsAtOnceWhenReleased) {
  Driven d;
  d.run(1.0);  // connected, nothing held
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::Connected);
  EXPECT_GT(d.robot.count("get_state"), 10);
  EXPECT_EQ(d.robot.motions(), 0);
  EXPECT_EQ(d.robot.count("stop"), 0);
  telemetry::TeleopInput keys_without_deadman = held(1.0);
  keys_without_deadman.deadman = false;
  d.run(0.5, keys_without_deadman);
  EXPECT_EQ(d.robot.motions(), 0) << "arrow keys alone do not drive";
  d.run(0.2, held(1.0));
  ASSERT_GE(d.robot.count("move_to"), 1);
  EXPECT_TRUE(d.session.holding());
  // One look-ahead (0.25 s) at the map robot's 500 mm/s ahead of the reported pose, heading 0.
  const auto* first = std::get_if<telemetry::MoveTo>(&d.robot.requests[static_cast<std::size_t>(
      std::find_if(d.robot.requests.begin(), d.robot.requests.end(),
                   [](const Command& c) { return std::holds_alternative<telemetry::MoveTo>(c); }) -
      d.robot.requests.begin())]);
  ASSERT_NE(first, nullptr);
  EXPECT_DOUBLE_EQ(first->target_mm.x, 1125.0);
  EXPECT_DOUBLE_EQ(first->target_mm.y, 1000.0);
  // Released: the very next request is a stop, and nothing moves afterwards.
  const std::size_t before = d.robot.requests.size();
  d.run(0.01);
  ASSERT_EQ(d.robot.requests.size(), before + 1);
  EXPECT_TRUE(std::holds_alternative<telemetry::Stop>(d.robot.requests.back()));
  const int motions = d.robot.motions();
  d.run(1.0);
  EXPECT_EQ(d.robot.motions(), motions);
  EXPECT_EQ(d.robot.count("stop"), 1);
  EXPECT_FALSE(d.session.holding());
}

TEST(TeleopSession, AMoveIsSentOnlyWhenTheRobotHasNoneQueued) {
  Driven d;
  d.run(0.1);
  d.robot.queue_length = 1;  // the robot still works on a move
  d.run(0.5, held(1.0));
  EXPECT_EQ(d.robot.motions(), 0);
  d.robot.queue_length = 0;
  d.run(0.1, held(0.0, 1.0));
  EXPECT_GE(d.robot.count("rotate_to"), 1) << "turning on the spot when FORWARD is 0";
}

TEST(TeleopSession, TheEmergencyStopLatchesUntilReset) {
  Driven d;
  d.run(0.1);
  d.run(0.2, held(1.0));
  const int moves = d.robot.motions();
  ASSERT_GT(moves, 0);
  d.session.estop();
  d.run(0.01, held(1.0));
  EXPECT_TRUE(std::holds_alternative<telemetry::Stop>(d.robot.requests.back())) << "the stop goes at once";
  EXPECT_TRUE(d.session.estopped());
  d.run(1.0, held(1.0));  // held on: nothing moves while latched
  EXPECT_EQ(d.robot.motions(), moves);
  EXPECT_EQ(d.session.not_driving_reason(), "emergency stop latched: Reset to drive again");
  EXPECT_FALSE(d.session.set_actuator("arm", 1.0).empty()) << "no actuator while latched";
  d.session.reset_estop();
  d.run(0.2, held(1.0));
  EXPECT_GT(d.robot.motions(), moves);
  // The e-stop as a key (input.estop) latches the same way.
  telemetry::TeleopInput key = held(1.0);
  key.estop = true;
  d.run(0.01, key);
  EXPECT_TRUE(d.session.estopped());
}

TEST(TeleopSession, AMatchPlayingInTheWorkbenchRefusesDrivingAndSaysWhy) {
  Driven d;
  d.run(0.1);
  d.session.set_refusal("a match is playing in the workbench (Match tab): pause it to drive by hand");
  d.run(1.0, held(1.0));
  EXPECT_EQ(d.robot.motions(), 0);
  EXPECT_EQ(d.robot.count("stop"), 0) << "nothing was driven, so nothing to stop";
  EXPECT_EQ(d.session.not_driving_reason(), "a match is playing in the workbench (Match tab): pause it to drive by hand");
  EXPECT_NE(d.session.set_actuator("arm", 1.0).find("a match is playing"), std::string::npos);
  // A match started while driving stops the robot.
  d.session.set_refusal("");
  d.run(0.2, held(1.0));
  ASSERT_GT(d.robot.motions(), 0);
  d.session.set_refusal("a match is playing");
  d.run(0.02, held(1.0));
  EXPECT_TRUE(std::holds_alternative<telemetry::Stop>(d.robot.requests.back()));
}

TEST(TeleopSession, TheRobotsRefusalIsShownAndNotRepeatedUntilTheDeadmanIsLetGo) {
  Driven d;
  d.robot.refuse_motion = "autonomous: the robot plays a match and takes no motion commands";
  d.run(0.1);
  d.run(1.0, held(1.0));
  EXPECT_EQ(d.robot.motions(), 1);
  EXPECT_EQ(d.session.robot_message(), "move_to refused: autonomous: the robot plays a match and takes no motion commands");
  EXPECT_NE(d.session.not_driving_reason().find("the robot refused"), std::string::npos);
  d.run(0.1);  // let go, hold again: one more try
  d.run(0.2, held(1.0));
  EXPECT_EQ(d.robot.motions(), 2);
}

TEST(TeleopSession, ASilentRobotIsNeverReachedThenLostAndReachedAgain) {
  Driven d;
  d.robot.silent = true;
  d.run(1.0);
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::Connecting);
  d.run(1.1);
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::NotReached);
  EXPECT_EQ(d.session.status_line(), "never reached the robot at fake within 2 s (no reply from fake within 500 ms); still trying");
  d.run(1.0, held(1.0));
  EXPECT_EQ(d.robot.motions(), 0);
  d.robot.silent = false;  // the robot starts: the next poll reaches it
  d.run(0.1);
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::Connected);
  EXPECT_EQ(d.session.status_line(), "connected to fake");
  d.robot.silent = true;
  d.run(3.1);
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::Lost);
  EXPECT_EQ(d.session.status_line(), "lost the robot at fake: no answer for 3 s (no reply from fake within 500 ms); reconnecting");
  d.robot.silent = false;
  d.run(0.1);
  EXPECT_EQ(d.session.phase(), TeleopSession::Phase::Connected);
}

TEST(TeleopSession, ActuatorsAreSetAndReported) {
  Driven d;
  d.run(0.1);
  EXPECT_EQ(d.session.set_actuator("gripper", kActuatorOnRad), "");
  d.run(0.2);
  EXPECT_EQ(d.robot.count("set_actuator"), 1);
  ASSERT_TRUE(d.session.robot().has_value());
  ASSERT_EQ(d.session.robot()->actuators.size(), 1u);
  EXPECT_EQ(d.session.robot()->actuators[0].first, "gripper");
  EXPECT_NEAR(d.session.robot()->actuators[0].second, kActuatorOnRad, 1e-9);
}

// ---- The script commands on the model --------------------------------------------------------------------------

struct ModelWithFakeRobot {
  FakeRobot robot;
  WorkbenchModel model{test::eurobot2015(), ""};
  ModelWithFakeRobot() {
    model.set_teleop_connector([this](const std::string& endpoint, std::string& error) -> std::unique_ptr<telemetry::CommandLink> {
      if (endpoint == "bad") {
        error = "bad: Invalid argument";
        return nullptr;
      }
      return std::make_unique<FakeLink>(robot);
    });
  }
};

TEST(TeleopScript, TheCommandsDriveStopAndRefuseWithClearMessages) {
  ModelWithFakeRobot m;
  EXPECT_EQ(m.model.command("teleop-hold 1 0 0.1"), "teleop-hold: not connected (teleop-connect ENDPOINT first)");
  EXPECT_EQ(m.model.command("teleop-connect bad"), "teleop: cannot connect to bad: bad: Invalid argument");
  ASSERT_EQ(m.model.command("teleop-connect tcp://127.0.0.1:5557"), "");
  EXPECT_EQ(m.model.command("teleop-hold 2 0 0.1"), "FORWARD: expected a number in -1..1, got 2");
  EXPECT_EQ(m.model.command("teleop-hold 1 0 0.2"), "");
  EXPECT_GE(m.robot.count("move_to"), 1);
  // It let go at its end: a stop after the last move.
  const auto last = [&](const char* name) {
    for (std::size_t i = m.robot.requests.size(); i-- > 0;) {
      if (std::string(telemetry::command_name(m.robot.requests[i])) == name) return static_cast<int>(i);
    }
    return -1;
  };
  EXPECT_GT(last("stop"), last("move_to"));
  EXPECT_EQ(m.model.command("teleop-estop"), "");
  EXPECT_EQ(m.model.command("teleop-hold 1 0 0.1"), "teleop-hold: not driving: emergency stop latched: Reset to drive again");
  EXPECT_EQ(m.model.command("teleop-reset"), "");
  EXPECT_EQ(m.model.command("teleop-actuator arm 1.5"), "");
  EXPECT_EQ(m.robot.count("set_actuator"), 1);
  // A match playing in the workbench: refused, nothing sent.
  const int motions = m.robot.motions();
  ASSERT_EQ(m.model.command("playing on"), "");
  EXPECT_EQ(m.model.command("teleop-hold 1 0 0.1"),
            "teleop-hold: not driving: a match is playing in the workbench (Match tab): pause it to drive by hand");
  EXPECT_EQ(m.robot.motions(), motions);
  ASSERT_EQ(m.model.command("playing off"), "");
  // The robot's own refusal.
  m.robot.refuse_motion = "autonomous: the robot plays a match and takes no motion commands";
  EXPECT_EQ(m.model.command("teleop-hold 1 0 0.1"),
            "teleop-hold: move_to refused: autonomous: the robot plays a match and takes no motion commands");
  EXPECT_EQ(m.model.command("teleop-disconnect"), "");
  EXPECT_EQ(m.model.teleop(), nullptr);
}

// ---- eurosim gui's teleop keys ---------------------------------------------------------------------------------

TEST(TeleopCli, GuiKeysGoTogetherAndABadKeyFileIsExitTwoBeforeAnyWindow) {
  const test::CliRun one = test::run_eurosim("gui --client-key /nonexistent/client.secret --screenshot out.png");
  if (one.err.find("this build has no GUI") != std::string::npos) GTEST_SKIP() << "-DEUROSIM_GUI=OFF: no window, no teleop section";
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_NE(one.err.find("--client-key and --server-public-key go together"), std::string::npos) << one.err;
  const test::CliRun bad =
      test::run_eurosim("gui --client-key /nonexistent/client.secret --server-public-key /nonexistent/server.public --screenshot out.png");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/nonexistent/client.secret: cannot open"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace eurosim::workbench
