// The telemetry codec, the command channel, the live state and recordings: round trips, every rejection with
// its message, a seeded hostile stream, status and latency with given times, recordings and match records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "tests/core/TestUtil.h"
#include "core/match/Match.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "core/common/JsonReader.h"
#include "core/telemetry/Commands.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/Recording.h"
#include "core/telemetry/Telemetry.h"
#include "core/world/TeamFrame.h"

using namespace eurosim;
using namespace eurosim::telemetry;

namespace {

const FieldSpec kField{3000.0, 2000.0};

Decoded decode_frame(const Frame& f) { return decode(f.topic, f.payload, f.timestamp, kField); }

std::vector<Message> one_of_each() {
  ActuatorsMsg a{"main", true, false, {{"arm_left", 0.5}, {"arm_right", -0.25}, {"clapper", 1.5}}};
  ControllerMsg c{"main", "MoveToTarget", "stand.yellow.1", true, 3, true, false, true};
  PlanMsg p{"main", "stand.yellow.1", {"goto", "pick", "deliver"}, {{300, 1000}, {850.5, 1200.25}, {1100, 1800}}};
  return {PoseMsg{"main", {{1234.5, 567.25}, -1.5}, true},
          SensorsMsg{"main", 800.0, 123.5, 400.0},
          a,
          c,
          p,
          MatchMsg{42.06, 17, 9, "green"},
          OpponentMsg{{2100.0, 1300.0}, 175.0, "lidar"},
          EventMsg{"main", "pick", "stand.yellow.1"},
          ElementMsg{"stand.yellow.3", {850.0, 1750.5}, "main", true, 0, false, 2, 1, -1, 0, false},
          ScoreMsg{"yellow", 6, 3, 10, 4, 12, 0, 5, -10, 30}};
}

/// Re-encoding the decoded message gives the same bytes: every field survived.
void expect_round_trip(const Message& m, double ts) {
  const Frame f = encode(m, ts);
  const Decoded d = decode_frame(f);
  ASSERT_EQ(d.problem, Problem::None) << f.topic << " " << f.payload << ": " << d.error;
  ASSERT_TRUE(d.message);
  EXPECT_EQ(topic_of(*d.message), topic_of(m));
  EXPECT_EQ(d.timestamp_s, ts);
  EXPECT_EQ(d.version, 1);
  const Frame again = encode(*d.message, d.timestamp_s);
  EXPECT_EQ(again.payload, f.payload);
  EXPECT_EQ(again.timestamp, f.timestamp);
}

}  // namespace

TEST(Telemetry, EveryTopicRoundTrips) {
  for (const Message& m : one_of_each()) expect_round_trip(m, 12.345);
  expect_round_trip(OpponentMsg{{0, 0}, 150.0, ""}, 0.0);
  expect_round_trip(PlanMsg{"main", "", {}, {}}, 1.7e9);
}

TEST(Telemetry, TopicNamesAndFields) {
  for (int i = 0; i < kTopicCount; ++i) {
    const auto t = static_cast<Topic>(i);
    EXPECT_EQ(parse_topic(to_string(t)), t);
  }
  const Frame f = encode(PoseMsg{"main", {{1500, 1000}, 0.5}, false}, 12.345);
  EXPECT_EQ(f.topic, "pose");
  EXPECT_EQ(f.payload, R"({"robot":"main","x_mm":1500.0,"y_mm":1000.0,"theta_rad":0.5,"moving":false,"v":1})");
  EXPECT_EQ(f.timestamp, "12.345");
  const Decoded d = decode_frame(f);
  const auto& p = std::get<PoseMsg>(*d.message);
  EXPECT_EQ(p.robot, "main");
  EXPECT_EQ(p.pose.position_mm.x, 1500.0);
  EXPECT_EQ(p.pose.theta_rad, 0.5);
  const Decoded decoded_actuators = decode_frame(encode(one_of_each()[2], 1.0));
  const auto& a = std::get<ActuatorsMsg>(*decoded_actuators.message);
  ASSERT_EQ(a.angles_rad.size(), 3u);
  EXPECT_EQ(a.angles_rad[0].first, "arm_left");  // the payload's key order, not sorted
  EXPECT_EQ(a.angles_rad[2].first, "clapper");
}

TEST(Telemetry, UnknownFieldsAreIgnoredAndOptionalOnesDefault) {
  const Decoded d = decode("pose", R"({"v":1,"robot":"r","x_mm":1,"y_mm":2,"theta_rad":0,"extra":{"a":[1]}})", "1", kField);
  ASSERT_EQ(d.problem, Problem::None) << d.error;
  EXPECT_FALSE(std::get<PoseMsg>(*d.message).moving);
  const Decoded c = decode("controller", R"({"v":1,"robot":"r","state":"Ready"})", "1", kField);
  ASSERT_EQ(c.problem, Problem::None) << c.error;
  EXPECT_EQ(std::get<ControllerMsg>(*c.message).queue_length, 0);
}

TEST(Telemetry, EveryProblemHasItsMessage) {
  struct Case {
    const char* topic;
    std::string payload;
    const char* ts;
    Problem problem;
    const char* error;
  };
  const std::string big = R"({"v":1,"robot":"r","kind":"k","detail":")" + std::string(kMaxPayloadBytes, 'x') + "\"}";
  const Case cases[] = {
      {"pose", R"({"v":1,"robot":"r","x_mm":"abc","y_mm":2,"theta_rad":0})", "1", Problem::BadField,
       R"(pose: x_mm: expected a number, got "abc")"},
      {"pose", R"({"v":1,"robot":"r","y_mm":2,"theta_rad":0})", "1", Problem::BadField, "pose: x_mm: missing (required)"},
      {"pose", R"({"v":1,"robot":"r","x_mm":5000,"y_mm":2,"theta_rad":0})", "1", Problem::OutOfRange,
       "pose: x_mm: 5000 is outside -500..3500"},
      {"pose", R"({"v":1,"robot":"r","x_mm":1,"y_mm":2,"theta_rad":1e400})", "1", Problem::OutOfRange,
       "pose: number overflow parsing '1e400'"},
      {"pose", R"({"v":1,"robot":"","x_mm":1,"y_mm":2,"theta_rad":0})", "1", Problem::BadField, "pose: robot: must not be empty"},
      {"event", big, "1", Problem::Oversized, "event: payload of 65578 bytes is over the limit of 65536"},
      {"posture", "{}", "1", Problem::BadTopic,
       "topic: unknown topic \"posture\" (expected pose, sensors, actuators, controller, plan, match, opponent, event, element or score)"},
      {"match", R"({"v":1,"time_s":1,)", "1", Problem::BadJson, "match: invalid JSON: "},
      {"match", "[1,2]", "1", Problem::BadJson, "match: expected a JSON object, got an array of 2 items"},
      {"match", R"({"time_s":1,"score":0,"opponent_score":0})", "1", Problem::BadVersion,
       "match: v: missing (every payload carries \"v\": 1)"},
      {"match", R"({"v":2,"time_s":1,"score":0,"opponent_score":0})", "1", Problem::BadVersion,
       "match: v: protocol version 2 is not supported (this build reads version 1)"},
      {"match", R"({"v":1,"time_s":1,"score":0.5,"opponent_score":0})", "1", Problem::BadField,
       "match: score: expected an integer, got 0.5"},
      {"match", R"({"v":1,"time_s":1,"score":0,"opponent_score":0,"team":"blue"})", "1", Problem::BadField,
       "match: team: \"blue\" is not a team (expected \"yellow\" or \"green\")"},
      {"match", R"({"v":1,"time_s":1,"score":0,"opponent_score":0,"team":"bl\u0001ue"})", "1", Problem::BadField,
       "match: team: a name must not hold control characters, got \"bl\\x01ue\""},
      {"match", R"({"v":1,"time_s":1,"score":0,"opponent_score":0})", "abc", Problem::BadTimestamp,
       "match: timestamp: expected seconds in 0..1e11 as a decimal number, got \"abc\""},
      {"match", R"({"v":1,"time_s":1,"score":0,"opponent_score":0})", "inf", Problem::BadTimestamp, "match: timestamp: "},
      {"match", R"({"v":1,"time_s":1,"score":0,"opponent_score":0})", " 1", Problem::BadTimestamp, "match: timestamp: "},
      {"sensors", R"({"v":1,"robot":"r","front_mm":-1,"rear_left_mm":0,"rear_right_mm":0})", "1", Problem::OutOfRange,
       "sensors: front_mm: -1 is outside 0..100000"},
      {"plan", R"({"v":1,"robot":"r","target":"t","steps":["a"],"path_mm":[[1,2],[1,9000]]})", "1", Problem::OutOfRange,
       "plan: path_mm[1][1]: 9000 is outside -500..2500"},
      {"plan", R"({"v":1,"robot":"r","target":"t","steps":[3],"path_mm":[]})", "1", Problem::BadField,
       "plan: steps[0]: expected a string, got 3"},
      {"actuators", R"({"v":1,"robot":"r","gripper_closed":true,"arm_out":1})", "1", Problem::BadField,
       "actuators: arm_out: expected true or false, got 1"},
      {"actuators", R"({"v":1,"robot":"r","gripper_closed":true,"arm_out":false,"angles_rad":{"a":"x"}})", "1",
       Problem::BadField, "actuators: angles_rad.a: expected a number, got \"x\""},
      {"opponent", R"({"v":1,"x_mm":1,"y_mm":1,"radius_mm":0})", "1", Problem::OutOfRange,
       "opponent: radius_mm: 0 is outside 1..1000"},
      {"controller", R"({"v":1,"robot":"r","state":"S","queue_length":-2})", "1", Problem::OutOfRange,
       "controller: queue_length: -2 is outside 0..1000000"},
  };
  for (const Case& c : cases) {
    const Decoded d = decode(c.topic, c.payload, c.ts, kField);
    EXPECT_EQ(d.problem, c.problem) << c.topic << " " << c.payload.substr(0, 80) << ": " << d.error;
    EXPECT_FALSE(d.message);
    EXPECT_EQ(d.error.rfind(c.error, 0), 0u) << "got: " << d.error << "\nwanted: " << c.error;
  }
  EXPECT_EQ(decode("match", R"({"v":7,"time_s":1})", "1", kField).version, 7);
  // Deep nesting within the size limit neither overflows the stack nor gets through; an unknown field may
  // nest up to the depth limit of every reader (kMaxJsonDepth levels, the payload itself included).
  const std::string deep = std::string(30000, '[') + std::string(30000, ']');
  EXPECT_EQ(decode("pose", deep, "1", kField).problem, Problem::BadJson);
  const auto nested = [](int levels) {
    std::string text = R"({"v":1,"robot":"r","x_mm":1,"y_mm":1,"theta_rad":0,"extra":)";
    for (int i = 0; i < levels; ++i) text += R"({"a":)";
    return text + "1" + std::string(static_cast<std::size_t>(levels), '}') + "}";
  };
  EXPECT_EQ(decode("pose", nested(kMaxJsonDepth - 1), "1", kField).problem, Problem::None);
  const Decoded too_deep = decode("pose", nested(kMaxJsonDepth), "1", kField);
  EXPECT_EQ(too_deep.problem, Problem::BadJson);
  EXPECT_EQ(too_deep.error, "pose: invalid JSON: byte 374: nested deeper than 64 levels of arrays and objects (the "
                            "limit of every EuroSim reader)");
}

// ---------------------------------------------------------------------------------------------------------
// A hostile stream: every bad message counted, every valid one applied, memory bounded.

namespace {

struct Stream {
  std::mt19937_64 rng{20150513};
  std::uint64_t below(std::uint64_t n) { return rng() % n; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; }

  Message valid_message() {
    const std::string robot = below(2) ? "main" : "robot" + std::to_string(below(20));  // more robots than tracked
    const Vec2 p{uniform(-kFieldMarginMm, 3000 + kFieldMarginMm), uniform(-kFieldMarginMm, 2000 + kFieldMarginMm)};
    switch (below(8)) {
      case 0: return SensorsMsg{robot, uniform(0, 800), uniform(0, 800), uniform(0, 800)};
      case 1: return ActuatorsMsg{robot, below(2) == 0, below(2) == 0, {{"arm", uniform(-3, 3)}}};
      case 2: return ControllerMsg{robot, "Moving", "cup.1", below(2) == 0, static_cast<int>(below(10)), false, false, false};
      case 3: return PlanMsg{robot, "cup.1", {"goto", "pick"}, {p, {1500, 1000}}};
      case 4: return MatchMsg{uniform(0, 90), static_cast<int>(below(100)), static_cast<int>(below(100)), below(2) ? "yellow" : "green"};
      case 5: return OpponentMsg{p, uniform(50, 300), "lidar"};
      case 6: return EventMsg{robot, "pick", "cup.1"};
      default: return PoseMsg{robot, {p, uniform(-4, 4)}, below(2) == 0};
    }
  }

  /// A message that must be rejected, and the problem it must get (None when a bit flip makes it unknowable).
  std::pair<Frame, Problem> bad_message(double ts) {
    Frame f = encode(valid_message(), ts);
    switch (below(7)) {
      case 0: f.payload.resize(below(f.payload.size())); return {f, Problem::BadJson};
      case 1: f.payload = std::string(kMaxPayloadBytes + 1 + below(1000), '{'); return {f, Problem::Oversized};
      case 2: f.topic = "pose";
        f.payload = R"({"v":1,"robot":"x","x_mm":)" + std::to_string(4000 + below(1000000)) + R"(,"y_mm":0,"theta_rad":0})";
        return {f, Problem::OutOfRange};
      case 3: f.topic = "match"; f.payload = R"({"v":1,"time_s":"late","score":1,"opponent_score":2})";
        return {f, Problem::BadField};
      case 4: f.timestamp = below(2) ? "-1" : "12.3.4"; return {f, Problem::BadTimestamp};
      case 5: f.topic = below(2) ? "" : std::string(1, static_cast<char>('q' + below(100))) + "ose"; return {f, Problem::BadTopic};
      default: {
        for (std::uint64_t k = 0, n = 1 + below(4); k < n; ++k) {
          const std::size_t at = below(f.payload.size());
          f.payload[at] = static_cast<char>(f.payload[at] ^ (1 << below(8)));
        }
        return {f, Problem::None};
      }
    }
  }
};

}  // namespace

TEST(Telemetry, HostileStreamIsCountedAndBounded) {
  LiveConfig config;
  config.history_length = 50;
  config.max_robots = 4;
  config.event_log_length = 20;
  LiveState live(config);
  Stream s;
  std::array<std::uint64_t, kProblemCount> expected_invalid{};
  std::uint64_t expected_valid = 0;
  constexpr int kMessages = 12'000;
  for (int i = 0; i < kMessages; ++i) {
    const double rx = 1.0 + 0.001 * i;
    const double ts = rx - 0.0005;
    const bool valid = s.below(2) == 0;
    Frame f;
    Problem want = Problem::None;
    if (valid) {
      f = encode(s.valid_message(), ts);
    } else {
      std::tie(f, want) = s.bad_message(ts);
    }
    const Decoded d = decode_frame(f);
    if (valid) {
      ASSERT_EQ(d.problem, Problem::None) << f.payload << ": " << d.error;
    }
    if (!valid && want != Problem::None) {
      ASSERT_EQ(d.problem, want) << f.topic << " " << f.payload.substr(0, 100) << ": " << d.error;
      ASSERT_FALSE(d.error.empty());
    }
    if (d.problem == Problem::None) {
      ++expected_valid;
    } else {
      ++expected_invalid[static_cast<std::size_t>(d.problem)];
    }
    live.apply(rx, d);
    // A valid pose about a tracked robot is what the live view now shows.
    const auto* pose = d.message ? std::get_if<PoseMsg>(&*d.message) : nullptr;
    const RobotView* r = pose ? live.robot(pose->robot) : nullptr;
    if (r) {
      ASSERT_EQ(r->pose->pose.position_mm, pose->pose.position_mm);
      ASSERT_EQ(r->history.newest().rx_s, rx);
    }
    for (const RobotView& rv : live.robots()) ASSERT_LE(rv.history.size(), config.history_length);
  }
  const LinkCounters& c = live.counters();
  EXPECT_EQ(c.received, static_cast<std::uint64_t>(kMessages));
  EXPECT_EQ(c.valid, expected_valid);
  EXPECT_EQ(c.valid + c.invalid, c.received);
  for (int p = 1; p < kProblemCount; ++p) {
    EXPECT_EQ(c.invalid_by_problem[p], expected_invalid[p]) << to_string(static_cast<Problem>(p));
    EXPECT_GT(c.invalid_by_problem[p], 0u) << to_string(static_cast<Problem>(p)) << " never exercised";
  }
  EXPECT_LE(live.robots().size(), config.max_robots);
  EXPECT_GT(c.ignored_robots, 0u);
  EXPECT_EQ(live.events().size(), config.event_log_length);
  EXPECT_EQ(live.robot("main")->history.size(), config.history_length);
  EXPECT_NEAR(*live.latency_median_s(), 0.0005, 1e-9);
}

TEST(LiveState, StatusFollowsTheAgeOfTheLastValidMessage) {
  LiveState live;
  EXPECT_EQ(live.status(0.0), LinkStatus::Disconnected);  // never received anything
  EXPECT_FALSE(live.age_s(0.0));
  live.apply(10.0, decode_frame(encode(MatchMsg{1, 0, 0, ""}, 1.0)));
  EXPECT_EQ(live.status(10.0), LinkStatus::Connected);
  EXPECT_EQ(live.status(10.5), LinkStatus::Connected);
  EXPECT_EQ(live.status(10.6), LinkStatus::Stale);
  EXPECT_EQ(live.status(13.0), LinkStatus::Stale);
  EXPECT_EQ(live.status(13.1), LinkStatus::Disconnected);
  live.apply(13.2, decode("match", "garbage", "1", kField));  // an invalid message does not reconnect
  EXPECT_EQ(live.status(13.2), LinkStatus::Disconnected);
  EXPECT_EQ(live.last_error().rfind("match: invalid JSON", 0), 0u) << live.last_error();
  live.apply(14.0, decode_frame(encode(MatchMsg{2, 0, 0, ""}, 2.0)));
  EXPECT_EQ(live.status(14.1), LinkStatus::Connected);
  EXPECT_DOUBLE_EQ(*live.age_s(14.25), 0.25);
  EXPECT_EQ(std::string(to_string(LinkStatus::Stale)), "stale");
}

TEST(LiveState, RateLatencyVersionsAndDrops) {
  LiveConfig config;
  config.latency_window = 5;
  LiveState live(config);
  // 50 messages over 0.5 s, with latencies 1, 2, 3, ... ms plus a 100 s clock offset.
  for (int i = 0; i < 50; ++i) {
    const double rx = 200.0 + 0.01 * i;
    live.apply(rx, decode_frame(encode(MatchMsg{1, 0, 0, ""}, rx - 100.0 - 0.001 * (i + 1))));
  }
  EXPECT_EQ(live.counters().valid, 50u);
  EXPECT_NEAR(live.message_rate_hz(200.49), 50.0, 1e-9);
  EXPECT_NEAR(live.message_rate_hz(205.0), 0.0, 1e-9);
  // The last 5 latencies are 100.046 .. 100.050: the median is the middle one.
  EXPECT_NEAR(*live.latency_median_s(), 100.048, 1e-9);
  live.apply(206.0, decode("match", R"({"v":3,"time_s":1,"score":0,"opponent_score":0})", "1", kField));
  live.add_dropped(7);
  EXPECT_EQ(live.counters().version_mismatches, 1u);
  EXPECT_EQ(live.counters().last_version_seen, 3);
  EXPECT_EQ(live.counters().invalid_by_problem[static_cast<int>(Problem::BadVersion)], 1u);
  EXPECT_EQ(live.counters().dropped, 7u);
  EXPECT_TRUE(live.match());
}

TEST(LiveState, EvenLatencyWindowTakesTheMeanOfTheMiddlePair) {
  LiveConfig config;
  config.latency_window = 4;
  LiveState live(config);
  for (double lat : {0.4, 0.1, 0.3, 0.2}) live.apply(10.0, decode_frame(encode(MatchMsg{1, 0, 0, ""}, 10.0 - lat)));
  EXPECT_NEAR(*live.latency_median_s(), 0.25, 1e-9);
}

// ---------------------------------------------------------------------------------------------------------
// Recordings.

namespace {

std::string temp_path(const char* name) { return ::testing::TempDir() + name; }

std::vector<RecordedFrame> sample_frames() {
  std::vector<RecordedFrame> out;
  double t = 0.0;
  for (const Message& m : one_of_each()) {
    t += 0.0137;
    out.push_back({t + 0.002, encode(m, t)});
  }
  out.push_back({1.5, {"pose", "{\"v\":1,\"x_mm\":\xff\xfe}", "1.2"}});  // invalid UTF-8, recorded exactly
  out.push_back({1.6, {"bogus\x01", "", "not a time"}});
  out.push_back({1.7, {"event", std::string("a\0b\"\\\n", 6), "\xc3\x28"}});
  return out;
}

}  // namespace

TEST(Recording, WriteThenReadGivesTheSameFrames) {
  const std::string path = temp_path("telemetry_roundtrip.jsonl");
  const std::vector<RecordedFrame> frames = sample_frames();
  {
    RecordingWriter w(path, "tcp://127.0.0.1:5556", "2015-05-13T10:00:00Z");
    ASSERT_TRUE(w.ok()) << w.error();
    for (const RecordedFrame& f : frames) ASSERT_TRUE(w.append(f.rx_s, f.frame)) << w.error();
    EXPECT_FALSE(w.append(std::nan(""), frames[0].frame));
  }
  const RecordingContents c = read_recording(path);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_TRUE(c.truncated.empty()) << c.truncated;
  EXPECT_EQ(c.format, "eurosim-recording");
  EXPECT_EQ(c.source, "tcp://127.0.0.1:5556");
  EXPECT_EQ(c.started, "2015-05-13T10:00:00Z");
  ASSERT_EQ(c.frames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(c.frames[i].rx_s, frames[i].rx_s) << i;
    EXPECT_EQ(c.frames[i].frame.topic, frames[i].frame.topic) << i;
    EXPECT_EQ(c.frames[i].frame.payload, frames[i].frame.payload) << i;
    EXPECT_EQ(c.frames[i].frame.timestamp, frames[i].frame.timestamp) << i;
  }
  std::remove(path.c_str());
}

TEST(Recording, TruncatedLastLineIsReportedNotFatal) {
  std::string text = recording_header_line("test", "now");
  for (const RecordedFrame& f : sample_frames()) text += recording_frame_line(f.rx_s, f.frame);
  const std::string full = text;
  text += recording_frame_line(9.0, sample_frames()[0].frame).substr(0, 30);  // killed mid-line
  const RecordingContents c = parse_recording(text, "rec.jsonl");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.frames.size(), sample_frames().size());
  const std::string last_line = std::to_string(sample_frames().size() + 2);  // the header, then one line per frame
  EXPECT_EQ(c.truncated.rfind("rec.jsonl:" + last_line + ": incomplete last line (30 bytes without a newline), ignored", 0), 0u)
      << c.truncated;
  // A complete last line without its newline is still read.
  const RecordingContents d = parse_recording(full.substr(0, full.size() - 1), "rec.jsonl");
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_TRUE(d.truncated.empty());
  EXPECT_EQ(d.frames.size(), sample_frames().size());
}

TEST(Recording, MalformedLinesFailWithFileAndLine) {
  const std::string header = recording_header_line("s", "t");
  const std::pair<std::string, std::string> cases[] = {
      {"", "rec.jsonl: empty file (expected a header line)"},
      {"{\"format\":\"map\",\"version\":1}\n", "rec.jsonl:1: header: format: \"map\" is not a recording"},
      {"{\"format\":\"eurosim-recording\",\"version\":2}\n", "rec.jsonl:1: header: version: version 2 is not supported"},
      {header + "{\"rx\":1,\"topic\":\"pose\",\"payload\":\"{}\"}\n", "rec.jsonl:2: frame: ts: missing (required)"},
      {header + "\n{}\n", "rec.jsonl:2: empty line"},
      {header + "{\"rx\":\"x\"}\n", "rec.jsonl:2: frame: rx: expected a number, got \"x\""},
      {header + "nope\n", "rec.jsonl:2: frame: invalid JSON: "},
      {header + "{\"rx\":1,\"topic\":\"a\",\"payload_b64\":\"!!\",\"ts\":\"1\"}\n", "rec.jsonl:2: frame: payload_b64: not valid base64"},
  };
  for (const auto& [text, error] : cases) {
    const RecordingContents c = parse_recording(text, "rec.jsonl");
    EXPECT_FALSE(c.ok) << text;
    EXPECT_EQ(c.error.rfind(error, 0), 0u) << "got: " << c.error << "\nwanted: " << error;
  }
  const RecordingContents missing = read_recording(temp_path("does/not/exist.jsonl"));
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("does/not/exist.jsonl: "), std::string::npos) << missing.error;
}

TEST(Recording, Base64AndUtf8) {
  for (const std::string s : {"", "f", "fo", "foo", "foob", "fooba", "foobar"}) EXPECT_EQ(base64_decode(base64_encode(s)), s);
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_FALSE(base64_decode("Zm8"));
  EXPECT_FALSE(base64_decode("Z=8="));
  EXPECT_TRUE(is_valid_utf8("h\xc3\xa9llo \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // surrogate
  EXPECT_FALSE(is_valid_utf8("\xe2\x82"));          // cut short
}

TEST(Recording, AMatchRecordReadsAsFramesThatAllDecode) {
  match::Match m(test::eurobot2015(), match::MatchConfig{}, match::make_navmesh_navigator);
  for (int i = 0; i < 200 && !m.finished(); ++i) m.step();
  const std::string jsonl = match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"});
  const RecordingContents c = parse_recording(jsonl, "match.jsonl");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.format, "eurosim-record");
  EXPECT_EQ(c.source, "eurobot2015");
  ASSERT_GE(c.frames.size(), 5u * 200u);
  LiveState live;
  double last_rx = 0.0;
  for (const RecordedFrame& f : c.frames) {
    const Decoded d = decode_frame(f.frame);
    ASSERT_EQ(d.problem, Problem::None) << f.frame.topic << " " << f.frame.payload << ": " << d.error;
    EXPECT_EQ(d.timestamp_s, f.rx_s);
    EXPECT_GE(f.rx_s, last_rx);
    last_rx = f.rx_s;
    live.apply(f.rx_s, d);
  }
  EXPECT_EQ(live.counters().invalid, 0u);
  ASSERT_TRUE(live.robot("main"));
  EXPECT_TRUE(live.robot("main")->controller);
  EXPECT_TRUE(live.match());
  // Each payload is the record's object byte for byte; for poses, also what encode writes.
  const auto pose = std::find_if(c.frames.begin(), c.frames.end(), [](const RecordedFrame& f) { return f.frame.topic == "pose"; });
  EXPECT_NE(jsonl.find("\"payload\":" + pose->frame.payload + "}"), std::string::npos) ;
  EXPECT_EQ(encode(*decode_frame(pose->frame).message, 0).payload, pose->frame.payload);
}

TEST(Recording, EveryPayloadOfAMatchRecordIsWhatEncodeWrites) {
  // One writer of the schema: a record's payloads are the bytes the live telemetry sends for the same message.
  for (const bool green : {false, true}) {
    std::string error;
    const std::optional<Map> table = play_as(test::eurobot2015(), green ? Team::Green : Team::Yellow, error);
    ASSERT_TRUE(table) << error;
    const OwnFrame frame = own_frame(*table);  // green: the engine plays the mirror image, the record is in table coordinates
    match::Match m(frame.map, match::MatchConfig{}, match::make_navmesh_navigator);
    for (int i = 0; i < 300 && !m.finished(); ++i) m.step();
    const RecordingContents c =
        parse_recording(match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test", green ? "green" : "yellow", &frame}), "m.jsonl");
    ASSERT_TRUE(c.ok) << c.error;
    std::set<std::string> topics;
    for (const RecordedFrame& f : c.frames) {
      const Decoded d = decode_frame(f.frame);
      ASSERT_TRUE(d.message) << f.frame.payload << ": " << d.error;
      EXPECT_EQ(encode(*d.message, f.rx_s).payload, f.frame.payload);
      EXPECT_EQ(match_record_line(f.rx_s, *d.message),
                "{\"t\":" + nlohmann::json(f.rx_s).dump() + ",\"topic\":\"" + f.frame.topic + "\",\"payload\":" + f.frame.payload + "}\n");
      topics.insert(f.frame.topic);
    }
    EXPECT_EQ(topics, (std::set<std::string>{"controller", "element", "event", "match", "plan", "pose", "score", "sensors"}));
  }
}

TEST(Recording, AMatchRecordIsCheckedAgainstTheMatchRecordsVersion) {
  const auto header = [](const char* format, int version) {
    return "{\"format\":\"" + std::string(format) + "\",\"version\":" + std::to_string(version) + ",\"map\":\"m\"}\n";
  };
  // An unknown version is rejected naming the field, the format and the version this build reads.
  const RecordingContents future = parse_recording(header(kMatchRecordFormat, kMatchRecordVersion + 1), "rec.jsonl");
  EXPECT_FALSE(future.ok);
  EXPECT_EQ(future.error, "rec.jsonl:1: header: version: version " + std::to_string(kMatchRecordVersion + 1) +
                              " is not supported (this build reads \"eurosim-record\" version " +
                              std::to_string(kMatchRecordVersion) + ")");
  const RecordingContents old_recording = parse_recording(header(kRecordingFormat, kRecordingVersion + 1), "rec.jsonl");
  EXPECT_EQ(old_recording.error, "rec.jsonl:1: header: version: version " + std::to_string(kRecordingVersion + 1) +
                                     " is not supported (this build reads \"eurosim-recording\" version " +
                                     std::to_string(kRecordingVersion) + ")");
  // The current version loads, by hand and as the engine writes it.
  const RecordingContents now =
      parse_recording(header(kMatchRecordFormat, kMatchRecordVersion) + match_record_line(1.5, EventMsg{"main", "pick", "x"}), "rec.jsonl");
  ASSERT_TRUE(now.ok) << now.error;
  ASSERT_EQ(now.frames.size(), 1u);
  EXPECT_EQ(decode_frame(now.frames[0].frame).problem, Problem::None);
  match::Match m(test::eurobot2015(), match::MatchConfig{}, match::make_navmesh_navigator);
  m.step();
  const std::string written = match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"});
  EXPECT_EQ(written.rfind("{\"format\":\"eurosim-record\",\"version\":" + std::to_string(kMatchRecordVersion) + ",", 0), 0u) << written;
  EXPECT_TRUE(parse_recording(written, "rec.jsonl").ok);
}

// ---------------------------------------------------------------------------------------------------------
// The command channel.

TEST(Commands, RequestsAndRepliesRoundTrip) {
  const Request requests[] = {{7, MoveTo{{1200.5, 800}}}, {std::nullopt, RotateTo{-1.25}}, {-3, SetActuator{"arm_left", 0.75}},
                              {0, Stop{}}, {kMaxCommandId, GetState{}}};
  for (const Request& r : requests) {
    const std::string text = encode_request(r);
    const DecodedRequest d = decode_request(text, kField);
    ASSERT_EQ(d.problem, Problem::None) << text << ": " << d.error;
    EXPECT_EQ(d.request->id, r.id);
    EXPECT_EQ(d.request->command.index(), r.command.index());
    EXPECT_EQ(encode_request(*d.request), text);
  }
  EXPECT_EQ(encode_request({7, MoveTo{{1200.5, 800}}}), R"({"v":1,"id":7,"cmd":"move_to","x_mm":1200.5,"y_mm":800.0})");
  Reply state{12, true, "", MotorState{{{1500, 1000}, 0.5}, true, 2, {{"arm_left", 0.75}, {"gripper", 0.0}}}};
  const Reply replies[] = {{1, true, "", std::nullopt}, {std::nullopt, false, "move_to: x_mm: 5000 is outside -500..3500", std::nullopt}, state};
  for (const Reply& r : replies) {
    const std::string text = encode_reply(r);
    const DecodedReply d = decode_reply(text, kField);
    ASSERT_EQ(d.problem, Problem::None) << text << ": " << d.error;
    EXPECT_EQ(d.reply->ok, r.ok);
    EXPECT_EQ(d.reply->error, r.error);
    EXPECT_EQ(d.reply->state.has_value(), r.state.has_value());
    EXPECT_EQ(encode_reply(*d.reply), text);
  }
  EXPECT_EQ(encode_reply(state), R"({"v":1,"id":12,"ok":true,"x_mm":1500.0,"y_mm":1000.0,"theta_rad":0.5,"driving":true,)"
                                 R"("queue_length":2,"actuators":{"arm_left":0.75,"gripper":0.0}})");
}

TEST(Commands, BadRequestsAreRejectedWithTheirId) {
  const std::pair<std::string, const char*> cases[] = {
      {R"({"v":1,"id":4,"cmd":"move_to","x_mm":5000,"y_mm":0})", "move_to: x_mm: 5000 is outside -500..3500"},
      {R"({"v":1,"id":4,"cmd":"move_to","x_mm":1})", "move_to: y_mm: missing (required)"},
      {R"({"v":1,"id":4,"cmd":"rotate_to","theta_rad":1e999})", "request: number overflow"},
      {R"({"v":1,"id":4,"cmd":"set_actuator","name":"","angle_rad":1})", "set_actuator: name: must not be empty"},
      {R"({"v":1,"id":4,"cmd":"set_actuator","name":")" + std::string(65, 'a') + R"(","angle_rad":1})",
       "set_actuator: name: too long (65 bytes, at most 64)"},
      {R"({"v":1,"id":4,"cmd":"fly"})", "request: cmd: unknown command \"fly\""},
      {R"({"v":1,"id":4})", "request: cmd: missing (required)"},
      {R"({"id":4,"cmd":"stop"})", "request: v: missing"},
      {R"({"v":1,"id":"4","cmd":"stop"})", "request: id: expected an integer, got \"4\""},
      {R"({"v":1,"id":1e300,"cmd":"stop"})", "request: id: expected an integer"},
      {R"({"v":1,"id":9007199254740992,"cmd":"stop"})", "request: id: 9007199254740992 is outside"},
      {"[]", "request: expected a JSON object"},
      {std::string(kMaxCommandBytes + 1, ' '), "request: 16385 bytes is over the limit of 16384"},
  };
  for (const auto& [text, error] : cases) {
    const DecodedRequest d = decode_request(text, kField);
    EXPECT_NE(d.problem, Problem::None) << text;
    EXPECT_FALSE(d.request);
    EXPECT_EQ(d.error.rfind(error, 0), 0u) << "got: " << d.error << "\nwanted: " << error;
    const Reply r = rejection_reply(d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, d.error);
  }
  EXPECT_EQ(rejection_reply(decode_request(R"({"v":1,"id":4,"cmd":"fly"})", kField)).id, 4);
  const DecodedReply bad = decode_reply(R"({"v":1,"ok":true,"x_mm":1,"y_mm":1,"theta_rad":0,"driving":true})", kField);
  EXPECT_EQ(bad.error, "reply: queue_length: missing (required)");
}
