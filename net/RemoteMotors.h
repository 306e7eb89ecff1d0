#pragma once
/// match::Motors over the MotorController API: our robot's drives on a real robot (or `eurosim robot`), so
/// that the same AI that plays simulated matches drives the real one (`eurosim sim --robot ENDPOINT`).
/// Each drive is a series of move_to requests, each poll a get_state request.
#include <memory>
#include <string>

#include "net/CommandClient.h"
#include "core/match/Motors.h"
#include "core/telemetry/Commands.h"
#include "core/world/Map.h"

namespace eurosim::net {

class RemoteMotors final : public match::Motors {
 public:
  /// `field` bounds the positions the robot may report.
  RemoteMotors(CommandClientOptions options, FieldSpec field);
  bool drive(const std::vector<Vec2>& waypoints) override;
  bool stop() override;
  bool poll(Pose& pose, bool& moving) override;
  const std::string& error() const override { return error_; }

  /// Requests the robot answered so far (with any reply, even a refusal): 0 means it was never reached.
  std::uint64_t answered() const { return answered_; }
  /// True when the latest request got no reply at all (the robot is lost, or was never there).
  bool unreachable() const { return unreachable_; }

 private:
  /// Sends one request; false (error_ set) on no reply or an error reply.
  bool send(const telemetry::Command& c, telemetry::Reply* reply = nullptr);

  CommandClient client_;
  FieldSpec field_;
  std::int64_t next_id_ = 1;
  std::string error_;
  std::uint64_t answered_ = 0;
  bool unreachable_ = false;
};

}  // namespace eurosim::net
