#include "net/EmulatedMotors.h"

#include <cmath>

namespace eurosim::net {

EmulatedMotors::EmulatedMotors(const motion::MotionParams& params, const Pose& start) : params_(params), pose_(start) {}

void EmulatedMotors::begin(const Motion& m, double t_s) {
  current_ = m;
  active_ = true;
  start_s_ = t_s;
  if (m.rotate_only) {
    turn_from_rad_ = pose_.theta_rad;
    turn_by_rad_ = motion::angle_between(pose_.theta_rad, m.theta_rad);
    duration_s_ = motion::profile_time(std::abs(turn_by_rad_), params_.max_turn_rad_s, params_.max_turn_accel_rad_s2);
  } else {
    plan_ = motion::MotionPlan(params_, pose_, {m.target_mm});
    duration_s_ = plan_.duration_s();
  }
}

Pose EmulatedMotors::pose_at(double t_s) const {
  const double dt = t_s - start_s_;
  if (!current_.rotate_only) return plan_.pose_at(dt);
  const double turned = motion::profile_position(dt, std::abs(turn_by_rad_), params_.max_turn_rad_s,
                                                 params_.max_turn_accel_rad_s2);
  return {pose_.position_mm, turn_from_rad_ + std::copysign(turned, turn_by_rad_)};
}

void EmulatedMotors::advance_to(double t_s) {
  now_s_ = t_s;
  // Motions chain without a gap: the next starts when the previous one ends, not when we look.
  while (true) {
    if (!active_) {
      if (queue_.empty()) return;
      const Motion next = queue_.front();
      queue_.pop_front();
      begin(next, t_s);
    }
    if (t_s < start_s_ + duration_s_) return;
    pose_ = pose_at(start_s_ + duration_s_);
    active_ = false;
    const double end_s = start_s_ + duration_s_;
    if (queue_.empty()) return;
    const Motion next = queue_.front();
    queue_.pop_front();
    begin(next, end_s);
  }
}

telemetry::Reply EmulatedMotors::handle(const telemetry::Request& request, double t_s) {
  advance_to(t_s);
  telemetry::Reply reply;
  reply.id = request.id;
  const telemetry::Command& c = request.command;
  const bool is_move = std::holds_alternative<telemetry::MoveTo>(c) || std::holds_alternative<telemetry::RotateTo>(c);
  if (is_move && queue_.size() >= static_cast<std::size_t>(telemetry::kMaxMotionQueue)) {
    // Bounded: a client that floods moves gets a refusal it can act on, never unbounded memory.
    reply.ok = false;
    reply.error = std::string(telemetry::command_name(c)) + ": queue full (" + std::to_string(queue_.size()) +
                  " moves queued, at most " + std::to_string(telemetry::kMaxMotionQueue) + "; send stop or wait)";
    return reply;
  }
  if (const auto* m = std::get_if<telemetry::MoveTo>(&c)) {
    queue_.push_back({false, m->target_mm, 0.0});
  } else if (const auto* r = std::get_if<telemetry::RotateTo>(&c)) {
    queue_.push_back({true, {}, r->theta_rad});
  } else if (const auto* a = std::get_if<telemetry::SetActuator>(&c)) {
    auto it = actuators_.begin();
    while (it != actuators_.end() && it->first != a->name) ++it;
    if (it != actuators_.end()) {
      it->second = a->angle_rad;
    } else if (actuators_.size() < telemetry::kMaxActuators) {
      actuators_.emplace_back(a->name, a->angle_rad);
    } else {
      reply.ok = false;
      reply.error = "set_actuator: name: " + telemetry::quote_for_message(a->name) + " would be actuator " +
                    std::to_string(actuators_.size() + 1) + "; this robot has at most " +
                    std::to_string(telemetry::kMaxActuators);
    }
  } else if (std::holds_alternative<telemetry::Stop>(c)) {
    if (active_) pose_ = pose_at(t_s);
    active_ = false;
    queue_.clear();
  } else {
    reply.state = state();
  }
  advance_to(t_s);  // a move queued at rest starts now
  return reply;
}

double EmulatedMotors::actuator(const std::string& name) const {
  for (const auto& [n, angle] : actuators_)
    if (n == name) return angle;
  return 0.0;
}

std::string EmulatedMotors::target() const {
  if (!active_ || current_.rotate_only) return {};
  return std::to_string(static_cast<long>(std::lround(current_.target_mm.x))) + "," +
         std::to_string(static_cast<long>(std::lround(current_.target_mm.y)));
}

telemetry::MotorState EmulatedMotors::state() const {
  telemetry::MotorState s;
  s.pose = pose();
  s.driving = active_;
  s.queue_length = queue_length();
  s.actuators = actuators_;
  return s;
}

}  // namespace eurosim::net
