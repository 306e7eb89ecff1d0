#pragma once
/// The drives of our robot as the controller sees them (sections 3.3 and 4.4: the AI queues moves to
/// Position(x, y) on the MotorController and polls its position and driving state). By default a Match
/// simulates them with the motion model; a Motors implementation instead drives a real robot, or the
/// emulator, over the MotorController API (net/RemoteMotors.h, `eurosim sim --robot`): the same AI then
/// plays on the real table, in real time.
#include <memory>
#include <string>
#include <vector>

#include "core/world/Geometry.h"
#include "core/world/Map.h"
#include "core/world/TeamFrame.h"

namespace eurosim::match {

class Motors {
 public:
  virtual ~Motors() = default;
  /// Queues straight drives to each waypoint in turn (the robot rotates towards each first).
  virtual bool drive(const std::vector<Vec2>& waypoints) = 0;
  /// Stops at once and clears the queue.
  virtual bool stop() = 0;
  /// Reads the robot's pose and whether it still moves (driving, or moves queued). False when the robot
  /// could not be reached; `error` then says why.
  virtual bool poll(Pose& pose, bool& moving) = 0;
  virtual const std::string& error() const = 0;
};

/// Drives in table coordinates for an engine that plays the mirror image (our robot green, world/TeamFrame.h):
/// waypoints go out mirrored, the reported pose comes back mirrored.
class MirroredMotors final : public Motors {
 public:
  MirroredMotors(std::shared_ptr<Motors> table, Mirror mirror) : table_(std::move(table)), mirror_(mirror) {}
  bool drive(const std::vector<Vec2>& waypoints) override {
    std::vector<Vec2> out;
    out.reserve(waypoints.size());
    for (const Vec2& w : waypoints) out.push_back(mirror_.point(w));
    return table_->drive(out);
  }
  bool stop() override { return table_->stop(); }
  bool poll(Pose& pose, bool& moving) override {
    Pose p;
    if (!table_->poll(p, moving)) return false;
    pose = mirror_.pose(p);
    return true;
  }
  const std::string& error() const override { return table_->error(); }

 private:
  std::shared_ptr<Motors> table_;
  Mirror mirror_;
};

}  // namespace eurosim::match
