#include "core/telemetry/Teleop.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/common/Text.h"

namespace eurosim::telemetry {
namespace {

double clamp_unit(double v) { return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0; }

}  // namespace

std::vector<Command> TeleopController::step(const TeleopInput& input, const TeleopRobotState& robot) {
  std::vector<Command> out;
  if (input.estop) {
    estopped_ = true;
    commanding_ = false;
    out.emplace_back(Stop{});
    return out;
  }
  const double forward = clamp_unit(input.forward);
  const double turn = clamp_unit(input.turn);
  const bool wants_motion = input.deadman && !estopped_ && (forward != 0.0 || turn != 0.0);
  if (!wants_motion) {
    // Letting go of the dead-man (or of the keys) halts the robot at once, once.
    if (commanding_) out.emplace_back(Stop{});
    commanding_ = false;
    return out;
  }
  // One move at a time: the next step is sent when the robot has none queued, so it never runs on for more
  // than one step after a release.
  if (robot.queue_length > 0) return out;
  const Pose& p = robot.pose;
  if (forward != 0.0) {
    const double step_mm = forward * limits_.max_speed_mm_s * limits_.lookahead_s;
    const double m = std::max(0.0, limits_.margin_mm);
    const Vec2 at = p.position_mm;
    const double x = std::clamp(at.x + step_mm * std::cos(p.theta_rad), m, std::max(m, limits_.field.width_mm - m));
    const double y = std::clamp(at.y + step_mm * std::sin(p.theta_rad), m, std::max(m, limits_.field.height_mm - m));
    if (std::hypot(x - at.x, y - at.y) < 1.0) return out;  // at the border: nothing left to drive
    out.emplace_back(MoveTo{{x, y}});
  } else {
    out.emplace_back(RotateTo{p.theta_rad + turn * limits_.max_turn_rad_s * limits_.lookahead_s});
  }
  commanding_ = true;
  return out;
}

std::optional<TeleopLine> parse_teleop_line(std::string_view text, std::string& error) {
  std::istringstream in{std::string(text)};
  std::string word;
  TeleopLine line;
  if (!(in >> word) || word[0] == '#') return line;
  const auto number = [&](const char* what, double lo, double hi, double& out) {
    std::string token;
    if (!(in >> token)) {
      error = word + ": missing " + what;
      return false;
    }
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream e;
      e << word << ": " << what << ": expected a number in " << lo << ".." << hi << ", got \"" << printable(token, 64) << "\"";
      error = e.str();
      return false;
    }
    out = v;
    return true;
  };
  bool ok = true;
  if (word == "drive") {
    line.kind = TeleopLine::Kind::Drive;
    ok = number("FORWARD", -1.0, 1.0, line.forward) && number("TURN", -1.0, 1.0, line.turn) &&
         number("SECONDS", 0.0, kMaxTeleopLineSeconds, line.seconds);
  } else if (word == "wait") {
    line.kind = TeleopLine::Kind::Wait;
    ok = number("SECONDS", 0.0, kMaxTeleopLineSeconds, line.seconds);
  } else if (word == "stop") {
    line.kind = TeleopLine::Kind::Stop;
  } else if (word == "estop") {
    line.kind = TeleopLine::Kind::EStop;
  } else if (word == "reset") {
    line.kind = TeleopLine::Kind::Reset;
  } else if (word == "state") {
    line.kind = TeleopLine::Kind::State;
  } else if (word == "actuator") {
    line.kind = TeleopLine::Kind::Actuator;
    if (!(in >> line.name)) {
      error = "actuator: missing NAME";
      return std::nullopt;
    }
    if (line.name.size() > kMaxActuatorNameBytes || has_control_character(line.name) || !is_valid_utf8(line.name)) {
      error = "actuator: NAME: expected 1.." + std::to_string(kMaxActuatorNameBytes) +
              " bytes of text, got \"" + printable(line.name, 64) + "\"";
      return std::nullopt;
    }
    ok = number("ANGLE_RAD", -100.0, 100.0, line.angle_rad);
  } else {
    error = "unknown command \"" + printable(word, 64) + "\" (drive, wait, stop, estop, reset, actuator, state)";
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  if (std::string extra; in >> extra) {
    error = word + ": unexpected \"" + printable(extra, 64) + "\" after the arguments";
    return std::nullopt;
  }
  return line;
}

}  // namespace eurosim::telemetry
