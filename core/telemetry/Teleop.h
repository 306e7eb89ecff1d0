#pragma once
/// Driving the robot by hand over the MotorController API (docs/telemetry.md, "Teleop"): what a key press
/// becomes on the wire. Pure: no sockets, no clock; `eurosim teleop` (stdin commands) and the workbench's
/// Live tab both feed it the robot's reported state and the operator's input each tick and send what it
/// returns.
///
/// Safety rules, in this order: an emergency stop sends `stop` and latches (no motion until reset); motion is
/// sent only while the dead-man is held, and releasing it sends `stop` at once; at most one move is queued on
/// the robot at a time, each no longer than the robot's top speed covers in one look-ahead, so the robot
/// never runs on after the operator lets go by more than that step; targets stay inside the field.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/telemetry/Commands.h"

namespace eurosim::telemetry {

struct TeleopLimits {
  double max_speed_mm_s = 500.0;  ///< the map robot's top speed [Units: mm/s] [Limit: > 0]
  double max_turn_rad_s = 3.0;    ///< [Units: rad/s] [Limit: > 0]
  double lookahead_s = 0.25;      ///< one step covers this much time at the commanded speed [Units: s] [Limit: > 0]
  FieldSpec field;                ///< targets are clamped to [margin, width − margin] × [margin, height − margin]
  double margin_mm = 150.0;       ///< about the robot's half-width [Units: mm] [Limit: >= 0]
};

/// The operator's input in one tick.
struct TeleopInput {
  double forward = 0.0;   ///< −1 (full back) .. 1 (full ahead); clamped
  double turn = 0.0;      ///< −1 (clockwise) .. 1 (counter-clockwise); clamped; used when forward is 0
  bool deadman = false;   ///< motion only while held
  bool estop = false;     ///< emergency stop (latches)
};

/// What the robot last reported (get_state).
struct TeleopRobotState {
  Pose pose;
  bool driving = false;
  int queue_length = 0;
};

class TeleopController {
 public:
  explicit TeleopController(TeleopLimits limits) : limits_(limits) {}

  /// The requests to send this tick, in order (often none).
  std::vector<Command> step(const TeleopInput& input, const TeleopRobotState& robot);
  /// Clears a latched emergency stop (the operator's explicit reset).
  void reset_estop() { estopped_ = false; }
  bool estopped() const { return estopped_; }
  /// True while the controller believes the robot moves on its behalf (a move sent, no stop since).
  bool commanding() const { return commanding_; }
  const TeleopLimits& limits() const { return limits_; }

 private:
  TeleopLimits limits_;
  bool estopped_ = false;
  bool commanding_ = false;
};

/// One line of a teleop script (`eurosim teleop` reads them from stdin):
///   drive FORWARD TURN SECONDS   hold the dead-man with this input for SECONDS, then release it
///   wait SECONDS                 nothing held
///   stop | estop | reset         stop now; emergency stop (latches); clear the latch
///   actuator NAME ANGLE_RAD      set an actuator
///   state                        print the robot's reported pose
/// Blank lines and lines starting with `#` are nothing.
struct TeleopLine {
  enum class Kind { Nothing, Drive, Wait, Stop, EStop, Reset, Actuator, State } kind = Kind::Nothing;
  double forward = 0.0;
  double turn = 0.0;
  double seconds = 0.0;
  std::string name;
  double angle_rad = 0.0;
};

/// Longest time one `drive` or `wait` line may hold. [Units: s]
inline constexpr double kMaxTeleopLineSeconds = 600.0;

/// Parses one line; nullopt with `error` ("drive: FORWARD: expected a number in -1..1, got \"x\"", the
/// offending text escaped) when it is not one of the forms above.
std::optional<TeleopLine> parse_teleop_line(std::string_view line, std::string& error);

}  // namespace eurosim::telemetry
