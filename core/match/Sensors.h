#pragma once
/// Distance sensors of section 4.6.2: a front ultrasound sensor and two rear infrared sensors, measuring the
/// opponent geometrically (a disc) within their opening cone and range.
#include <array>

#include "core/common/Random.h"
#include "core/world/Geometry.h"
#include "core/world/Map.h"

namespace eurosim::match {

struct SensorSpec {
  double range_mm = 800.0;         ///< readings saturate here [Limit: > 0]
  double half_angle_rad = 0.26;    ///< half the opening angle [Limit: (0, π/2)]
  double forward_mm = 0.0;         ///< mounting point along the heading, from the robot centre
  double left_mm = 0.0;            ///< mounting point to the left of the heading
  double direction_rad = 0.0;      ///< where it looks, relative to the heading
};

struct SensorConfig {
  SensorSpec front{800.0, 0.785, 150.0, 0.0, 0.0};                   ///< ultrasound pair, ±45° together
  SensorSpec rear_left{400.0, 0.09, -150.0, 75.0, 3.14159265358979}; ///< infrared, ±5°
  SensorSpec rear_right{400.0, 0.09, -150.0, -75.0, 3.14159265358979};
  double noise_mm = 10.0;          ///< uniform noise amplitude added to readings (0: exact)
};

/// Readings in mm: front, rear left, rear right (the range when nothing is seen).
using SensorReadings = std::array<double, 3>;

/// Measures `target` (the opponent) from a robot at `pose`; noise comes from `rng` when configured.
SensorReadings read_sensors(const SensorConfig& c, const Pose& pose, const Disc& target, Rng& rng);

/// One sensor's reading of a disc, without noise.
double read_sensor(const SensorSpec& s, const Pose& pose, const Disc& target);

}  // namespace eurosim::match
