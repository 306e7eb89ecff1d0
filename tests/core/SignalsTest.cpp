// Signals over time from telemetry frames (core/telemetry/Signals.h) and `eurosim replay --csv`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "core/telemetry/Signals.h"
#include "tests/cli/CliRun.h"
#include "tests/core/TestUtil.h"

using namespace eurosim;
using namespace eurosim::telemetry;

namespace {

RecordedFrame frame(double rx, const std::string& topic, const std::string& payload, const std::string& ts = "") {
  return {rx, {topic, payload, ts.empty() ? std::to_string(rx) : ts}};
}

std::vector<RecordedFrame> sample() {
  return {
      frame(0.0, "pose", R"({"v":1,"robot":"main","x_mm":250,"y_mm":1000,"theta_rad":0,"moving":false})"),
      frame(0.1, "pose", R"({"v":1,"robot":"opponent","x_mm":2750,"y_mm":1000,"theta_rad":3.14})"),
      frame(0.5, "pose", R"({"v":1,"robot":"main","x_mm":300,"y_mm":1000,"theta_rad":0,"moving":true})", "0.48"),
      frame(0.6, "actuators", R"({"v":1,"robot":"main","gripper_closed":true,"arm_out":false,"angles_rad":{"arm_left":0.75}})"),
      frame(0.7, "pose", "not json"),
      frame(1.2, "pose", R"({"v":1,"robot":"main","x_mm":400,"y_mm":1010,"theta_rad":0.1})"),
      frame(1.2, "match", R"({"v":1,"time_s":1.2,"score":5,"opponent_score":0})"),
  };
}

std::vector<SignalRef> refs(const std::string& text) {
  std::string error;
  const auto r = parse_signal_list(text, error);
  EXPECT_TRUE(r) << error;
  return r.value_or(std::vector<SignalRef>{});
}

}  // namespace

TEST(Signals, NamesParseAndBadOnesSayWhy) {
  const std::vector<SignalRef> r = refs("pose[main].x_mm,match.score,actuators[main].angles_rad.arm_left");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].topic, "pose");
  EXPECT_EQ(r[0].robot, "main");
  EXPECT_EQ(r[0].field, "x_mm");
  EXPECT_EQ(r[1].robot, "");
  EXPECT_EQ(r[2].field, "angles_rad.arm_left");
  EXPECT_EQ(r[2].name(), "actuators[main].angles_rad.arm_left");
  const auto expect_error = [](const std::string& text, const std::string& what) {
    std::string e;
    EXPECT_FALSE(parse_signal_list(text, e)) << text;
    EXPECT_NE(e.find(what), std::string::npos) << text << " -> " << e;
  };
  expect_error("pose", "signal \"pose\": expected TOPIC.FIELD or TOPIC[ROBOT].FIELD");
  expect_error("pose[main.x_mm", "expected ] after the robot's name");
  expect_error("pose.x..y", "every field part must be letters, digits, _ or -");
  expect_error("po\x1bse.x", "signal \"po\\x1bse.x\": the topic must be");
  expect_error("match.score,", "signal \"\": expected TOPIC.FIELD");
}

TEST(Signals, SeriesTakeTheirRobotAndBooleansAndSkipBadPayloads) {
  const std::vector<SignalSeries> s = extract_signals(
      sample(), refs("pose[main].x_mm,pose.x_mm,pose[main].moving,actuators[main].angles_rad.arm_left,pose[main].latency_ms,pose[main].rate_hz"));
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].t_s, (std::vector<double>{0.0, 0.5, 1.2}));
  EXPECT_EQ(s[0].value, (std::vector<double>{250, 300, 400}));
  EXPECT_EQ(s[1].value, (std::vector<double>{250, 2750, 300, 400}));  // every robot, the bad payload skipped
  EXPECT_EQ(s[2].value, (std::vector<double>{0, 1}));                  // the third main pose has no "moving"
  EXPECT_EQ(s[3].value, (std::vector<double>{0.75}));
  ASSERT_EQ(s[4].value.size(), 3u);
  EXPECT_NEAR(s[4].value[1], 20.0, 1e-9);                              // received at 0.5, sent at 0.48
  EXPECT_EQ(s[5].value, (std::vector<double>{1, 2, 2}));               // main poses in the last second
}

TEST(Signals, CsvMergesTheSeriesByTime) {
  const std::vector<SignalSeries> s = extract_signals(sample(), refs("pose[main].x_mm,match.score"));
  EXPECT_EQ(signals_csv(s), "t_s,pose[main].x_mm,match.score\n0,250,\n0.5,300,\n1.2,400,5\n");
  const std::vector<std::string> all = available_signals(sample());
  for (const char* name : {"pose[main].x_mm", "pose[opponent].theta_rad", "actuators[main].angles_rad.arm_left",
                           "actuators[main].gripper_closed", "match.score", "match.rate_hz"}) {
    EXPECT_NE(std::find(all.begin(), all.end(), name), all.end()) << name;
  }
  EXPECT_EQ(std::find(all.begin(), all.end(), "pose[main].v"), all.end());  // the schema version is no signal
}

TEST(Signals, ReplayCsvOfAMatchRecordEndsOnTheMatchScore) {
  const std::string record = ::testing::TempDir() + "signals_match.rec";
  const test::CliRun sim = test::run_eurosim("sim --duration 20 --record " + record + " --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::size_t at = sim.out.find("\"total\":");  // the first total is ours
  ASSERT_NE(at, std::string::npos) << sim.out;
  const int score = std::stoi(sim.out.substr(at + 8));
  EXPECT_GT(score, 5);
  const test::CliRun csv = test::run_eurosim("replay " + record + " --csv match.score,pose[main].x_mm");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  ASSERT_EQ(csv.out.rfind("t_s,match.score,pose[main].x_mm\n", 0), 0u) << csv.out.substr(0, 200);
  // The last row with a score holds the final one.
  std::istringstream lines(csv.out);
  std::string line, last_score;
  while (std::getline(lines, line)) {
    const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
    if (c1 != std::string::npos && c2 > c1 + 1) last_score = line.substr(c1 + 1, c2 - c1 - 1);
  }
  EXPECT_EQ(last_score, std::to_string(score));
  const test::CliRun unknown = test::run_eurosim("replay " + record + " --csv pose.z_mm");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("has no value of pose.z_mm; its signals of topic pose: pose[main].latency_ms"), std::string::npos)
      << unknown.err;
  std::remove(record.c_str());
}

TEST(Signals, FrameByFrameTheSeriesAreTheWholeFilesAndOldSamplesDropOff) {
  // A match record's frames fed a few at a time give exactly extract_signals over all of them.
  match::NavMeshNavigatorFactory navigators;
  match::MatchConfig c;
  c.duration_s = 10.0;
  match::Match m(test::eurobot2015(), c, std::ref(navigators));
  m.run();
  const RecordingContents rec = parse_recording(match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"}), "match");
  ASSERT_TRUE(rec.ok) << rec.error;
  const std::vector<SignalRef> r =
      refs("pose[main].x_mm,pose.rate_hz,sensors[main].front_mm,controller[main].latency_ms,match.score,pose[opponent].y_mm");
  const std::vector<SignalSeries> whole = extract_signals(rec.frames, r);
  SignalExtractor x(r);
  for (const RecordedFrame& f : rec.frames) x.add(f);
  ASSERT_EQ(x.series().size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    EXPECT_GT(whole[i].t_s.size(), 10u) << whole[i].ref.name();
    EXPECT_EQ(x.series()[i].t_s, whole[i].t_s) << whole[i].ref.name();
    EXPECT_EQ(x.series()[i].value, whole[i].value) << whole[i].ref.name();
  }
  // Dropping the first 4 s leaves the samples from 4 s on, unchanged.
  x.drop_before(4.0);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    const auto from = std::lower_bound(whole[i].t_s.begin(), whole[i].t_s.end(), 4.0) - whole[i].t_s.begin();
    EXPECT_EQ(x.series()[i].t_s, std::vector<double>(whole[i].t_s.begin() + from, whole[i].t_s.end()));
    EXPECT_EQ(x.series()[i].value, std::vector<double>(whole[i].value.begin() + from, whole[i].value.end()));
  }
  EXPECT_EQ(available_signals(rec.frames), [&] {
    SignalCatalog catalog;
    for (const RecordedFrame& f : rec.frames) catalog.add(f);
    return catalog.names();
  }());
}

TEST(Signals, AFloodOfNewTopicsAndRobotsStaysWithinTheBounds) {
  // Every frame a new topic and robot: the catalogue stops at its limit, rate_hz at its number of windows.
  SignalCatalog catalog(100);
  SignalExtractor x(refs("pose.rate_hz"));
  for (int i = 0; i < 5000; ++i) {
    const std::string robot = "r" + std::to_string(i);
    catalog.add(frame(i * 0.001, "t" + std::to_string(i), R"({"robot":")" + robot + R"(","a":1,"b":2})"));
    x.add(frame(i * 0.001, "pose", R"({"robot":")" + robot + R"(","x_mm":1})"));
  }
  EXPECT_EQ(catalog.names().size(), 100u);
  EXPECT_LE(catalog.pairs_seen(), 100u);
  EXPECT_EQ(x.series()[0].value.size(), SignalExtractor::kMaxRateWindows);  // one sample per robot with a window
  // A derived topic's signal takes no sample from a frame that claims the topic, only what is appended.
  SignalExtractor derived(refs("ghost[main].drift_mm,pose[main].x_mm"), {"ghost"});
  derived.add(frame(1.0, "ghost", R"({"robot":"main","drift_mm":5})"));
  derived.add(frame(1.0, "pose", R"({"robot":"main","x_mm":5})"));
  derived.append(0, 1.5, 7.0);
  EXPECT_EQ(derived.series()[0].value, (std::vector<double>{7.0}));
  EXPECT_EQ(derived.series()[1].value, (std::vector<double>{5.0}));
  EXPECT_FALSE(derived.wants("ghost"));
}
