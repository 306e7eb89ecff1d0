#pragma once
/// The map model: everything a map file describes. Two kinds share one format: the continuous Eurobot field
/// (millimetres, radians) and the thesis's grid experiment (cells, updates).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/world/Geometry.h"

namespace eurosim {

enum class Team : std::uint8_t { Yellow, Green, Common };
enum class MapKind : std::uint8_t { Field, Grid };
enum class RuleSet : std::uint8_t { Eurobot2015, ThesisGrid };

enum class ElementType : std::uint8_t { Stand, Cup, Bulb, Popcorn, PopcornMachine, Clapperboard, Carpet };
inline constexpr int kElementTypeCount = 7;

/// Roles a zone plays in the rules; one zone may have several (a starting area is also a cinema and a
/// building area in 2015).
enum class ZoneRole : std::uint8_t { StartingArea, Cinema, BuildingArea, Basket, Stairway, Forbidden };
inline constexpr int kZoneRoleCount = 6;

/// Typed handle of a game element: its index in `Map::elements`. Stable for the life of a map; the file's
/// string id (`Element::name`) is what crosses file and wire boundaries.
struct ElementId {
  std::uint32_t index = UINT32_MAX;
  bool valid() const { return index != UINT32_MAX; }
  friend bool operator==(ElementId a, ElementId b) { return a.index == b.index; }
  friend bool operator!=(ElementId a, ElementId b) { return a.index != b.index; }
};

struct Pose {
  Vec2 position_mm;
  double theta_rad = 0.0;  ///< heading, 0 = +x, counter-clockwise positive in field coordinates
};

struct FieldSpec {
  double width_mm = 3000.0;   ///< along x [Limit: > 0]
  double height_mm = 2000.0;  ///< along y [Limit: > 0]
};

/// A static obstacle: robots never enter it (stairs, border fixtures).
struct Obstacle {
  std::string name;
  Shape shape;
};

struct Zone {
  std::string name;
  Team team = Team::Common;            ///< owner; Common for shared zones
  std::vector<ZoneRole> roles;         ///< at least one
  std::optional<Team> forbidden_to;    ///< a team whose robots may never enter
  std::vector<Shape> shapes;           ///< the zone is the union of these
  bool has_role(ZoneRole r) const;
  bool contains(Vec2 p) const;
};

struct Element {
  std::string name;                    ///< unique id in the file, e.g. "stand.yellow.1"
  ElementType type = ElementType::Stand;
  Team team = Team::Common;
  Vec2 position_mm;                    ///< centre of the footprint
  int popcorn = 0;                     ///< popcorn held (cups: 4, machines: 5 at the start) [Limit: >= 0]
  std::string held_by;                 ///< robot name when preloaded (carpets), empty when on the table
};

/// What a robot can do besides driving: the map's `robots[i].capabilities` (every key optional). A map
/// without the key gets these defaults, which are what EuroSim's robot could do before capabilities existed
/// (stacks of 4 stands, one cup, a clapperboard arm); the real field's map declares the full 2015 robot.
struct RobotCapabilities {
  int stand_capacity = 4;          ///< stands held as one stack [Limit: 1..8]
  bool bulb = false;               ///< can put the team's bulb on top of its stack (spotlights)
  int cups = 1;                    ///< cups it can carry at once [Limit: 0..1]
  bool popcorn = false;            ///< can take popcorn from the team's machines into a held cup and pour a
                                   ///< cup into the team's basket
  int cup_capacity_popcorn = 14;   ///< popcorn a held cup takes at most, its own included [Limit: 1..40]
  bool clapper_arm = true;         ///< has the side arm that closes clapperboards
  int carpets = 0;                 ///< preloaded carpets: the map's carpet elements held by this robot [Limit: 0..4]
  bool climb = false;              ///< can climb the team's stairway (the thesis gives that to a second robot)
  friend bool operator==(const RobotCapabilities& a, const RobotCapabilities& b);
};

/// Our team's robot. Speeds are the limits the motion model and the planner's time estimates use.
struct RobotSpec {
  std::string name;
  Team team = Team::Yellow;
  Pose start;
  double radius_mm = 150.0;               ///< footprint radius [Limit: > 0]
  double max_speed_mm_s = 500.0;          ///< [Limit: > 0]
  double max_accel_mm_s2 = 800.0;         ///< [Limit: > 0]
  double max_turn_rad_s = 3.0;            ///< [Limit: > 0]
  double max_turn_accel_rad_s2 = 6.0;     ///< [Limit: > 0]
  RobotCapabilities capabilities;
};

enum class OpponentBehaviour : std::uint8_t { Static, Patrol };

struct OpponentSpec {
  std::string name = "opponent";
  Team team = Team::Green;
  Pose start;
  double radius_mm = 150.0;
  double speed_mm_s = 400.0;
  OpponentBehaviour behaviour = OpponentBehaviour::Static;
  std::vector<Vec2> waypoints_mm;         ///< patrol route, visited in order and repeated
};

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

struct GridOpponent {
  Cell cell;
  int threat_distance_cells = 1;  ///< picking a box within this Manhattan distance is a crash [Limit: >= 0]
};

/// The thesis's grid experiment (DESIGN.md). x grows to the right, y downwards, like the field's y.
struct GridSpec {
  int width_cells = 0;                      ///< [Limit: 1..1000]
  int height_cells = 0;                     ///< [Limit: 1..1000]
  std::vector<Cell> blocked;
  std::vector<Cell> boxes;
  std::vector<Cell> stands;
  Cell start;
  std::optional<GridOpponent> opponent;
  std::optional<int> time_limit_updates;    ///< episode length limit [Limit: >= 1]
  int carried_boxes = 0;                    ///< boxes already carried at the start [Limit: 0..capacity]
  int capacity = 5;                         ///< boxes the robot can carry [Limit: >= 1]
};

struct Map {
  std::string name;
  std::string description;
  MapKind kind = MapKind::Field;
  RuleSet rules = RuleSet::Eurobot2015;
  // Field maps:
  FieldSpec field;
  std::vector<Obstacle> obstacles;
  std::vector<Zone> zones;
  std::vector<Element> elements;
  std::vector<RobotSpec> robots;
  std::optional<OpponentSpec> opponent;
  // Grid maps:
  GridSpec grid;

  ElementId find_element(const std::string& element_name) const;
  const Element& element(ElementId id) const { return elements.at(id.index); }
};

const char* to_string(Team t);
const char* to_string(ElementType t);
const char* to_string(ZoneRole r);
const char* to_string(MapKind k);
const char* to_string(RuleSet r);
const char* to_string(OpponentBehaviour b);

/// The element's footprint on the table (type-specific size: a stand is a 60 mm disc, a clapperboard a
/// 160 × 30 mm rectangle against the front border, ...).
Shape footprint(const Element& e);

/// The other team (Common stays Common).
Team opposite(Team t);

}  // namespace eurosim
