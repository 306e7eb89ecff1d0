#pragma once
/// Teleop in the workbench, without a window or sockets: the operator's input of each frame goes through
/// telemetry::TeleopController (dead-man, emergency stop, one step queued at a time) to a
/// telemetry::CommandLink (net's ZeroMQ worker, or a test's fake). The session polls get_state, keeps the
/// robot's reported pose, driving state, queue and actuators, and says in words why it does not drive (not
/// reached, lost, emergency stop latched, a match playing in the workbench, the robot refusing).
///
/// Never blocks: one request is in flight at a time, the next one leaves when its reply (or its timeout)
/// came back. A stop (dead-man released, emergency stop) goes before every other queued request.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/telemetry/CommandLink.h"
#include "core/telemetry/Teleop.h"
#include "core/world/Map.h"

namespace eurosim::workbench {

/// The limits `eurosim teleop` derives from a field map: its first robot's top speed and turn rate, and the
/// field. The map must be a field map with a robot.
telemetry::TeleopLimits teleop_limits_for(const Map& map);

struct TeleopSessionOptions {
  telemetry::TeleopLimits limits;
  double poll_s = 0.05;            ///< get_state this often while idle [Units: s] [Limit: > 0]
  double connect_timeout_s = 2.0;  ///< "never reached" after this long without any answer [Units: s]
  double lost_after_s = 3.0;       ///< "lost" after this long silent (polling goes on: a restarted robot is reached again) [Units: s]
};

/// Longest dead-man hold of the `teleop-hold` script command. [Units: s]
inline constexpr double kMaxTeleopHoldSeconds = 60.0;

/// The angle an actuator toggle sets when switched on (off: 0). [Units: rad]
inline constexpr double kActuatorOnRad = 1.5707963267948966;

class TeleopSession {
 public:
  enum class Phase : std::uint8_t { Connecting, NotReached, Connected, Lost };

  /// Starts polling `link` at the first update (`now_s` on the caller's clock). [Units: s]
  TeleopSession(std::unique_ptr<telemetry::CommandLink> link, TeleopSessionOptions options, double now_s);
  /// close(), then the link goes (a stop still queued in it is delivered by the link on its own).
  ~TeleopSession();
  TeleopSession(const TeleopSession&) = delete;
  TeleopSession& operator=(const TeleopSession&) = delete;
  /// A robot this session drives gets a stop now (queued on the link behind the request in flight).
  void close();

  /// The operator's input for the next update only: a dead-man must be held again every frame, so a
  /// window that stops asking (another tab, keys disarmed) releases it. [estop in `input` latches, as
  /// TeleopController's]
  void set_input(const telemetry::TeleopInput& input) { input_ = input; }
  /// Why the workbench refuses to drive ("" when it does not), e.g. a match playing in the Match tab:
  /// while set no motion or actuator request is sent (a move already sent is stopped).
  void set_refusal(std::string reason) { refusal_ = std::move(reason); }
  /// Emergency stop: stop at once and latch (no motion until reset()).
  void estop() { estop_requested_ = true; }
  void reset_estop() { controller_.reset_estop(); }
  /// Queues set_actuator; "" or why not (not connected, e-stop latched, the workbench's refusal).
  std::string set_actuator(const std::string& name, double angle_rad);

  /// Drains the link, runs the controller, sends what is due. Call every frame. [Units: s]
  void update(double now_s);

  // ---- What the panel shows -------------------------------------------------------------------------------
  Phase phase() const { return phase_; }
  /// One line about the link: "connected to E", "connecting to E", "never reached the robot at E within
  /// 2 s (no reply ...); still trying", "lost the robot at E: no answer for 3 s; reconnecting".
  std::string status_line() const;
  /// Why a held dead-man does not drive now, "" when it would.
  std::string not_driving_reason() const;
  const std::string& refusal() const { return refusal_; }
  /// The robot's last refusal, e.g. "move_to refused: autonomous: ...", "" when none since the last
  /// accepted motion.
  const std::string& robot_message() const { return robot_message_; }
  bool estopped() const { return controller_.estopped(); }
  /// The dead-man was held in the last update (and driving was allowed).
  bool holding() const { return holding_; }
  bool commanding() const { return controller_.commanding(); }
  /// get_state's last answer; none before the first.
  const std::optional<telemetry::MotorState>& robot() const { return robot_; }
  const std::string& endpoint() const { return description_; }
  const telemetry::TeleopLimits& limits() const { return controller_.limits(); }
  /// Nothing queued and nothing waiting for a reply.
  bool idle() const { return !in_flight_ && pending_.empty(); }
  /// Requests sent so far per command name (move_to, rotate_to, set_actuator, stop, get_state).
  int sent(const std::string& command) const;

  /// The window reads the teleop keys only while armed (the panel's checkbox).
  bool keys_armed = false;

 private:
  void handle(const telemetry::LinkReply& r, double now_s);
  void send_next(double now_s);
  void push_stop_first();

  std::unique_ptr<telemetry::CommandLink> link_;
  TeleopSessionOptions options_;
  std::string description_;
  telemetry::TeleopController controller_;
  telemetry::TeleopInput input_;
  bool estop_requested_ = false;
  bool holding_ = false;
  bool refused_by_robot_ = false;  ///< a move was refused: no motion until the dead-man is let go
  std::string refusal_;
  std::string robot_message_;
  std::string link_error_;
  Phase phase_ = Phase::Connecting;
  double started_s_ = 0.0;
  double last_answer_s_ = 0.0;
  double last_poll_s_ = -1e300;
  double now_s_ = 0.0;
  bool answered_ = false;
  bool fresh_state_ = false;
  std::optional<telemetry::MotorState> robot_;
  std::int64_t next_id_ = 1;
  std::optional<std::pair<std::int64_t, telemetry::Command>> in_flight_;
  std::deque<telemetry::Command> pending_;
  std::vector<telemetry::LinkReply> replies_;
  std::vector<std::pair<std::string, int>> sent_;
};

}  // namespace eurosim::workbench
