// The hand-driving controller (core/telemetry/Teleop.h): what reaches the wire for each input, and the
// teleop script's lines.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "core/telemetry/Teleop.h"

using namespace eurosim;
using namespace eurosim::telemetry;

namespace {

TeleopLimits limits() {
  TeleopLimits l;
  l.max_speed_mm_s = 400.0;
  l.max_turn_rad_s = 2.0;
  l.lookahead_s = 0.25;
  l.field = {3000.0, 2000.0};
  l.margin_mm = 150.0;
  return l;
}

TeleopRobotState at(double x, double y, double theta, int queued = 0) {
  TeleopRobotState s;
  s.pose = {{x, y}, theta};
  s.queue_length = queued;
  return s;
}

TeleopInput held(double forward, double turn = 0.0) {
  TeleopInput in;
  in.forward = forward;
  in.turn = turn;
  in.deadman = true;
  return in;
}

}  // namespace

TEST(Teleop, NothingMovesWithoutTheDeadman) {
  TeleopController c(limits());
  TeleopInput keys;
  keys.forward = 1.0;  // the key is pressed, the dead-man is not
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(c.step(keys, at(500, 500, 0)).empty());
  EXPECT_FALSE(c.commanding());
}

TEST(Teleop, AStepIsOneLookaheadAtTopSpeedAndReleasingStopsOnce) {
  TeleopController c(limits());
  const std::vector<Command> first = c.step(held(1.0), at(500, 500, 0));
  ASSERT_EQ(first.size(), 1u);
  const auto* move = std::get_if<MoveTo>(&first[0]);
  ASSERT_NE(move, nullptr);
  EXPECT_DOUBLE_EQ(move->target_mm.x, 500 + 400 * 0.25);
  EXPECT_DOUBLE_EQ(move->target_mm.y, 500);
  // Half a key: half the step; backwards: behind the robot.
  TeleopController half(limits());
  EXPECT_DOUBLE_EQ(std::get<MoveTo>(half.step(held(-0.5), at(500, 500, 0))[0]).target_mm.x, 500 - 50);
  // While a move is queued, nothing more is sent.
  EXPECT_TRUE(c.step(held(1.0), at(520, 500, 0, 1)).empty());
  // Released: one stop, then silence.
  const std::vector<Command> released = c.step({}, at(540, 500, 0));
  ASSERT_EQ(released.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Stop>(released[0]));
  EXPECT_TRUE(c.step({}, at(540, 500, 0)).empty());
}

TEST(Teleop, TargetsStayInsideTheFieldAndTurnsUseTheTurnLimit) {
  TeleopController c(limits());
  const MoveTo m = std::get<MoveTo>(c.step(held(1.0), at(2900, 1000, 0))[0]);
  EXPECT_DOUBLE_EQ(m.target_mm.x, 3000 - 150);
  // At the border already: nothing to send.
  TeleopController edge(limits());
  EXPECT_TRUE(edge.step(held(1.0), at(2850, 1000, 0)).empty());
  TeleopController turn(limits());
  const RotateTo r = std::get<RotateTo>(turn.step(held(0.0, -1.0), at(500, 500, 1.0))[0]);
  EXPECT_DOUBLE_EQ(r.theta_rad, 1.0 - 2.0 * 0.25);
}

TEST(Teleop, EmergencyStopLatchesUntilReset) {
  TeleopController c(limits());
  ASSERT_EQ(c.step(held(1.0), at(500, 500, 0)).size(), 1u);
  TeleopInput estop = held(1.0);
  estop.estop = true;
  const std::vector<Command> stopped = c.step(estop, at(510, 500, 0));
  ASSERT_EQ(stopped.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Stop>(stopped[0]));
  EXPECT_TRUE(c.estopped());
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(c.step(held(1.0), at(510, 500, 0)).empty());
  c.reset_estop();
  EXPECT_EQ(c.step(held(1.0), at(510, 500, 0)).size(), 1u);
}

TEST(Teleop, ScriptLinesParseAndBadOnesSayWhy) {
  std::string error;
  const auto drive = parse_teleop_line("drive 0.5 -1 2.5", error);
  ASSERT_TRUE(drive) << error;
  EXPECT_EQ(drive->kind, TeleopLine::Kind::Drive);
  EXPECT_DOUBLE_EQ(drive->forward, 0.5);
  EXPECT_DOUBLE_EQ(drive->turn, -1.0);
  EXPECT_DOUBLE_EQ(drive->seconds, 2.5);
  EXPECT_EQ(parse_teleop_line("  # a comment", error)->kind, TeleopLine::Kind::Nothing);
  EXPECT_EQ(parse_teleop_line("", error)->kind, TeleopLine::Kind::Nothing);
  EXPECT_EQ(parse_teleop_line("actuator arm 0.25", error)->name, "arm");
  const auto expect_error = [](const char* line, const std::string& what) {
    std::string e;
    EXPECT_FALSE(parse_teleop_line(line, e)) << line;
    EXPECT_NE(e.find(what), std::string::npos) << line << " -> " << e;
  };
  expect_error("drive 2 0 1", "drive: FORWARD: expected a number in -1..1, got \"2\"");
  expect_error("drive 1 0 nan", "drive: SECONDS: expected a number in 0..600, got \"nan\"");
  expect_error("drive 1 0", "drive: missing SECONDS");
  expect_error("wait 1 2", "wait: unexpected \"2\" after the arguments");
  expect_error("fly\x1b[2J", "unknown command \"fly\\x1b[2J\"");
  expect_error("actuator a\x01 1", "actuator: NAME: expected 1..64 bytes of text");
}
