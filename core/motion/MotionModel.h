#pragma once
/// The robot's motion (thesis section 4.4.1, eq. 4.2–4.4): every move first rotates on the spot towards the
/// next waypoint, then drives straight to it; both with trapezoidal velocity profiles (accelerate, cruise,
/// decelerate; a triangle when the distance is too short to reach the top speed). The same closed forms give
/// the planner's time estimates and the simulated execution, so the two agree.
#include <vector>

#include "core/world/Geometry.h"
#include "core/world/Map.h"

namespace eurosim::motion {

/// Limits and actuator timings of a robot, with units in the names.
struct MotionParams {
  double max_speed_mm_s = 500.0;          ///< [Limit: > 0]
  double max_accel_mm_s2 = 800.0;         ///< also the deceleration [Limit: > 0]
  double max_turn_rad_s = 3.0;            ///< [Limit: > 0]
  double max_turn_accel_rad_s2 = 6.0;     ///< [Limit: > 0]
  double gripper_open_s = 0.5;            ///< open the stand grippers
  double gripper_close_s = 0.5;           ///< close them around a stand
  double grip_settle_s = 0.5;             ///< position the stand between the grippers
  double cup_grab_s = 1.0;                ///< take a cup
  double release_s = 1.0;                 ///< open everything and back off from a delivered load
  double side_arm_s = 0.75;               ///< move a side arm out (or in) for a clapperboard
  double bulb_lift_s = 1.0;               ///< lift the bulb from its platform onto the stack
  double machine_lever_s = 2.0;           ///< work a popcorn machine's lever until the cup is full or it is empty
  double pour_s = 1.5;                    ///< tip the cup over the basket and set it down
  double carpet_drop_s = 2.0;             ///< face the stairs and unroll a carpet over the 4 steps
  double climb_settle_s = 3.0;            ///< settle on the top step after the drive up

  /// Speeds from the map's robot, default actuator timings.
  static MotionParams from(const RobotSpec& robot);
  /// Handling times of the GOAP actions (what the planner adds to travel).
  double pick_stand_s() const { return gripper_open_s + grip_settle_s + gripper_close_s; }
  double pick_cup_s() const { return cup_grab_s; }
  double deliver_s() const { return release_s; }
  double flip_clapper_s() const { return 2.0 * side_arm_s; }
  double pick_bulb_s() const { return bulb_lift_s; }
  double build_s() const { return release_s; }
  double collect_popcorn_s() const { return machine_lever_s; }
  double deliver_cup_s() const { return release_s; }
  double empty_popcorn_s() const { return pour_s; }
  double lay_carpet_s() const { return carpet_drop_s; }
  double climb_s() const { return climb_settle_s; }
};

/// Duration of a rest-to-rest move over `distance` with speed limit `v` and acceleration `a`. [Units: s]
double profile_time(double distance, double v, double a);

/// Distance covered `t` seconds into that move (clamped to [0, distance]).
double profile_position(double t, double distance, double v, double a);

/// Smallest signed angle from `from` to `to`, in (−π, π].
double angle_between(double from_rad, double to_rad);

/// One piece of a motion: a rotation on the spot or a straight drive.
struct MotionSegment {
  enum class Kind : std::uint8_t { Rotate, Drive } kind = Kind::Drive;
  Pose start;
  Pose end;
  double duration_s = 0.0;
};

/// The rotate-then-drive motion through a list of waypoints, from a pose at rest.
class MotionPlan {
 public:
  MotionPlan() = default;
  MotionPlan(const MotionParams& p, const Pose& start, const std::vector<Vec2>& waypoints_mm);

  double duration_s() const { return duration_s_; }
  /// The pose `t` seconds after the start (the end pose after the end).
  Pose pose_at(double t) const;
  /// Direction of travel at time t: +1 driving forwards, 0 rotating or at rest.
  int driving_at(double t) const;
  const std::vector<MotionSegment>& segments() const { return segments_; }
  Pose end_pose() const { return end_; }

 private:
  MotionParams p_;
  std::vector<MotionSegment> segments_;
  std::vector<double> starts_;  // start time of each segment
  double duration_s_ = 0.0;
  Pose end_;
};

/// Total rotate-then-drive time along the waypoints (the planner's estimate). [Units: s]
double travel_time(const MotionParams& p, const Pose& start, const std::vector<Vec2>& waypoints_mm);

}  // namespace eurosim::motion
