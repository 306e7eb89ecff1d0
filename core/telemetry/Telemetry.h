#pragma once
/// The telemetry protocol between a robot (or `eurosim robot`, the emulator) and EuroSim's live view:
/// ZeroMQ PUB/SUB multipart messages `[topic][JSON payload][timestamp]` (the framing PlotJuggler's ZeroMQ
/// plugin reads). This file is the pure part, with no sockets: encoding and decoding one message, with every
/// check an untrusted sender needs. docs/telemetry.md is the reference for robot-side implementations.
///
/// Schema (protocol version 1; every payload is a JSON object carrying "v": 1; unknown fields are ignored;
/// a payload whose "v" is another number is rejected as BadVersion and counted apart):
///   pose        {"robot": str, "x_mm": num, "y_mm": num, "theta_rad": num, "moving": bool?}
///   sensors     {"robot": str, "front_mm": num, "rear_left_mm": num, "rear_right_mm": num}
///   actuators   {"robot": str, "gripper_closed": bool, "arm_out": bool, "angles_rad": {name: num}?}
///   controller  {"robot": str, "state": str, "target": str?, "gripper_closed": bool?, "arm_out": bool?,
///                "final_drive": bool?, "driving": bool?, "queue_length": int?}
///                (driving and queue_length are written only when one of them is set: true or > 0)
///   plan        {"robot": str, "target": str, "steps": [str], "path_mm": [[x, y], ...]}
///   match       {"time_s": num, "score": int, "opponent_score": int}
///   opponent    {"x_mm": num, "y_mm": num, "radius_mm": num, "source": str?}
///   event       {"robot": str, "kind": str, "detail": str}
/// The timestamp part is the sender's clock as ASCII seconds ("12.345"). Match records (`eurosim sim
/// --record`) use the same topics and payloads, one `{"t": s, "topic": ..., "payload": {...}}` per line;
/// one writer (PayloadWriter.h) makes the payloads of both.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/world/Geometry.h"
#include "core/world/Map.h"

namespace eurosim::telemetry {

inline constexpr int kProtocolVersion = 1;
/// Larger payloads are rejected (and the subscriber socket drops them: ZMQ_MAXMSGSIZE). [Units: bytes]
inline constexpr std::size_t kMaxPayloadBytes = 64 * 1024;

enum class Topic : std::uint8_t { Pose, Sensors, Actuators, Controller, Plan, Match, Opponent, Event, Element, Score };
inline constexpr int kTopicCount = 10;
const char* to_string(Topic t);
std::optional<Topic> parse_topic(std::string_view name);

struct PoseMsg {
  std::string robot;
  Pose pose;
  bool moving = false;
};
struct SensorsMsg {
  std::string robot;
  double front_mm = 0.0;
  double rear_left_mm = 0.0;
  double rear_right_mm = 0.0;
};
struct ActuatorsMsg {
  std::string robot;
  bool gripper_closed = false;
  bool arm_out = false;
  std::vector<std::pair<std::string, double>> angles_rad;  ///< in the payload's key order
};
struct ControllerMsg {
  std::string robot;
  std::string state;
  std::string target;
  bool driving = false;
  int queue_length = 0;
  bool gripper_closed = false;
  bool arm_out = false;
  bool final_drive = false;
};
struct PlanMsg {
  std::string robot;
  std::string target;
  std::vector<std::string> steps;
  std::vector<Vec2> path_mm;
};
struct MatchMsg {
  double time_s = 0.0;
  int score = 0;
  int opponent_score = 0;
  std::string team;  ///< our colour, "yellow" or "green"; empty when not given (older senders)
};
struct OpponentMsg {
  Vec2 position_mm;
  double radius_mm = 150.0;
  std::string source;  ///< e.g. "lidar", "sensors"; empty when not given
};
struct EventMsg {
  std::string robot;
  std::string kind;
  std::string detail;
};

/// One game element's state, sent when it changes (picked, released, stacked, flipped, filled, laid), so a
/// viewer's board shows every element where it is. `id` is the element's name in the map.
struct ElementMsg {
  std::string id;
  Vec2 position_mm;           ///< within the field + margin
  std::string held_by;        ///< the robot holding it, "" when on the table
  bool upright = true;
  int popcorn = 0;            ///< cups and machines [Limit: 0..1000]
  bool closed = false;        ///< clapperboards
  int stack = -1;             ///< stack number, -1 when not stacked [Limit: -1..1000]
  int level = 0;              ///< place in its stack, 0 = bottom [Limit: 0..1000]
  int walkway = -1;           ///< carpets: the stairway zone it lies on, -1 when none [Limit: -1..1000]
  int steps_covered = 0;      ///< carpets [Limit: 0..4]
  bool placed = false;        ///< put down on purpose (a delivered cup)
};

/// One team's score per rule (docs/rules.md), sent when it changes.
struct ScoreMsg {
  std::string team;  ///< "yellow" or "green"
  int stands = 0, spotlights = 0, clapperboards = 0, popcorn = 0, carpets = 0, climbing = 0, bonus = 0, penalties = 0;
  int total = 0;
};

using Message = std::variant<PoseMsg, SensorsMsg, ActuatorsMsg, ControllerMsg, PlanMsg, MatchMsg, OpponentMsg, EventMsg,
                             ElementMsg, ScoreMsg>;
Topic topic_of(const Message& m);

/// The three parts of one ZeroMQ message.
struct Frame {
  std::string topic;
  std::string payload;
  std::string timestamp;
};

/// Encodes `m` sent at `timestamp_s` (the sender's clock). Deterministic: the same message gives the same bytes.
Frame encode(const Message& m, double timestamp_s);

/// Why a message was rejected (each counted separately by the live view).
enum class Problem : std::uint8_t {
  None,
  Oversized,    ///< payload over kMaxPayloadBytes
  BadTopic,     ///< not one of the topics above
  BadJson,      ///< not a JSON object
  BadVersion,   ///< "v" missing or not kProtocolVersion
  BadField,     ///< a required field missing or of the wrong type
  OutOfRange,   ///< NaN, infinity, or a position outside the field (with a margin of kFieldMarginMm)
  BadTimestamp, ///< the timestamp part is not a finite number of seconds
};
const char* to_string(Problem p);
inline constexpr int kProblemCount = 8;  ///< Problem values, None included
inline constexpr double kFieldMarginMm = 500.0;
/// Longest accepted timestamp part. [Units: bytes]
inline constexpr std::size_t kMaxTimestampBytes = 32;
/// Largest timestamp and receive time: a Unix clock in seconds until the year 5138. [Units: s]
inline constexpr double kMaxClockS = 1e11;
/// Largest match time (`match` time_s, a match record's "t"). [Units: s]
inline constexpr double kMaxMatchTimeS = 1'000'000.0;

/// The timestamp part for `seconds`: the shortest decimal text that reads back as the same double ("12.345").
std::string format_timestamp(double seconds);
/// Reads a timestamp part: a decimal number of seconds in [0, kMaxClockS] with nothing around it.
std::optional<double> parse_timestamp(std::string_view text);
/// `text` quoted for messages, cut after 40 bytes, with control and non-ASCII bytes as \xNN.
std::string quote_for_message(std::string_view text);

struct Decoded {
  std::optional<Message> message;
  double timestamp_s = 0.0;
  Problem problem = Problem::None;
  std::string error;  ///< what was wrong, naming the field: `pose: x_mm: expected a number, got "abc"`
  int version = 0;    ///< the payload's "v" when it had one (for "unknown version" reports)
};

/// Decodes one message. Never throws; every rejection has a Problem and a message. Positions are checked
/// against `field` (plus kFieldMarginMm); angles and distances must be finite.
Decoded decode(std::string_view topic, std::string_view payload, std::string_view timestamp, const FieldSpec& field);

}  // namespace eurosim::telemetry
