#pragma once
/// The real 2015 field as a planning domain: every scoring action of one robot, with durations from the
/// robot's travel (rotate, then drive, trapezoidal profiles) and handling times, and Eurobot 2015 points
/// (docs/rules.md) as rewards.
///
/// | action          | target                         | precondition (besides time)              | points              |
/// |-----------------|--------------------------------|------------------------------------------|---------------------|
/// | PickStand       | one of the team's stands       | room in the stack (stand_capacity)       | 0                   |
/// | PickBulb        | the bulb on a team start pad   | `bulb` capability, no bulb held          | 0                   |
/// | BuildSpotlight  | a building area of the team    | a stand held                             | 2 per stand, +3 per stand when topped by the bulb (one spotlight per start area counts) |
/// | PickCup         | a cup                          | `cups` capability, no cup held           | 0                   |
/// | CollectPopcorn  | one of the team's machines     | `popcorn`, a cup with room held          | 0                   |
/// | DeliverCup      | one of the team's cinemas      | a cup with popcorn held, cinema unused   | the cup's popcorn   |
/// | EmptyPopcorn    | the team's basket              | `popcorn`, a cup with popcorn held       | the cup's popcorn   |
/// | FlipClapper     | one of the team's clapperboards| `clapper_arm`, still open                | 5                   |
/// | LayCarpet       | one of the team's walkways     | a preloaded carpet left, walkway bare    | 12 (4 steps + 4)    |
/// | Climb           | one of the team's walkways     | `climb` capability                       | 15; nothing after   |
///
/// Time awareness: an action applies only if it finishes by the end of the match (nothing may move after
/// it), and only if what it leaves the robot holding can still be set down in time (so a pick that could
/// not be delivered does not apply, nor does anything that would use up the time a held load needs).
///
/// Every action has two points: the approach point, where the path from anywhere ends (free of every
/// obstacle, the target included), and the finish point, reached from there by one straight final drive:
/// into the target until its centre sits at the robot's front edge (picks), along the front border with
/// the side arm out (clapperboards), or up the stairs (climbing). The others have no final drive. Loads
/// set down in a zone go to the zone's next free slot, so stacks and cups never stand on each other.
#include <array>
#include <string>
#include <vector>

#include "core/goap/Domain.h"
#include "core/world/BoardState.h"
#include "core/world/Map.h"

namespace eurosim::goap {

/// Handling times and limits of the planning model. Travel uses the robot's speeds from the map; what the
/// robot can do comes from its capabilities.
struct FieldPlanningConfig {
  double match_s = 90.0;            ///< match length [Units: s]
  double pick_stand_s = 1.5;        ///< open, position and close the grippers around a stand [Units: s]
  double pick_bulb_s = 1.0;         ///< lift the bulb onto the stack [Units: s]
  double build_s = 1.0;             ///< set the stack down and back off [Units: s]
  double pick_cup_s = 1.0;          ///< [Units: s]
  double collect_popcorn_s = 2.0;   ///< work a machine's lever until the cup is full or the machine empty [Units: s]
  double deliver_cup_s = 1.0;       ///< [Units: s]
  double empty_popcorn_s = 1.5;     ///< tip the cup over the basket and set it down [Units: s]
  double flip_clapper_s = 1.5;      ///< side arm out, sweep along the clapperboard, arm in [Units: s]
  double lay_carpet_s = 2.0;        ///< face the stairs and unroll a carpet over the 4 steps [Units: s]
  double climb_s = 3.0;             ///< besides the drive up: settle on the top step [Units: s]
  double clapper_offset_mm = 200.0; ///< how far from the front border the robot drives to flip [Units: mm]
  double clapper_sweep_mm = 200.0;  ///< length of the drive past a clapperboard with the arm out [Units: mm]
  double handling_s(ActionKind k) const;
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
  /// travel_time from the best heading: the path's time without its first rotation. [Units: s]
  virtual double travel_time_no_turn(Vec2 from, Vec2 to) const = 0;
};

/// One thing an action type acts on, with the points the robot drives to.
struct FieldTarget {
  std::string name;                ///< the element's or zone's id
  ElementId element;               ///< element targets (stands, bulbs, cups, machines, clapperboards)
  int zone = -1;                   ///< zone targets: index into Map::zones
  std::vector<Vec2> approach;      ///< where the path ends: one point, or one per drop slot of a zone
  std::vector<Vec2> finish;        ///< where the final straight drive ends (the approach point when none)
  std::vector<Vec2> slots;         ///< zones taking loads: where the k-th load is set down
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

  WorldState initial_state() const override;
  void candidates(const WorldState& s, std::vector<PlanAction>& out) const override;
  bool applicable(const WorldState& s, PlanAction a) const override;
  ActionOutcome apply(WorldState& s, PlanAction a) const override;
  double duration(const WorldState& s, PlanAction a) const override;
  bool terminal(const WorldState& s) const override;
  double cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState& start) const override;
  std::string target_name(PlanAction a) const override;

  /// Rotate-then-drive time from `from` (heading `heading_rad`) to `to` along the travel model's path
  /// (thesis eq. 4.2–4.4 with trapezoidal velocity profiles). [Units: s]
  double travel_time(Vec2 from, double heading_rad, Vec2 to) const;
  /// travel_time from the best heading (no first rotation): the least time any heading allows. [Units: s]
  double travel_time_no_turn(Vec2 from, Vec2 to) const;
  /// The heading on arrival at `to` from `from` (independent of the heading at `from`). [Units: rad]
  double arrival_heading(Vec2 from, double heading_rad, Vec2 to) const;

  /// Where the robot's path ends before it performs `a` in `s` (the approach point).
  Vec2 target_point(const WorldState& s, PlanAction a) const;
  /// Where the robot's final straight drive for `a` ends (the approach point when there is none).
  Vec2 finish_point(const WorldState& s, PlanAction a) const;
  /// Time of the final drive of `a` when the robot arrives at its approach point with `heading_rad`. [Units: s]
  double final_drive_s(const WorldState& s, PlanAction a, double heading_rad) const;
  /// Where a load set down by `a` (BuildSpotlight, DeliverCup, EmptyPopcorn) in `s` stands. [Units: mm]
  Vec2 drop_point(const WorldState& s, PlanAction a) const;
  /// Eurobot points the action scores when done in `s`.
  double points(const WorldState& s, PlanAction a) const;
  /// Upper bound of the points still to score from `s` (every element of the team's scored, each at most
  /// once, within the robot's capabilities; travel and time ignored).
  double points_on_offer(const WorldState& s) const;

  const Map& map() const { return map_; }
  const RobotSpec& robot() const { return robot_; }
  const RobotCapabilities& capabilities() const { return robot_.capabilities; }
  const FieldPlanningConfig& config() const { return config_; }
  /// The targets of one action type (a field kind: PickStand..Climb).
  const std::vector<FieldTarget>& targets(ActionKind k) const;
  int target_count(ActionKind k) const { return static_cast<int>(targets(k).size()); }
  const FieldTarget& target(PlanAction a) const { return targets(a.kind).at(static_cast<std::size_t>(a.target)); }
  /// The element an element action acts on.
  ElementId element_of(PlanAction a) const { return target(a).element; }
  /// Index into WorldState::drops of the zone `a` sets a load down in.
  int drop_index(PlanAction a) const;
  /// Index into the map's stairway zones (BoardState's `walkway`) of the walkway of LayCarpet/Climb `a`.
  int stairway_index(PlanAction a) const;
  /// True when `zone` (an index into Map::zones) is a starting area: there only the best spotlight counts.
  bool is_start_area(int zone) const;
  int box_count() const { return target_count(ActionKind::PickStand); }
  Vec2 box_position(int b) const;

 private:
  void add_element_targets(ActionKind k, const std::vector<ElementId>& ids);
  void add_zone_targets(ActionKind k, const std::vector<int>& zones);
  void add_clapperboards(const std::vector<ElementId>& ids);
  void add_walkways(ActionKind k, const std::vector<int>& zones);
  std::vector<Vec2> drop_slots(const Zone& z, const std::vector<Vec2>& reserved) const;
  Vec2 grasp_point(Vec2 approach, Vec2 element) const;
  double straight_time(Vec2 from, double heading_rad, Vec2 to) const;
  bool footprint_clear(Vec2 p) const;
  std::size_t slot_of(const WorldState& s, PlanAction a) const;
  bool preconditions(const WorldState& s, PlanAction a) const;
  /// The state right after `a` in `s`, without the points (applicable() looks one action ahead with it).
  void advance(WorldState& s, PlanAction a, double duration) const;
  bool can_set_down(const WorldState& after) const;

  const Map& map_;
  RobotSpec robot_;
  FieldPlanningConfig config_;
  const TravelModel* travel_ = nullptr;
  std::array<std::vector<FieldTarget>, kFieldKindCount> targets_;
  std::vector<int> stairways_;  // Map::zones indices of every stairway zone, in map order (BoardState's walkway)
  int popcorn_total_ = 0;       // popcorn of the cups and the team's machines
  double setdown_slack_s_ = 0.0;  // time left above which every load can surely be set down [Units: s]
};

}  // namespace eurosim::goap
