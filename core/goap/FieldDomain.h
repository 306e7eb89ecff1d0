#pragma once
/// The real 2015 field as a planning domain: PickBox (one of the team's stands), PickPopcorn (a cup),
/// DeliverGoods (stands to a building area of the team, a cup to one of its cinemas) and FlipClapper (one of
/// its clapperboards), with durations from the robot's travel (rotate, then drive, trapezoidal profiles)
/// and handling times, and Eurobot 2015 points as rewards. Actions that would not finish before the end of
/// the match do not apply.
///
/// Every action has two points: the approach point, where the path from anywhere ends (free of every
/// obstacle, the target included), and the finish point, reached from there by one straight final drive:
/// into the target until its centre sits at the robot's front edge (picks), or along the front border with
/// the side arm out (clapperboards). Deliveries have no final drive.
#include <string>
#include <vector>

#include "goap/Domain.h"
#include "world/BoardState.h"
#include "world/Map.h"

namespace eurosim::goap {

/// Handling times and limits of the planning model. Travel uses the robot's speeds from the map.
struct FieldPlanningConfig {
  double match_s = 90.0;            ///< match length [Units: s]
  double pick_stand_s = 1.5;        ///< open, position and close the grippers around a stand [Units: s]
  double pick_cup_s = 1.0;          ///< [Units: s]
  double deliver_s = 1.0;           ///< release the load [Units: s]
  double flip_clapper_s = 1.5;      ///< side arm out, sweep along the clapperboard, arm in [Units: s]
  int stand_capacity = 4;           ///< stands the grippers hold as one stack [Limit: >= 1]
  double clapper_offset_mm = 200.0; ///< how far from the front border the robot drives to flip [Units: mm]
  double clapper_sweep_mm = 200.0;  ///< length of the drive past a clapperboard with the arm out [Units: mm]
};

/// Where the robot really goes and how long it takes: the match engine implements this on its NavMesh and
/// motion model, so that the planner's estimates are the times execution takes.
class TravelModel {
 public:
  virtual ~TravelModel() = default;
  /// The point the robot's centre goes to in order to act on something at `target` (the nearest free one).
  virtual Vec2 approach(Vec2 target) const = 0;
  /// Rotate-then-drive time along the path from `from` (heading `heading_rad`) to `to`. [Units: s]
  virtual double travel_time(Vec2 from, double heading_rad, Vec2 to) const = 0;
  /// The heading on arrival at `to` (the direction of the path's last segment). [Units: rad]
  virtual double arrival_heading(Vec2 from, double heading_rad, Vec2 to) const = 0;
};

class FieldDomain final : public Domain {
 public:
  /// Plans for `map.robots[robot]` with straight-line travel (never longer than the real path: admissible).
  FieldDomain(const Map& map, std::size_t robot = 0, FieldPlanningConfig config = {});
  /// Plans for `robot` (ours or the rival's), with `travel` (may be null: straight lines) giving approach
  /// points and path-based travel times. `travel` must outlive the domain.
  FieldDomain(const Map& map, const RobotSpec& robot, FieldPlanningConfig config, const TravelModel* travel);

  /// Refreshes the object flags of `s` from the board (what the opponent took or closed meanwhile).
  void sync(WorldState& s, const BoardState& board) const;
  ElementId box_element(int b) const { return stands_.at(static_cast<std::size_t>(b)); }
  ElementId cup_element(int c) const { return cups_.at(static_cast<std::size_t>(c)); }
  ElementId clapper_element(int k) const { return clappers_.at(static_cast<std::size_t>(k)); }
  bool is_cinema(int depot) const { return depot >= building_depots(); }

  WorldState initial_state() const override;
  void candidates(const WorldState& s, std::vector<PlanAction>& out) const override;
  bool applicable(const WorldState& s, PlanAction a) const override;
  ActionOutcome apply(WorldState& s, PlanAction a) const override;
  double duration(const WorldState& s, PlanAction a) const override;
  bool terminal(const WorldState& s) const override;
  double cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState& start) const override;
  std::string target_name(PlanAction a) const override;

  /// Rotate-then-drive time from `from` (heading `heading_rad`) to `to` (thesis eq. 4.2–4.4 with
  /// trapezoidal velocity profiles). [Units: s]
  double travel_time(Vec2 from, double heading_rad, Vec2 to) const;

  /// Where the robot's path ends before it performs `a` (the approach point).
  Vec2 target_point(PlanAction a) const;
  /// Where the robot's final straight drive for `a` ends (target_point for deliveries).
  Vec2 finish_point(PlanAction a) const;
  /// Time of the final drive of `a` when the robot arrives at target_point(a) with `heading_rad`. [Units: s]
  double final_drive_s(PlanAction a, double heading_rad) const;
  /// Eurobot points the action scores when done in `s`.
  double points(const WorldState& s, PlanAction a) const;

  const Map& map() const { return map_; }
  const RobotSpec& robot() const { return robot_; }
  const FieldPlanningConfig& config() const { return config_; }
  int box_count() const { return static_cast<int>(stands_.size()); }
  Vec2 box_position(int b) const;
  /// Depots 0..building_depots()-1 take stands; the rest are cinemas taking one cup each.
  int building_depots() const { return static_cast<int>(building_.size()); }

 private:
  Vec2 raw_point(PlanAction a) const;
  Vec2 grasp_point(Vec2 approach, Vec2 element) const;
  double straight_time(Vec2 from, double heading_rad, Vec2 to) const;
  bool footprint_clear(Vec2 p) const;
  double arrival_heading(const WorldState& s, Vec2 to) const;

  const Map& map_;
  RobotSpec robot_;
  FieldPlanningConfig config_;
  std::vector<ElementId> stands_;    // the team's stands on the table
  std::vector<ElementId> cups_;
  std::vector<ElementId> clappers_;  // the team's clapperboards
  std::vector<const Zone*> building_;
  std::vector<const Zone*> cinemas_;
  std::vector<Vec2> depot_points_;   // building areas, then cinemas
  const TravelModel* travel_ = nullptr;
  // Approach points per object, computed once (static obstacles do not move).
  std::vector<Vec2> stand_points_, cup_points_, clapper_points_;
  std::vector<Vec2> stand_finish_, cup_finish_, clapper_finish_;
};

}  // namespace eurosim::goap
