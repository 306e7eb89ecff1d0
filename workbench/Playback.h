#pragma once
/// Play/pause and speed of a timeline (a match being watched, a recording being replayed).
#include <algorithm>

namespace eurosim::workbench {

class Playback {
 public:
  /// `max_allowed`: speed 0 means "as fast as possible" (else 0 is clamped up to the minimum).
  explicit Playback(bool max_allowed) : max_allowed_(max_allowed) {}

  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  void toggle_play() { playing_ = !playing_; }
  bool playing() const { return playing_; }
  /// Timeline seconds per wall second, clamped to [kMinSpeed, kMaxSpeed]; 0 when allowed: as fast as possible.
  void set_speed(double speed) {
    speed_ = max_allowed_ && speed <= 0.0 ? 0.0 : std::clamp(speed, kMinSpeed, kMaxSpeed);
  }
  double speed() const { return speed_; }

  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 100.0;

 private:
  bool max_allowed_;
  bool playing_ = false;
  double speed_ = 1.0;
};

}  // namespace eurosim::workbench
