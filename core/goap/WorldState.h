#pragma once
/// The planner's view of the game: a world state of typed variables, GOAP actions and their outcomes.
/// Both worlds fill the same state: the thesis's grid (cells, updates) and, later, the 2015 field (mm, s).
#include <cstdint>
#include <string>
#include <vector>

#include "core/world/Geometry.h"

namespace eurosim::goap {

/// The GOAP actions. The grid world (section 4.2.2) uses PickBox and DeliverGoods; the 2015 field every
/// scoring action of one robot, PickStand to Climb (FieldDomain.h says what each does).
enum class ActionKind : std::uint8_t {
  PickBox,
  DeliverGoods,
  PickStand,       ///< take one of the team's stands into the stack
  PickBulb,        ///< take the team's bulb from its start platform onto the stack
  BuildSpotlight,  ///< set the stack (topped by the bulb when held) down in a building area
  PickCup,         ///< take a popcorn cup
  CollectPopcorn,  ///< let one of the team's popcorn machines fill the held cup
  DeliverCup,      ///< set the held cup down in one of the team's cinemas
  EmptyPopcorn,    ///< pour the held cup into the team's basket, leave the empty cup there
  FlipClapper,     ///< close one of the team's clapperboards with the side arm
  LayCarpet,       ///< lay a preloaded carpet on one of the team's walkways
  Climb,           ///< climb one of the team's walkways to the top of the stairs (the last action)
};
inline constexpr int kActionKindCount = 12;
inline constexpr ActionKind kFirstFieldKind = ActionKind::PickStand;
/// The field's action types, PickStand..Climb, in enum order.
inline constexpr int kFieldKindCount = 10;

const char* to_string(ActionKind k);
/// "pick_stand": the action type's name in files (policy heads, plans).
const char* file_name(ActionKind k);
/// 0..kFieldKindCount-1 for a field action type.
inline int field_kind_index(ActionKind k) { return static_cast<int>(k) - static_cast<int>(kFirstFieldKind); }
inline ActionKind field_kind(int index) { return static_cast<ActionKind>(index + static_cast<int>(kFirstFieldKind)); }

/// An action and the object it acts on: an index into the domain's targets of that action type (a box, stand,
/// bulb, cup, machine, building area, cinema, basket, clapperboard or walkway).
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
  std::vector<std::uint8_t> box_available;  ///< per box (grid) or own stand (field): still on the board
  std::vector<std::uint8_t> depot_open;     ///< per stand (grid) or own cinema (field): can still take a delivery
  std::vector<std::uint8_t> cup_available;  ///< per cup
  std::vector<std::uint8_t> clapper_open;   ///< per own clapperboard: not yet closed
  // The field only:
  int carried_bulb = 0;                      ///< bulbs on the carried stack [Limit: 0..1]
  std::vector<std::uint8_t> bulb_available;  ///< per bulb on an own start platform: still there
  std::vector<int> machine_popcorn;          ///< per own popcorn machine: popcorn left in it
  std::vector<std::uint8_t> walkway_open;    ///< per own walkway: no carpet laid on it yet
  int carpets_left = 0;                      ///< preloaded carpets not laid yet
  std::vector<int> drops;                    ///< per building area, then per cinema: loads set down there
  std::vector<int> spotlight_points;         ///< per building area: bonus of the best spotlight there so far
  bool climbed = false;                      ///< on top of the stairs: nothing more to do
  int picked = 0;                           ///< boxes picked so far
  int delivered = 0;                        ///< boxes delivered so far
  double score = 0.0;                       ///< reward collected so far (the domain's objective)
  bool crashed = false;
  bool timed_out = false;

  friend bool operator==(const WorldState& a, const WorldState& b);
};

/// Everything in `s` that decides the future except time and score, hashed (FNV-1a 64): two states with the
/// same configuration differ only in how good the way there was, so a search keeps the better one. A 64-bit
/// collision between two of the at most millions of states of one search is vanishingly unlikely.
std::uint64_t configuration_hash(const WorldState& s);

/// What applying an action did.
struct ActionOutcome {
  double duration = 0.0;  ///< time the action took (travel + handling)
  double reward = 0.0;    ///< change of the domain's objective (Pf on the grid)
  double cost = 0.0;      ///< what the planner minimises for this action
  bool ended = false;     ///< the episode/match ended with it (crash, time-out, nothing left)
};

}  // namespace eurosim::goap
