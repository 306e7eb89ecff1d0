#include "net/RobotEmulator.h"

#include "core/match/MatchRecord.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "net/TelemetrySubscriber.h"
#include "core/telemetry/Commands.h"

namespace eurosim::net {
namespace {

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

telemetry::Reply error_reply(std::optional<std::int64_t> id, std::string message) {
  telemetry::Reply r;
  r.id = id;
  r.ok = false;
  r.error = std::move(message);
  return r;
}

}  // namespace

RobotEmulator::RobotEmulator(const Map& map, EmulatorOptions options)
    : map_(map),
      frame_(own_frame(map)),
      options_(std::move(options)),
      motors_(motion::MotionParams::from(map.robots.at(0)), map.robots.at(0).start),
      rng_(options_.seed) {}

RobotEmulator::~RobotEmulator() { stop(); }

bool RobotEmulator::start(std::string& error) {
  if (options_.autonomous) {
    match::MatchConfig config;
    config.seed = options_.seed;
    config.policy = options_.policy;
    match_ = std::make_unique<match::Match>(frame_.map, config, std::ref(navigators_));
  }
  publisher_ = TelemetryPublisher::bind(options_.telemetry, error);
  if (!publisher_) return false;
  server_ = CommandServer::start(options_.commands, [this](const std::string& t) { return handle_command(t); }, error);
  if (!server_) return false;
  start_wall_s_ = steady_s();
  thread_ = std::thread([this] { run(); });
  return true;
}

void RobotEmulator::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  if (server_) server_->stop();
}

std::string RobotEmulator::telemetry_endpoint() const { return publisher_ ? publisher_->endpoint() : std::string(); }
std::string RobotEmulator::command_endpoint() const { return server_ ? server_->endpoint() : std::string(); }
std::uint64_t RobotEmulator::commands_refused() const { return server_ ? server_->refused() : 0; }
std::uint64_t RobotEmulator::commands_bad_framing() const { return server_ ? server_->bad_framing() : 0; }

std::vector<TruePose> RobotEmulator::true_log() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return log_;
}

std::string RobotEmulator::true_log_text() const {
  std::string out = "# eurosim robot true poses: time_s x_mm y_mm theta_rad\n";
  char line[128];
  for (const TruePose& p : true_log()) {
    std::snprintf(line, sizeof line, "%.6f %.3f %.3f %.6f\n", p.t_s, p.pose.position_mm.x, p.pose.position_mm.y,
                  p.pose.theta_rad);
    out += line;
  }
  return out;
}

Pose RobotEmulator::pose() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (match_ && !match_->record().empty()) return frame_.pose(match_->record().back().ours.pose);
  return match_ ? map_.robots[0].start : motors_.pose();
}

std::string RobotEmulator::handle_command(const std::string& text) {
  const telemetry::DecodedRequest d = telemetry::decode_request(text, map_.field);
  if (!d.request) return telemetry::encode_reply(telemetry::rejection_reply(d));
  const std::lock_guard<std::mutex> lock(mutex_);
  if (match_ && !std::holds_alternative<telemetry::GetState>(d.request->command))
    return telemetry::encode_reply(error_reply(d.id, "autonomous: the robot plays a match and takes no motion commands"));
  if (match_) {
    telemetry::Reply r;
    r.id = d.id;
    r.state = telemetry::MotorState{};
    if (!match_->record().empty()) r.state->pose = frame_.pose(match_->record().back().ours.pose);
    return telemetry::encode_reply(r);
  }
  return telemetry::encode_reply(motors_.handle(*d.request, steady_s() - start_wall_s_));
}

void RobotEmulator::run() {
  // One sample per period on a fixed schedule (no drift); between samples the loop wakes for delayed frames.
  const double period_s = 1.0 / options_.rate_hz;
  double next_sample_s = 0.0;
  while (!stopping_) {
    const double t_s = steady_s() - start_wall_s_;
    if (t_s >= next_sample_s) {
      sample(t_s, wall_clock_s());
      next_sample_s += period_s;
      if (next_sample_s < t_s) next_sample_s = t_s + period_s;  // fell far behind (debugger, overload)
    }
    flush_due(t_s);
    double wake_s = next_sample_s;
    if (!delayed_.empty()) wake_s = std::min(wake_s, delayed_.front().due_s);
    const double sleep_s = std::clamp(wake_s - (steady_s() - start_wall_s_), 0.0, 0.05);
    std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s));
  }
}

void RobotEmulator::queue_frame(const telemetry::Message& m, double wall_s) {
  const double now_s = steady_s() - start_wall_s_;
  delayed_.push_back({now_s + options_.latency_ms / 1000.0, telemetry::encode(m, wall_s)});
}

void RobotEmulator::flush_due(double t_s) {
  std::size_t n = 0;
  while (n < delayed_.size() && delayed_[n].due_s <= t_s) publisher_->send(delayed_[n++].frame);
  delayed_.erase(delayed_.begin(), delayed_.begin() + static_cast<std::ptrdiff_t>(n));
}

void RobotEmulator::sample(double t_s, double wall_s) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (match_) sample_match(t_s, wall_s);
  else sample_manual(t_s, wall_s);
  ++poses_published_;
}

void RobotEmulator::sample_manual(double t_s, double wall_s) {
  motors_.advance_to(t_s);
  const Pose truth = motors_.pose();
  const std::string& name = map_.robots[0].name;
  if (options_.keep_log) log_.push_back({wall_s, truth});
  Pose published = truth;
  if (options_.noise_mm > 0) {
    published.position_mm.x += (2.0 * rng_.uniform() - 1.0) * options_.noise_mm;
    published.position_mm.y += (2.0 * rng_.uniform() - 1.0) * options_.noise_mm;
  }
  queue_frame(telemetry::PoseMsg{name, published, motors_.driving()}, wall_s);
  queue_frame(telemetry::SensorsMsg{name, 800.0, 400.0, 400.0}, wall_s);  // an empty field: every range
  const bool gripper = motors_.actuator("gripper") != 0.0;
  const bool arm = motors_.actuator("arm") != 0.0;
  queue_frame(telemetry::ActuatorsMsg{name, gripper, arm, motors_.actuators()}, wall_s);
  queue_frame(telemetry::ControllerMsg{name, motors_.driving() ? "moving" : "idle", motors_.target(), motors_.driving(),
                                       motors_.queue_length(), gripper, arm, false},
              wall_s);
}

void RobotEmulator::sample_match(double t_s, double wall_s) {
  // 1. Catch the match up with real time.
  while (!match_->finished() && match_->time() + match_->config().tick_s <= t_s) match_->step();
  match_finished_ = match_->finished();
  if (match_->record().empty()) return;
  // 2. Publish its latest tick and the events since the last sample.
  const match::TickRecord& r = match_->record().back();
  // In table coordinates: mirrored back when the engine played the mirror image (left and right swap too).
  const Pose ours = frame_.pose(r.ours.pose);
  const Pose theirs = frame_.pose(r.opponent.pose);
  const bool swap = frame_.mirrored;
  if (options_.keep_log) log_.push_back({wall_s, ours});
  // A new plan (route or action) goes before the pose it starts from, as in a match record.
  if (auto plan = plans_.next(r.ours, frame_.mirrored ? &frame_ : nullptr)) queue_frame(std::move(*plan), wall_s);
  queue_frame(telemetry::PoseMsg{r.ours.name, ours, r.ours.moving}, wall_s);
  queue_frame(telemetry::PoseMsg{r.opponent.name, theirs, r.opponent.moving}, wall_s);
  queue_frame(telemetry::SensorsMsg{r.ours.name, r.sensors[0], r.sensors[swap ? 2 : 1], r.sensors[swap ? 1 : 2]}, wall_s);
  queue_frame(telemetry::ControllerMsg{r.ours.name, match::to_string(r.ours.state), r.ours.target, r.ours.moving,
                                       static_cast<int>(r.ours.path.size()), r.ours.gripper_closed, r.ours.arm_out,
                                       r.ours.final_drive},
              wall_s);
  queue_frame(telemetry::OpponentMsg{theirs.position_mm, r.opponent.radius_mm, "sim"}, wall_s);
  queue_frame(telemetry::MatchMsg{r.t, r.score_ours, r.score_opponent, to_string(map_.robots[0].team)}, wall_s);
  const auto& events = match_->events();
  for (; events_sent_ < events.size(); ++events_sent_) {
    const match::MatchEvent& e = events[events_sent_];
    queue_frame(telemetry::EventMsg{e.robot, e.kind, e.detail}, wall_s);
  }
  // The board as it changed: every element that moved, was taken, flipped or filled, and the scores per rule.
  const OwnFrame* frame = frame_.mirrored ? &frame_ : nullptr;
  for (const auto& changes = match_->element_changes(); elements_sent_ < changes.size(); ++elements_sent_) {
    queue_frame(match::element_message(*match_, changes[elements_sent_], frame), wall_s);
  }
  for (const auto& changes = match_->score_changes(); scores_sent_ < changes.size(); ++scores_sent_) {
    queue_frame(match::score_message(changes[scores_sent_], frame), wall_s);
  }
  // Once a second, the latest state of every element that changed and both scores again: a viewer that
  // joined late (or lost messages) has the whole board within a second.
  if (t_s - last_board_resend_s_ >= 1.0) {
    last_board_resend_s_ = t_s;
    for (const telemetry::Message& m : match::board_messages(*match_, frame)) queue_frame(m, wall_s);
  }
}

}  // namespace eurosim::net
