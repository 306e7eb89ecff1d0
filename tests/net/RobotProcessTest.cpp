// The real `eurosim robot` and `eurosim live` binaries as child processes: endpoints read from the robot's
// output, a command round trip, SIGTERM for a clean shutdown, the live view's exit codes and recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/net/ChildProcess.h"
#include "tests/net/NetTestUtil.h"
#include "net/TelemetrySubscriber.h"
#include "core/telemetry/Recording.h"

namespace eurosim::test {
namespace {

TEST(RobotProcess, ServesCommandsPublishesAndShutsDownCleanlyOnSigterm) {
  const std::string log = temp_path("robot_log");
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "50",
               "--log", log});
  const std::string telemetry_endpoint = endpoint_in(robot.line());
  const std::string command_endpoint = endpoint_in(robot.line());
  ASSERT_FALSE(telemetry_endpoint.empty());
  ASSERT_FALSE(command_endpoint.empty());

  net::SubscriberOptions so;
  so.endpoint = telemetry_endpoint;
  std::string error;
  auto sub = net::TelemetrySubscriber::start(so, error);
  ASSERT_NE(sub, nullptr) << error;
  std::vector<net::ReceivedFrame> frames;
  ASSERT_TRUE(wait_until([&] { return sub->drain(frames) > 0 || !frames.empty(); }));
  net::CommandClient client(client_to(command_endpoint));
  ASSERT_TRUE(send(client, telemetry::MoveTo{{800.0, 1200.0}}));
  ASSERT_TRUE(wait_until([&] {
    const auto r = send(client, telemetry::GetState{});
    return r && r->state && !r->state->driving && distance(r->state->pose.position_mm, {800.0, 1200.0}) < 1.0;
  }));

  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
  sub->stop();
  std::ifstream in(log);
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("time_s x_mm y_mm theta_rad"), std::string::npos);
  double t = 0, x = 0, y = 0, theta = 0, last_x = 0, last_y = 0;
  int lines = 0;
  while (in >> t >> x >> y >> theta) {
    last_x = x;
    last_y = y;
    ++lines;
  }
  EXPECT_GT(lines, 10);
  EXPECT_LT(distance({last_x, last_y}, {800.0, 1200.0}), 1.0);
  std::filesystem::remove(log);
}

TEST(RobotProcess, LiveExitCodesAndRecording) {
  // Nobody publishes: never connected.
  Child nobody({"live", "--endpoint", "tcp://127.0.0.1:1", "--duration", "1.5", "--json"});
  EXPECT_EQ(nobody.wait(), 3);

  // An autonomous robot for a while, then it is killed: connection lost, and the recording has the frames.
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "20",
               "--autonomous"});
  const std::string endpoint = endpoint_in(robot.line());
  ASSERT_FALSE(endpoint.empty());
  const std::string record = temp_path("live_record");
  Child live({"live", "--endpoint", endpoint, "--duration", "6", "--record", record, "--json"});
  std::string first_status = live.line();
  EXPECT_NE(first_status.find("\"status\""), std::string::npos) << first_status;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  robot.signal(SIGKILL);  // no clean shutdown: the viewer just stops hearing from it
  robot.wait();
  EXPECT_EQ(live.wait(), 4);
  const telemetry::RecordingContents rec = telemetry::read_recording(record);
  ASSERT_TRUE(rec.ok) << rec.error;
  EXPECT_GT(rec.frames.size(), 20u);
  bool has_match = false, has_score = false;
  for (const auto& f : rec.frames) {
    has_match = has_match || f.frame.topic == "match";
    has_score = has_score || f.frame.topic == "score";
  }
  EXPECT_TRUE(has_match) << "an autonomous robot publishes the match";
  EXPECT_TRUE(has_score) << "and its score per rule (again every second, for viewers that joined late)";
  std::filesystem::remove(record);
}

TEST(RobotProcess, KillingTheRecorderMidStreamKeepsEveryCompleteLine) {
  // A fast autonomous robot, a recording viewer killed with SIGKILL while frames pour in: the file reads
  // back up to its last complete line, every frame in it decodes, and a cut last line is reported as such.
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "500",
               "--autonomous"});
  const std::string endpoint = endpoint_in(robot.line());
  ASSERT_FALSE(endpoint.empty());
  const std::string record = temp_path("killed_record");
  Child live({"live", "--endpoint", endpoint, "--record", record, "--json"});
  ASSERT_TRUE(wait_until([&] {
    std::error_code ec;
    return std::filesystem::file_size(record, ec) > 200'000 && !ec;
  }));
  live.signal(SIGKILL);
  EXPECT_EQ(live.wait(), 128 + SIGKILL);
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);

  std::string text, why;
  ASSERT_TRUE(read_whole_file(record, text, why)) << why;
  const std::size_t complete_lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  const telemetry::RecordingContents rec = telemetry::read_recording(record);
  ASSERT_TRUE(rec.ok) << rec.error;
  EXPECT_EQ(rec.frames.size(), complete_lines - 1);  // every complete line after the header, none lost
  EXPECT_GT(rec.frames.size(), 300u);
  EXPECT_EQ(rec.truncated.empty(), text.back() == '\n') << rec.truncated;
  for (const telemetry::RecordedFrame& f : rec.frames) {
    const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, FieldSpec{});
    ASSERT_TRUE(d.message) << d.error;
  }
  std::filesystem::remove(record);
}

TEST(RobotProcess, AGreenRobotPublishesTableCoordinatesAndItsColour) {
  // The emulator plays green (the engine's mirror image): its telemetry is in table coordinates, on the green
  // side, and its match messages say green; a viewer expecting yellow reports the robot's colour.
  Child robot({"robot", "--team", "green", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort,
               "--rate", "50", "--autonomous"});
  const std::string endpoint = endpoint_in(robot.line());
  ASSERT_FALSE(endpoint.empty());
  net::SubscriberOptions so;
  so.endpoint = endpoint;
  std::string error;
  auto sub = net::TelemetrySubscriber::start(so, error);
  ASSERT_NE(sub, nullptr) << error;
  std::optional<Pose> ours;
  std::string team;
  std::vector<net::ReceivedFrame> frames;
  ASSERT_TRUE(wait_until([&] {
    frames.clear();
    sub->drain(frames);
    for (const net::ReceivedFrame& f : frames) {
      const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, FieldSpec{});
      if (!d.message) continue;
      if (const auto* p = std::get_if<telemetry::PoseMsg>(&*d.message); p && p->robot == "main") ours = p->pose;
      if (const auto* m = std::get_if<telemetry::MatchMsg>(&*d.message)) team = m->team;
    }
    return ours.has_value() && !team.empty();
  }));
  sub->stop();
  EXPECT_GT(ours->position_mm.x, 2000.0) << "the green start is on the right";
  EXPECT_EQ(team, "green");
  Child live({"live", "--endpoint", endpoint, "--duration", "1.5", "--json"});
  std::string summary, line;
  while (!(line = live.line()).empty()) summary = line;
  EXPECT_EQ(live.wait(), 0);
  EXPECT_NE(summary.find("\"team\":\"yellow\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"robot_team\":\"green\""), std::string::npos) << summary;
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
}

}  // namespace
}  // namespace eurosim::test
