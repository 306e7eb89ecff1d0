#include "workbench/TeleopSession.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/common/Text.h"

namespace eurosim::workbench {
namespace {

bool is_motion(const telemetry::Command& c) {
  return std::holds_alternative<telemetry::MoveTo>(c) || std::holds_alternative<telemetry::RotateTo>(c);
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

telemetry::TeleopLimits teleop_limits_for(const Map& map) {
  telemetry::TeleopLimits limits;
  if (!map.robots.empty()) {
    limits.max_speed_mm_s = map.robots.front().max_speed_mm_s;
    limits.max_turn_rad_s = map.robots.front().max_turn_rad_s;
  }
  limits.field = map.field;
  return limits;
}

TeleopSession::TeleopSession(std::unique_ptr<telemetry::CommandLink> link, TeleopSessionOptions options, double now_s)
    : link_(std::move(link)), options_(options), description_(link_->describe()), controller_(options.limits),
      started_s_(now_s), now_s_(now_s) {}

TeleopSession::~TeleopSession() { close(); }

void TeleopSession::close() {
  if (!controller_.commanding()) return;
  telemetry::TeleopInput released;
  controller_.step(released, {});  // no longer commanding: the stop below is the last word
  telemetry::Request stop;
  stop.id = next_id_++;
  stop.command = telemetry::Stop{};
  link_->send(*stop.id, telemetry::encode_request(stop));
  pending_.clear();
}

int TeleopSession::sent(const std::string& command) const {
  for (const auto& [name, n] : sent_) {
    if (name == command) return n;
  }
  return 0;
}

std::string TeleopSession::set_actuator(const std::string& name, double angle_rad) {
  if (!refusal_.empty()) return "not now: " + refusal_;
  if (phase_ != Phase::Connected) return "not connected to the robot (" + status_line() + ")";
  if (estopped()) return "emergency stop latched: reset first";
  pending_.emplace_back(telemetry::SetActuator{name, angle_rad});
  return {};
}

void TeleopSession::push_stop_first() {
  // Nothing queued behind an emergency stop or a release survives it: the operator let go.
  pending_.clear();
  pending_.emplace_back(telemetry::Stop{});
}

void TeleopSession::handle(const telemetry::LinkReply& r, double now_s) {
  if (!in_flight_ || in_flight_->first != r.id) return;  // not ours (cannot happen with one in flight)
  const telemetry::Command c = in_flight_->second;
  in_flight_.reset();
  const std::string name = telemetry::command_name(c);
  if (!r.answered) {
    link_error_ = r.error;
    // A stop whose reply was lost may not have arrived: it goes again, before anything else.
    if (std::holds_alternative<telemetry::Stop>(c) &&
        (pending_.empty() || !std::holds_alternative<telemetry::Stop>(pending_.front()))) {
      pending_.emplace_front(telemetry::Stop{});
    }
    return;
  }
  answered_ = true;
  last_answer_s_ = now_s;
  const telemetry::DecodedReply d = telemetry::decode_reply(r.text, options_.limits.field);
  if (!d.reply) {
    robot_message_ = "bad reply to " + name + ": " + d.error;
    return;
  }
  if (!d.reply->ok) {
    robot_message_ = name + " refused: " + printable(d.reply->error, 256);
    if (is_motion(c)) {
      // Nothing moves on our behalf: no stop follows (an autonomous robot would refuse that too, and its
      // message would hide this one).
      refused_by_robot_ = true;
      controller_.step({}, {});
    }
    return;
  }
  if (is_motion(c)) robot_message_.clear();
  if (d.reply->state) {
    robot_ = *d.reply->state;
    fresh_state_ = true;
  }
}

void TeleopSession::send_next(double now_s) {
  if (in_flight_) return;
  telemetry::Command c;
  if (!pending_.empty()) {
    c = pending_.front();
    pending_.pop_front();
  } else if (now_s - last_poll_s_ >= options_.poll_s) {
    c = telemetry::GetState{};
    last_poll_s_ = now_s;
  } else {
    return;
  }
  telemetry::Request request;
  request.id = next_id_++;
  request.command = c;
  link_->send(*request.id, telemetry::encode_request(request));
  in_flight_ = std::make_pair(*request.id, c);
  const std::string name = telemetry::command_name(c);
  const auto it = std::find_if(sent_.begin(), sent_.end(), [&](const auto& e) { return e.first == name; });
  if (it == sent_.end()) sent_.emplace_back(name, 1);
  else ++it->second;
}

void TeleopSession::update(double now_s) {
  now_s_ = now_s;
  // 1. What came back, and what that says about the link.
  replies_.clear();
  link_->poll(replies_);
  for (const telemetry::LinkReply& r : replies_) handle(r, now_s);
  if (answered_) phase_ = now_s - last_answer_s_ >= options_.lost_after_s ? Phase::Lost : Phase::Connected;
  else phase_ = now_s - started_s_ >= options_.connect_timeout_s ? Phase::NotReached : Phase::Connecting;

  // 2. This frame's input (used once), with what forbids driving taken out of it.
  telemetry::TeleopInput input = input_;
  input_ = {};
  telemetry::TeleopRobotState state;
  if (robot_) state = {robot_->pose, robot_->driving, robot_->queue_length};
  if (estop_requested_ || input.estop) {
    telemetry::TeleopInput e;
    e.estop = true;
    controller_.step(e, state);  // latches; its stop goes first
    push_stop_first();
  }
  estop_requested_ = false;
  input.estop = false;
  if (!input.deadman) refused_by_robot_ = false;  // letting go is the operator's answer to a refusal
  const bool allowed = refusal_.empty() && phase_ == Phase::Connected && robot_ && !refused_by_robot_;
  if (!allowed) input.deadman = false;
  holding_ = input.deadman && !estopped();

  // 3. The controller: a release is acted on at once; a step only on a fresh state (the robot's queue as it
  // is after everything sent before, since replies come back in order).
  const bool motion = holding_ && (input.forward != 0.0 || input.turn != 0.0);
  if (!motion) {
    for (const telemetry::Command& c : controller_.step(input, state)) {
      if (std::holds_alternative<telemetry::Stop>(c)) push_stop_first();
    }
  } else if (fresh_state_ && idle()) {
    for (const telemetry::Command& c : controller_.step(input, state)) pending_.push_back(c);
  }
  fresh_state_ = false;

  // 4. The next request, when none is waiting for its reply.
  send_next(now_s);
}

std::string TeleopSession::status_line() const {
  switch (phase_) {
    case Phase::Connecting: return "connecting to " + description_;
    case Phase::Connected: return "connected to " + description_;
    case Phase::NotReached:
      return "never reached the robot at " + description_ + " within " + seconds_text(options_.connect_timeout_s) + " s" +
             (link_error_.empty() ? "" : " (" + link_error_ + ")") + "; still trying";
    case Phase::Lost:
      return "lost the robot at " + description_ + ": no answer for " + seconds_text(std::floor(now_s_ - last_answer_s_)) +
             " s" + (link_error_.empty() ? "" : " (" + link_error_ + ")") + "; reconnecting";
  }
  return {};
}

std::string TeleopSession::not_driving_reason() const {
  if (estopped()) return "emergency stop latched: Reset to drive again";
  if (!refusal_.empty()) return refusal_;
  if (phase_ != Phase::Connected || !robot_) return "not connected to the robot";
  if (refused_by_robot_) return "the robot refused (" + robot_message_ + "): let go of the dead-man";
  return {};
}

}  // namespace eurosim::workbench
