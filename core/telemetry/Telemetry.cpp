#include "core/telemetry/Telemetry.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/common/JsonReader.h"
#include "core/telemetry/PayloadReader.h"
#include "core/telemetry/PayloadWriter.h"

namespace eurosim::telemetry {
namespace {

using detail::OJson;
using detail::PayloadReader;

constexpr std::array<const char*, kTopicCount> kTopicNames = {"pose",  "sensors",  "actuators", "controller", "plan",
                                                              "match", "opponent", "event",     "element",    "score"};
/// Sensor readings above this are not distances but garbage. [Units: mm]
constexpr double kMaxSensorMm = 100'000.0;
constexpr std::int64_t kMaxScore = 1'000'000;
constexpr std::int64_t kMaxQueueLength = 1'000'000;

// --- decoding: one function per topic, reading every field in a straight line -----------------------------

Message read_pose(PayloadReader& r) {
  PoseMsg m;
  m.robot = r.string("robot");
  m.pose.position_mm = r.position("x_mm", "y_mm");
  m.pose.theta_rad = r.finite("theta_rad");
  m.moving = r.boolean("moving", false);
  return m;
}

Message read_sensors(PayloadReader& r) {
  SensorsMsg m;
  m.robot = r.string("robot");
  m.front_mm = r.number("front_mm", 0.0, kMaxSensorMm);
  m.rear_left_mm = r.number("rear_left_mm", 0.0, kMaxSensorMm);
  m.rear_right_mm = r.number("rear_right_mm", 0.0, kMaxSensorMm);
  return m;
}

Message read_actuators(PayloadReader& r) {
  ActuatorsMsg m;
  m.robot = r.string("robot");
  m.gripper_closed = r.boolean("gripper_closed");
  m.arm_out = r.boolean("arm_out");
  m.angles_rad = r.angles("angles_rad", false);
  return m;
}

Message read_controller(PayloadReader& r) {
  ControllerMsg m;
  m.robot = r.string("robot");
  m.state = r.string("state");
  m.target = r.string("target", false, true);
  m.driving = r.boolean("driving", false);
  m.queue_length = static_cast<int>(r.integer("queue_length", 0, kMaxQueueLength, false));
  m.gripper_closed = r.boolean("gripper_closed", false);
  m.arm_out = r.boolean("arm_out", false);
  m.final_drive = r.boolean("final_drive", false);
  return m;
}

Message read_plan(PayloadReader& r) {
  PlanMsg m;
  m.robot = r.string("robot");
  m.target = r.string("target", true, true);
  if (const OJson* steps = r.list("steps")) {
    for (std::size_t i = 0; i < steps->size() && r.ok(); ++i) {
      m.steps.push_back(r.string_value((*steps)[i], index_path("steps", i), false, detail::kMaxNameBytes));
    }
  }
  if (const OJson* path = r.list("path_mm")) {
    for (std::size_t i = 0; i < path->size() && r.ok(); ++i) m.path_mm.push_back(r.point((*path)[i], index_path("path_mm", i)));
  }
  return m;
}

Message read_match(PayloadReader& r) {
  MatchMsg m;
  m.time_s = r.number("time_s", 0.0, kMaxMatchTimeS);
  m.score = static_cast<int>(r.integer("score", -kMaxScore, kMaxScore));
  m.opponent_score = static_cast<int>(r.integer("opponent_score", -kMaxScore, kMaxScore));
  m.team = r.string("team", false);
  if (r.ok() && !m.team.empty() && m.team != "yellow" && m.team != "green") {
    r.fail(Problem::BadField, "team", quote_for_message(m.team) + " is not a team (expected \"yellow\" or \"green\")");
  }
  return m;
}

Message read_opponent(PayloadReader& r) {
  OpponentMsg m;
  m.position_mm = r.position("x_mm", "y_mm");
  m.radius_mm = r.number("radius_mm", 1.0, 1000.0);
  m.source = r.string("source", false);
  return m;
}

Message read_event(PayloadReader& r) {
  EventMsg m;
  m.robot = r.string("robot");
  m.kind = r.string("kind");
  m.detail = r.string("detail", true, true, detail::kMaxTextBytes);
  return m;
}

Message read_element(PayloadReader& r) {
  ElementMsg m;
  m.id = r.string("id");
  m.position_mm = r.position("x_mm", "y_mm");
  m.held_by = r.string("held_by", false, true);
  m.upright = r.boolean("upright", false, true);
  m.popcorn = static_cast<int>(r.integer("popcorn", 0, 1000, false));
  m.closed = r.boolean("closed", false);
  m.stack = static_cast<int>(r.integer("stack", -1, 1000, false, -1));
  m.level = static_cast<int>(r.integer("level", 0, 1000, false));
  m.walkway = static_cast<int>(r.integer("walkway", -1, 1000, false, -1));
  m.steps_covered = static_cast<int>(r.integer("steps_covered", 0, 4, false));
  m.placed = r.boolean("placed", false);
  return m;
}

Message read_score(PayloadReader& r) {
  ScoreMsg m;
  m.team = r.string("team");
  if (r.ok() && m.team != "yellow" && m.team != "green") {
    r.fail(Problem::BadField, "team", quote_for_message(m.team) + " is not a team (expected \"yellow\" or \"green\")");
  }
  for (auto [key, field] : {std::pair{"stands", &m.stands}, {"spotlights", &m.spotlights}, {"clapperboards", &m.clapperboards},
                            {"popcorn", &m.popcorn}, {"carpets", &m.carpets}, {"climbing", &m.climbing}, {"bonus", &m.bonus},
                            {"penalties", &m.penalties}, {"total", &m.total}}) {
    *field = static_cast<int>(r.integer(key, -kMaxScore, kMaxScore));
  }
  return m;
}

using TopicReader = Message (*)(PayloadReader&);
constexpr std::array<TopicReader, kTopicCount> kReaders = {read_pose,     read_sensors, read_actuators, read_controller,
                                                           read_plan,     read_match,   read_opponent,  read_event,
                                                           read_element,  read_score};

Decoded rejected(Problem p, std::string error) {
  Decoded d;
  d.problem = p;
  d.error = std::move(error);
  return d;
}

}  // namespace

const char* to_string(Topic t) { return kTopicNames[static_cast<std::size_t>(t)]; }

std::optional<Topic> parse_topic(std::string_view name) {
  for (std::size_t i = 0; i < kTopicNames.size(); ++i) {
    if (name == kTopicNames[i]) return static_cast<Topic>(i);
  }
  return std::nullopt;
}

Topic topic_of(const Message& m) { return static_cast<Topic>(m.index()); }

const char* to_string(Problem p) {
  switch (p) {
    case Problem::None: return "none";
    case Problem::Oversized: return "oversized";
    case Problem::BadTopic: return "bad topic";
    case Problem::BadJson: return "bad JSON";
    case Problem::BadVersion: return "bad version";
    case Problem::BadField: return "bad field";
    case Problem::OutOfRange: return "out of range";
    case Problem::BadTimestamp: return "bad timestamp";
  }
  return "?";
}

std::string format_timestamp(double seconds) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), seconds);
  return std::string(buf.data(), res.ptr);
}

std::optional<double> parse_timestamp(std::string_view text) {
  if (text.empty() || text.size() > kMaxTimestampBytes) return std::nullopt;
  double v = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(v) || v < 0.0 || v > kMaxClockS) return std::nullopt;
  return v;
}

std::string quote_for_message(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  out += text.size() > kShown ? "\"..." : "\"";
  return out;
}

Frame encode(const Message& m, double timestamp_s) {
  return {to_string(topic_of(m)), dump_json(detail::payload_json(m)), format_timestamp(timestamp_s)};
}

Decoded decode(std::string_view topic, std::string_view payload, std::string_view timestamp, const FieldSpec& field) {
  // 1. Cheap checks first: a hostile sender must not make us parse 64 KiB of JSON for an unknown topic.
  const std::optional<Topic> t = parse_topic(topic);
  if (!t) {
    return rejected(Problem::BadTopic, "topic: unknown topic " + quote_for_message(topic) +
                                           " (expected pose, sensors, actuators, controller, plan, match, opponent, event, element or score)");
  }
  const std::string name = to_string(*t);
  if (payload.size() > kMaxPayloadBytes) {
    return rejected(Problem::Oversized, name + ": payload of " + std::to_string(payload.size()) +
                                            " bytes is over the limit of " + std::to_string(kMaxPayloadBytes));
  }
  const std::optional<double> ts = parse_timestamp(timestamp);
  if (!ts) {
    return rejected(Problem::BadTimestamp, name + ": timestamp: expected seconds in 0..1e11 as a decimal number, got " +
                                               quote_for_message(timestamp));
  }
  // 2. The JSON object, its version, then the topic's fields.
  Decoded d;
  d.timestamp_s = *ts;
  const OJson j = detail::parse_object(payload, name.c_str(), d.problem, d.error);
  if (d.problem != Problem::None) return d;
  PayloadReader r(name.c_str(), j, field);
  d.version = r.version();
  Message m = r.ok() ? kReaders[static_cast<std::size_t>(*t)](r) : Message{};
  d.problem = r.problem();
  d.error = r.error();
  if (r.ok()) d.message = std::move(m);
  return d;
}

}  // namespace eurosim::telemetry
