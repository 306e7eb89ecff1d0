#include "core/telemetry/Commands.h"

#include <array>

#include "core/common/JsonReader.h"
#include "core/common/Text.h"
#include "core/telemetry/PayloadReader.h"

namespace eurosim::telemetry {
namespace {

using detail::OJson;
using detail::PayloadReader;

constexpr std::array<const char*, 5> kCommandNames = {"move_to", "rotate_to", "set_actuator", "stop", "get_state"};
constexpr std::int64_t kMaxQueueLength = 1'000'000;

OJson header(const std::optional<std::int64_t>& id) {
  OJson j = {{"v", kProtocolVersion}};
  if (id) j["id"] = *id;
  return j;
}

void add_fields(OJson& j, const MoveTo& c) {
  j["x_mm"] = c.target_mm.x;
  j["y_mm"] = c.target_mm.y;
}
void add_fields(OJson& j, const RotateTo& c) { j["theta_rad"] = c.theta_rad; }
void add_fields(OJson& j, const SetActuator& c) {
  j["name"] = c.name;
  j["angle_rad"] = c.angle_rad;
}
void add_fields(OJson&, const Stop&) {}
void add_fields(OJson&, const GetState&) {}

Command read_command(std::size_t index, PayloadReader& r) {
  switch (index) {
    case 0: return MoveTo{r.position("x_mm", "y_mm")};
    case 1: return RotateTo{r.finite("theta_rad")};
    case 2: {
      SetActuator s;
      s.name = r.string("name", true, false, kMaxActuatorNameBytes);
      s.angle_rad = r.finite("angle_rad");
      return s;
    }
    case 3: return Stop{};
    default: return GetState{};
  }
}

std::optional<std::int64_t> read_id(PayloadReader& r) {
  if (!r.member("id", false)) return std::nullopt;
  const std::int64_t id = r.integer("id", -kMaxCommandId, kMaxCommandId);
  return r.ok() ? std::optional<std::int64_t>(id) : std::nullopt;
}

/// The common start of both directions: the size, the JSON object, its version and its id.
template <class Decoded>
OJson open_message(std::string_view text, const char* context, Decoded& d) {
  if (text.size() > kMaxCommandBytes) {
    d.problem = Problem::Oversized;
    d.error = std::string(context) + ": " + std::to_string(text.size()) + " bytes is over the limit of " +
              std::to_string(kMaxCommandBytes);
    return OJson();
  }
  return detail::parse_object(text, context, d.problem, d.error);
}

MotorState read_state(PayloadReader& r) {
  MotorState s;
  s.pose.position_mm = r.position("x_mm", "y_mm");
  s.pose.theta_rad = r.finite("theta_rad");
  s.driving = r.boolean("driving");
  s.queue_length = static_cast<int>(r.integer("queue_length", 0, kMaxQueueLength));
  s.actuators = r.angles("actuators", true);
  return s;
}

}  // namespace

const char* command_name(const Command& c) { return kCommandNames[c.index()]; }

std::string encode_request(const Request& r) {
  OJson j = header(r.id);
  j["cmd"] = command_name(r.command);
  std::visit([&j](const auto& c) { add_fields(j, c); }, r.command);
  return dump_json(j);
}

std::string encode_reply(const Reply& r) {
  OJson j = header(r.id);
  j["ok"] = r.ok;
  if (!r.ok) j["error"] = r.error;
  if (r.ok && r.state) {
    const MotorState& s = *r.state;
    j["x_mm"] = s.pose.position_mm.x;
    j["y_mm"] = s.pose.position_mm.y;
    j["theta_rad"] = s.pose.theta_rad;
    j["driving"] = s.driving;
    j["queue_length"] = s.queue_length;
    OJson a = OJson::object();
    for (const auto& [name, angle] : s.actuators) a[name] = angle;
    j["actuators"] = a;
  }
  return dump_json(j);
}

DecodedRequest decode_request(std::string_view text, const FieldSpec& field) {
  DecodedRequest d;
  const OJson j = open_message(text, "request", d);
  if (d.problem != Problem::None) return d;
  PayloadReader head("request", j, field);
  d.version = head.version();
  d.id = read_id(head);
  const std::string cmd = head.string("cmd");
  std::size_t index = kCommandNames.size();
  for (std::size_t i = 0; i < kCommandNames.size(); ++i) {
    if (cmd == kCommandNames[i]) index = i;
  }
  if (head.ok() && index == kCommandNames.size()) {
    head.fail(Problem::BadField, "cmd",
              "unknown command " + quote_for_message(cmd) + " (expected move_to, rotate_to, set_actuator, stop or get_state)");
  }
  if (!head.ok()) {
    d.problem = head.problem();
    d.error = head.error();
    return d;
  }
  PayloadReader r(kCommandNames[index], j, field);
  Command c = read_command(index, r);
  d.problem = r.problem();
  d.error = r.error();
  if (r.ok()) d.request = Request{d.id, std::move(c)};
  return d;
}

DecodedReply decode_reply(std::string_view text, const FieldSpec& field) {
  DecodedReply d;
  const OJson j = open_message(text, "reply", d);
  if (d.problem != Problem::None) return d;
  PayloadReader r("reply", j, field);
  d.version = r.version();
  Reply reply;
  reply.id = read_id(r);
  reply.ok = r.boolean("ok");
  if (r.ok() && !reply.ok) reply.error = r.string("error", true, true, detail::kMaxTextBytes);
  if (r.ok() && reply.ok && r.member("x_mm", false)) reply.state = read_state(r);
  d.problem = r.problem();
  d.error = r.error();
  if (r.ok()) d.reply = std::move(reply);
  return d;
}

Reply rejection_reply(const DecodedRequest& d) {
  Reply r;
  r.id = d.id;
  r.ok = false;
  // The decoders' messages are printable and short enough already; the reply must be a valid text field.
  r.error = d.error.empty() ? std::string("request: not a valid request") : printable(d.error, detail::kMaxTextBytes);
  return r;
}

std::string bad_framing_reply(std::size_t frames) {
  Reply r;
  r.ok = false;
  r.error = "request: expected one frame (one JSON object), got " + std::to_string(frames);
  return encode_reply(r);
}

}  // namespace eurosim::telemetry
