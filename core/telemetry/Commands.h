#pragma once
/// The MotorController request/reply channel (thesis sections 3.3 and 4.4): the AI queues moves to
/// Position(x, y), turns on the spot, sets actuator angles, stops, and polls position and driving state.
/// ZeroMQ REQ/REP, one JSON object per message; this file is the pure part (encode/decode both directions,
/// with every check an untrusted peer needs). docs/telemetry.md section "Command channel" is the reference.
///
///   requests  {"v": 1, "id": int?, "cmd": "move_to", "x_mm": num, "y_mm": num}
///             {"v": 1, "id": int?, "cmd": "rotate_to", "theta_rad": num}
///             {"v": 1, "id": int?, "cmd": "set_actuator", "name": str, "angle_rad": num}
///             {"v": 1, "id": int?, "cmd": "stop"}
///             {"v": 1, "id": int?, "cmd": "get_state"}
///   replies   {"v": 1, "id": int?, "ok": true}
///             {"v": 1, "id": int?, "ok": false, "error": str}
///             get_state: {"v": 1, "id": int?, "ok": true, "x_mm", "y_mm", "theta_rad", "driving": bool,
///                         "queue_length": int, "actuators": {name: angle_rad}}
/// "id" is chosen by the client and echoed unchanged (omitted when the request had none).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/telemetry/Telemetry.h"

namespace eurosim::telemetry {

/// Larger requests and replies are rejected. [Units: bytes]
inline constexpr std::size_t kMaxCommandBytes = 16 * 1024;
/// Request ids are integers in [-kMaxCommandId, kMaxCommandId] (exact in every JSON implementation).
inline constexpr std::int64_t kMaxCommandId = (std::int64_t{1} << 53) - 1;
/// Actuator names are 1..kMaxActuatorNameBytes bytes, without control characters. [Units: bytes]
inline constexpr std::size_t kMaxActuatorNameBytes = 64;
/// Moves (move_to and rotate_to) EuroSim's emulated MotorController queues at most: one more is refused with
/// `ok: false` and "queue full" (see docs/telemetry.md); a real robot may choose a smaller queue.
inline constexpr int kMaxMotionQueue = 1000;
/// Actuators the emulated MotorController keeps at most: set_actuator for a further name is refused.
inline constexpr std::size_t kMaxActuators = 32;

struct MoveTo {
  Vec2 target_mm;  ///< within the field plus kFieldMarginMm
};
struct RotateTo {
  double theta_rad = 0.0;  ///< finite
};
struct SetActuator {
  std::string name;
  double angle_rad = 0.0;  ///< finite
};
struct Stop {};
struct GetState {};
using Command = std::variant<MoveTo, RotateTo, SetActuator, Stop, GetState>;

/// "move_to", "rotate_to", "set_actuator", "stop", "get_state".
const char* command_name(const Command& c);

struct Request {
  std::optional<std::int64_t> id;
  Command command;
};

/// What get_state reports.
struct MotorState {
  Pose pose;
  bool driving = false;
  int queue_length = 0;                                  ///< moves still queued [Limit: >= 0]
  std::vector<std::pair<std::string, double>> actuators;  ///< name → angle_rad, in the reply's key order
};

struct Reply {
  std::optional<std::int64_t> id;
  bool ok = true;
  std::string error;                ///< when !ok
  std::optional<MotorState> state;  ///< get_state's answer
};

std::string encode_request(const Request& r);
std::string encode_reply(const Reply& r);

struct DecodedRequest {
  std::optional<Request> request;
  std::optional<std::int64_t> id;  ///< the request's id when it could be read, even if the rest was bad
  Problem problem = Problem::None;
  std::string error;               ///< `move_to: x_mm: 5000 is outside -500..3500`
  int version = 0;
};
struct DecodedReply {
  std::optional<Reply> reply;
  Problem problem = Problem::None;
  std::string error;
  int version = 0;
};

/// Never throws. Positions are checked against `field` plus kFieldMarginMm, angles must be finite.
DecodedRequest decode_request(std::string_view text, const FieldSpec& field);
DecodedReply decode_reply(std::string_view text, const FieldSpec& field);

/// The reply a server sends for a request it could not decode: ok false, the decoder's message, its id.
Reply rejection_reply(const DecodedRequest& d);

/// The reply to a request that did not come as exactly one frame: ok false, no id (nothing was decoded).
std::string bad_framing_reply(std::size_t frames);

}  // namespace eurosim::telemetry
