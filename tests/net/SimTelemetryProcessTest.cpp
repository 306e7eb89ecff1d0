// `eurosim sim --robot --telemetry`: the match played on the host against `eurosim robot`, published as it
// plays, recorded by `eurosim live --record` and replayed; and the flag's bad endpoints.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "tests/net/ChildProcess.h"
#include "tests/net/NetTestUtil.h"
#include "tests/workbench/ReplayCompare.h"
#include "core/telemetry/Recording.h"
#include "workbench/LiveView.h"

namespace eurosim::test {
namespace {

/// Every output line of `child` until it closes its output (so that it never blocks on a full pipe).
std::string rest_of_output(Child& child) {
  std::string out, line;
  while (!(line = child.line()).empty()) out += line;
  return out;
}

bool has_end_event(const std::string& recording) {
  const telemetry::RecordingContents rec = telemetry::read_recording(recording);
  return rec.ok && std::any_of(rec.frames.begin(), rec.frames.end(), [](const telemetry::RecordedFrame& f) {
           return f.frame.topic == "event" && f.frame.payload.find("\"kind\":\"end\"") != std::string::npos;
         });
}

TEST(SimTelemetryProcess, AMatchOnTheRobotRecordedLiveReplaysToItsRecordsBoardAndScoreAtEveryEvent) {
  // 1. The robot (obeying motion commands), then the match on it, publishing; then the viewer, recording.
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "20"});
  robot.line();
  const std::string commands = endpoint_in(robot.line());
  ASSERT_FALSE(commands.empty());
  const std::string record = temp_path("sim_robot_record");
  const std::string recording = temp_path("sim_robot_live");
  Child sim({"sim", "--robot", commands, "--telemetry", kAnyLoopbackPort, "--telemetry-wait", "30", "--duration", "6",
             "--record", record});
  std::string line;
  while (!(line = sim.line()).empty() && line.rfind("telemetry ", 0) != 0) {}
  const std::string telemetry_endpoint = endpoint_in(line);
  ASSERT_FALSE(telemetry_endpoint.empty()) << "sim prints the endpoint it bound";
  // sim waits for this subscriber before the match starts, so the recording has the match from its first tick.
  Child live({"live", "--endpoint", telemetry_endpoint, "--record", recording, "--json"});
  const std::string output = rest_of_output(sim);
  EXPECT_EQ(sim.wait(), 0) << output;
  EXPECT_NE(output.find("messages published on " + telemetry_endpoint), std::string::npos) << output;
  ASSERT_TRUE(wait_until([&] { return has_end_event(recording); })) << "the last event reaches the viewer";
  live.signal(SIGTERM);
  rest_of_output(live);
  EXPECT_EQ(live.wait(), 0);
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);

  // 2. Both files replay; at every event the live recording's board and scores are the match record's.
  const telemetry::RecordingContents theirs = telemetry::read_recording(record);
  const telemetry::RecordingContents live_rec = telemetry::read_recording(recording);
  ASSERT_TRUE(theirs.ok) << theirs.error;
  ASSERT_TRUE(live_rec.ok) << live_rec.error;
  EXPECT_EQ(live_rec.format, telemetry::kRecordingFormat);
  const Map& table = field_map();
  workbench::ReplaySession from_record(table, theirs);
  workbench::ReplaySession from_live(table, live_rec);
  ASSERT_EQ(from_live.events().size(), from_record.events().size()) << "every event arrived";
  ASSERT_GT(from_record.events().size(), 5u);
  int held = 0, changed = 0;
  const BoardState initial = initial_board(table);
  for (std::size_t i = 0; i < from_record.events().size(); ++i) {
    const std::string where = "event " + std::to_string(i) + " (" + from_record.events()[i].kind + ")";
    EXPECT_EQ(from_live.events()[i].kind, from_record.events()[i].kind) << where;
    ASSERT_TRUE(from_record.seek_event(i));
    ASSERT_TRUE(from_live.seek_event(i));
    const BoardState want = workbench::board_from_telemetry(table, from_record.state());
    held += expect_same_elements(table, workbench::board_from_telemetry(table, from_live.state()), want, where);
    for (std::size_t k = 0; k < want.elements.size(); ++k) {
      changed += !(want.elements[k].position_mm == initial.elements[k].position_mm) || !want.elements[k].on_table();
    }
    for (std::size_t team = 0; team < 2; ++team) {
      const auto& score = from_record.state().scores()[team];
      if (score) expect_same_score(from_live.state().scores()[team], *score, where);
      else EXPECT_FALSE(from_live.state().scores()[team]) << where;
    }
  }
  EXPECT_GT(changed + held, 0) << "the match moved elements: the comparison saw the board change";
  // The viewer's recording replays headless too, every message valid.
  Child replay({"replay", recording, "--summary", "--json"});
  const std::string summary = rest_of_output(replay);
  EXPECT_EQ(replay.wait(), 0) << summary;
  EXPECT_NE(summary.find("\"invalid\": 0"), std::string::npos) << summary;
  std::filesystem::remove(record);
  std::filesystem::remove(recording);
}

TEST(SimTelemetryProcess, ABadOrBusyTelemetryEndpointIsNamedAndExitsTwoOrOne) {
  // Not loopback without --allow-remote: a usage error, before any robot is driven.
  Child remote({"sim", "--robot", "tcp://127.0.0.1:1", "--telemetry", "tcp://0.0.0.0:5599", "--duration", "1"}, true);
  const std::string refused = rest_of_output(remote);
  EXPECT_EQ(remote.wait(), 2);
  EXPECT_NE(refused.find("--telemetry"), std::string::npos) << refused;
  EXPECT_NE(refused.find("tcp://0.0.0.0:5599"), std::string::npos) << refused;
  EXPECT_EQ(refused.find("driving the robot"), std::string::npos) << refused;
  // Without --robot: nothing plays in real time.
  Child no_robot({"sim", "--telemetry", kAnyLoopbackPort, "--duration", "1"}, true);
  const std::string alone = rest_of_output(no_robot);
  EXPECT_EQ(no_robot.wait(), 2);
  EXPECT_NE(alone.find("--robot"), std::string::npos) << alone;
  // A port another process holds: cannot bind, exit 1.
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort});
  const std::string busy = endpoint_in(robot.line());
  ASSERT_FALSE(busy.empty());
  Child clash({"sim", "--robot", "tcp://127.0.0.1:1", "--telemetry", busy, "--duration", "1"}, true);
  const std::string in_use = rest_of_output(clash);
  EXPECT_EQ(clash.wait(), 1);
  EXPECT_NE(in_use.find(busy + ": cannot bind"), std::string::npos) << in_use;
  // Nobody subscribes within --telemetry-wait: said so, and the match is played all the same.
  Child unwatched({"sim", "--robot", endpoint_in(robot.line()), "--telemetry", kAnyLoopbackPort, "--telemetry-wait",
                   "0.2", "--duration", "0.5"}, true);
  const std::string played = rest_of_output(unwatched);
  EXPECT_EQ(unwatched.wait(), 0) << played;
  EXPECT_NE(played.find("no telemetry subscriber on tcp://127.0.0.1:"), std::string::npos) << played;
  EXPECT_NE(played.find("our score"), std::string::npos) << played;  // the match's end event
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
}

}  // namespace
}  // namespace eurosim::test
