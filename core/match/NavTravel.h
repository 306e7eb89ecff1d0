#pragma once
/// The planner's travel model on a robot's navigator: approach points are the nearest free points, travel
/// times are the motion model's times along the navigator's paths. Legs between the points the planner asks
/// about are cached (keys rounded to 0.1 mm) and execution drives the cached path, so that estimate and
/// execution agree. The match's robots, the field solver and the field learner all plan with it.
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/goap/FieldDomain.h"
#include "core/match/Navigator.h"
#include "core/motion/MotionModel.h"

namespace eurosim::match {

class NavTravel final : public goap::TravelModel {
 public:
  NavTravel(std::unique_ptr<Navigator> nav, const motion::MotionParams& motion);

  /// One cached leg: the path as execution drives it and its timing.
  struct Leg {
    Vec2 from;
    std::vector<Vec2> waypoints;  ///< the path after `from`
    bool reachable = false;
    bool moves = false;
    double first_heading = 0.0;  ///< direction of the first drive [Units: rad]
    double last_heading = 0.0;   ///< direction of the last drive: the heading on arrival [Units: rad]
    double rest_s = 0.0;         ///< the leg's time after the first rotation [Units: s]
  };

  Vec2 approach(Vec2 target) const override { return nav_->nearest_free(target); }
  double travel_time(Vec2 from, double heading_rad, Vec2 to) const override;
  double arrival_heading(Vec2 from, double heading_rad, Vec2 to) const override;
  double travel_time_no_turn(Vec2 from, Vec2 to) const override;
  /// The cached leg from `from` to `to` (found and cached on first use).
  const Leg& leg(Vec2 from, Vec2 to) const;

  /// Elements that left the table: takes them off the navigator and drops the legs whose path came near
  /// them (the others are still collision-free; they may miss a shortcut the removal opened).
  void sync_elements(const BoardState& board);
  /// Adds (or with nullopt removes) the opponent as an obstacle; every cached leg is dropped.
  void set_opponent(std::optional<Disc> opponent);
  Navigator& navigator() { return *nav_; }

 private:
  std::unique_ptr<Navigator> nav_;
  motion::MotionParams motion_;
  mutable std::unordered_map<std::uint64_t, Leg> cache_;
};

}  // namespace eurosim::match
