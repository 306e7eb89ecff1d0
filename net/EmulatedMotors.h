#pragma once
/// The emulated MotorController: what the robot's motor board does with the command channel's requests.
/// move_to targets are queued and executed one after the other with the motion model (rotate on the spot
/// towards the target, then drive straight, trapezoidal profiles); rotate_to queues a turn on the spot;
/// stop halts at once (the emulator does not model braking) and clears the queue; set_actuator stores an
/// angle. The queue holds at most telemetry::kMaxMotionQueue moves and the robot at most kMaxActuators
/// actuators: further ones are refused with ok false. No sockets and no clock: the caller passes the time,
/// so it is tested like any core class.
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "core/motion/MotionModel.h"
#include "core/telemetry/Commands.h"

namespace eurosim::net {

class EmulatedMotors {
 public:
  EmulatedMotors(const motion::MotionParams& params, const Pose& start);

  /// Runs the queued motions up to time `t_s` (non-decreasing). [Units: s]
  void advance_to(double t_s);
  /// Executes one decoded request at time `t_s` and returns its reply (id echoed).
  telemetry::Reply handle(const telemetry::Request& request, double t_s);

  /// The pose at the last advance_to / handle time.
  Pose pose() const { return active_ ? pose_at(now_s_) : pose_; }
  bool driving() const { return active_; }
  int queue_length() const { return static_cast<int>(queue_.size()); }
  const std::vector<std::pair<std::string, double>>& actuators() const { return actuators_; }
  /// The angle of actuator `name`, 0 when it was never set. [Units: rad]
  double actuator(const std::string& name) const;
  /// The target of the current move ("x,y" in mm), empty at rest.
  std::string target() const;
  telemetry::MotorState state() const;

 private:
  struct Motion {
    bool rotate_only = false;
    Vec2 target_mm;
    double theta_rad = 0.0;
  };
  void begin(const Motion& m, double t_s);
  Pose pose_at(double t_s) const;

  motion::MotionParams params_;
  Pose pose_;                      // now, or at the start of the active motion
  std::deque<Motion> queue_;
  bool active_ = false;
  Motion current_;
  motion::MotionPlan plan_;        // the active drive (rotate then drive)
  double turn_from_rad_ = 0.0;     // the active rotate_to
  double turn_by_rad_ = 0.0;
  double start_s_ = 0.0;
  double now_s_ = 0.0;
  double duration_s_ = 0.0;
  std::vector<std::pair<std::string, double>> actuators_;
};

}  // namespace eurosim::net
