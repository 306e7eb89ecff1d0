#include "core/motion/MotionModel.h"

#include <algorithm>
#include <cmath>

namespace eurosim::motion {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinStepMm = 1e-6;
}  // namespace

MotionParams MotionParams::from(const RobotSpec& r) {
  MotionParams p;
  p.max_speed_mm_s = r.max_speed_mm_s;
  p.max_accel_mm_s2 = r.max_accel_mm_s2;
  p.max_turn_rad_s = r.max_turn_rad_s;
  p.max_turn_accel_rad_s2 = r.max_turn_accel_rad_s2;
  return p;
}

double profile_time(double d, double v, double a) {
  if (d <= 0.0) return 0.0;
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

double profile_position(double t, double d, double v, double a) {
  if (d <= 0.0 || t <= 0.0) return 0.0;
  const double total = profile_time(d, v, a);
  if (t >= total) return d;
  // Peak speed: v when the cruise is reached, else the triangle's apex sqrt(a·d).
  const double peak = std::min(v, std::sqrt(a * d));
  const double t_acc = peak / a;
  if (t <= t_acc) return 0.5 * a * t * t;
  const double d_acc = 0.5 * a * t_acc * t_acc;
  const double t_dec_start = total - t_acc;
  if (t <= t_dec_start) return d_acc + peak * (t - t_acc);
  const double left = total - t;
  return d - 0.5 * a * left * left;
}

namespace {

/// Steps 1–2 of every move, for each waypoint: rotate on the spot towards it, then drive straight to it.
/// Calls `emit` with each segment in order and returns the final pose.
template <typename Emit>
Pose walk_segments(const MotionParams& p, const Pose& start, const std::vector<Vec2>& waypoints, Emit&& emit) {
  Pose at = start;
  for (const Vec2& w : waypoints) {
    const double d = distance(at.position_mm, w);
    if (d < kMinStepMm) continue;
    const double heading = std::atan2(w.y - at.position_mm.y, w.x - at.position_mm.x);
    const double turn = angle_between(at.theta_rad, heading);
    if (std::abs(turn) > 1e-12) {
      const Pose turned{at.position_mm, at.theta_rad + turn};
      emit(MotionSegment{MotionSegment::Kind::Rotate, at, turned,
                         profile_time(std::abs(turn), p.max_turn_rad_s, p.max_turn_accel_rad_s2)});
      at = turned;
    }
    const Pose arrived{w, at.theta_rad};
    emit(MotionSegment{MotionSegment::Kind::Drive, at, arrived, profile_time(d, p.max_speed_mm_s, p.max_accel_mm_s2)});
    at = arrived;
  }
  return at;
}

}  // namespace

double angle_between(double from_rad, double to_rad) {
  double a = std::fmod(to_rad - from_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

MotionPlan::MotionPlan(const MotionParams& p, const Pose& start, const std::vector<Vec2>& waypoints) : p_(p), end_(start) {
  const Pose at = walk_segments(p, start, waypoints, [this](const MotionSegment& seg) { segments_.push_back(seg); });
  end_ = at;
  double t = 0.0;
  for (const MotionSegment& s : segments_) {
    starts_.push_back(t);
    t += s.duration_s;
  }
  duration_s_ = t;
}

Pose MotionPlan::pose_at(double t) const {
  if (segments_.empty() || t >= duration_s_) return end_;
  if (t <= 0.0) return segments_.front().start;
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - starts_.begin()) - 1;
  const MotionSegment& s = segments_[i];
  const double local = t - starts_[i];
  if (s.kind == MotionSegment::Kind::Rotate) {
    const double total = s.end.theta_rad - s.start.theta_rad;
    const double done = profile_position(local, std::abs(total), p_.max_turn_rad_s, p_.max_turn_accel_rad_s2);
    return {s.start.position_mm, s.start.theta_rad + (total < 0 ? -done : done)};
  }
  const double d = distance(s.start.position_mm, s.end.position_mm);
  const double done = profile_position(local, d, p_.max_speed_mm_s, p_.max_accel_mm_s2);
  const double f = d > 0 ? done / d : 1.0;
  return {{s.start.position_mm.x + f * (s.end.position_mm.x - s.start.position_mm.x),
           s.start.position_mm.y + f * (s.end.position_mm.y - s.start.position_mm.y)},
          s.start.theta_rad};
}

int MotionPlan::driving_at(double t) const {
  if (segments_.empty() || t >= duration_s_ || t < 0.0) return 0;
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - starts_.begin()) - 1;
  return segments_[i].kind == MotionSegment::Kind::Drive ? 1 : 0;
}

double travel_time(const MotionParams& p, const Pose& start, const std::vector<Vec2>& waypoints) {
  // The same segments as MotionPlan, summed without storing them (the planner calls this in its inner loop).
  double t = 0.0;
  walk_segments(p, start, waypoints, [&t](const MotionSegment& seg) { t += seg.duration_s; });
  return t;
}

}  // namespace eurosim::motion
