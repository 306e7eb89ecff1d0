#include "core/match/Sensors.h"

#include <algorithm>
#include <cmath>

#include "core/motion/MotionModel.h"

namespace eurosim::match {

double read_sensor(const SensorSpec& s, const Pose& pose, const Disc& target) {
  const double c = std::cos(pose.theta_rad);
  const double sn = std::sin(pose.theta_rad);
  const Vec2 origin{pose.position_mm.x + s.forward_mm * c - s.left_mm * sn, pose.position_mm.y + s.forward_mm * sn + s.left_mm * c};
  const double dx = target.center.x - origin.x;
  const double dy = target.center.y - origin.y;
  const double dc = std::hypot(dx, dy);
  if (dc <= target.radius) return 0.0;
  // The disc is seen when any part of it lies inside the cone: its angular half-width is asin(r / d).
  const double off_axis = std::abs(motion::angle_between(pose.theta_rad + s.direction_rad, std::atan2(dy, dx)));
  if (off_axis > s.half_angle_rad + std::asin(target.radius / dc)) return s.range_mm;
  return std::min(s.range_mm, dc - target.radius);
}

SensorReadings read_sensors(const SensorConfig& c, const Pose& pose, const Disc& target, Rng& rng) {
  SensorReadings r{read_sensor(c.front, pose, target), read_sensor(c.rear_left, pose, target),
                   read_sensor(c.rear_right, pose, target)};
  if (c.noise_mm > 0.0) {
    const SensorSpec* specs[3] = {&c.front, &c.rear_left, &c.rear_right};
    for (std::size_t i = 0; i < r.size(); ++i) {
      r[i] = std::clamp(r[i] + (rng.uniform() * 2.0 - 1.0) * c.noise_mm, 0.0, specs[i]->range_mm);
    }
  }
  return r;
}

}  // namespace eurosim::match
