#include "net/RemoteMotors.h"

#include "core/telemetry/Commands.h"

namespace eurosim::net {

RemoteMotors::RemoteMotors(CommandClientOptions options, FieldSpec field) : client_(std::move(options)), field_(field) {}

bool RemoteMotors::send(const telemetry::Command& c, telemetry::Reply* reply) {
  telemetry::Request r;
  r.id = next_id_++;
  r.command = c;
  const CommandResult result = client_.request(telemetry::encode_request(r));
  unreachable_ = !result.ok;
  if (!result.ok) {
    error_ = result.error;
    return false;
  }
  ++answered_;
  const telemetry::DecodedReply d = telemetry::decode_reply(result.reply, field_);
  if (!d.reply) {
    error_ = "bad reply to " + std::string(telemetry::command_name(c)) + ": " + d.error;
    return false;
  }
  if (!d.reply->ok) {
    error_ = std::string(telemetry::command_name(c)) + " refused: " + d.reply->error;
    return false;
  }
  if (reply != nullptr) *reply = *d.reply;
  return true;
}

bool RemoteMotors::drive(const std::vector<Vec2>& waypoints) {
  for (const Vec2& w : waypoints) {
    if (!send(telemetry::MoveTo{w})) return false;
  }
  return true;
}

bool RemoteMotors::stop() { return send(telemetry::Stop{}); }

bool RemoteMotors::poll(Pose& pose, bool& moving) {
  telemetry::Reply reply;
  if (!send(telemetry::GetState{}, &reply)) return false;
  if (!reply.state) {
    error_ = "get_state reply without a state";
    return false;
  }
  pose = reply.state->pose;
  moving = reply.state->driving || reply.state->queue_length > 0;
  return true;
}

}  // namespace eurosim::net
