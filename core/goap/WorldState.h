#pragma once
/// The planner's view of the game: a world state of typed variables, GOAP actions and their outcomes.
/// Both worlds fill the same state: the thesis's grid (cells, updates) and, later, the 2015 field (mm, s).
#include <cstdint>
#include <string>
#include <vector>

#include "world/Geometry.h"

namespace eurosim::goap {

/// The GOAP actions of section 4.2.2. The grid world uses PickBox and DeliverGoods.
enum class ActionKind : std::uint8_t { PickBox, PickPopcorn, DeliverGoods, FlipClapper };

const char* to_string(ActionKind k);

/// An action and the object it acts on: a box (stand), cup, depot or clapperboard index of the domain.
struct PlanAction {
  ActionKind kind = ActionKind::PickBox;
  int target = 0;
  friend bool operator==(PlanAction a, PlanAction b) { return a.kind == b.kind && a.target == b.target; }
  friend bool operator!=(PlanAction a, PlanAction b) { return !(a == b); }
};

/// Typed state variables. Flags are per object; counts are totals; time is the domain's unit (updates on
/// the grid, seconds on the field).
struct WorldState {
  Vec2 robot;                               ///< robot position (cell on the grid, mm on the field)
  double heading_rad = 0.0;                 ///< robot heading (field only; 0 on the grid)
  int location = -1;                        ///< object the robot stands at: -1 start, else domain index
  double time = 0.0;                        ///< elapsed match time
  int carried = 0;                          ///< boxes (stands) carried
  int carried_cups = 0;                     ///< cups carried
  int carried_popcorn = 0;                  ///< popcorn in the carried cup
  std::vector<std::uint8_t> box_available;  ///< per box: still on the board
  std::vector<std::uint8_t> depot_open;     ///< per depot: can still take a delivery
  std::vector<std::uint8_t> cup_available;  ///< per cup
  std::vector<std::uint8_t> clapper_open;   ///< per own clapperboard: not yet closed
  int picked = 0;                           ///< boxes picked so far
  int delivered = 0;                        ///< boxes delivered so far
  double score = 0.0;                       ///< reward collected so far (the domain's objective)
  bool crashed = false;
  bool timed_out = false;

  friend bool operator==(const WorldState& a, const WorldState& b);
};

/// What applying an action did.
struct ActionOutcome {
  double duration = 0.0;  ///< time the action took (travel + handling)
  double reward = 0.0;    ///< change of the domain's objective (Pf on the grid)
  double cost = 0.0;      ///< what the planner minimises for this action
  bool ended = false;     ///< the episode/match ended with it (crash, time-out, nothing left)
};

}  // namespace eurosim::goap
