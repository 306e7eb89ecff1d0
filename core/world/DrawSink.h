#pragma once
/// How the engine says what to draw, in field coordinates (mm, or cells on grid maps). The render library
/// implements it on screen; tests implement it to record calls. The engine never draws by itself.
#include <string>

#include "core/world/Geometry.h"
#include "core/world/Map.h"

namespace eurosim {

/// What a primitive depicts; the renderer's theme turns (role, team) into colours and line widths.
enum class DrawRole : std::uint8_t {
  Table, Border, Zone, ForbiddenZone, Obstacle,
  Stand, Cup, Bulb, Popcorn, PopcornMachine, Clapperboard, Carpet,
  Robot, Opponent, Heading, Waypoint,
  GridCell, GridBlocked, GridBox, GridStand, GridStart, GridOpponent, ThreatArea,
  Label,
  // Match layers (the workbench): paths, the plan's route, trails, sensor rays, NavMesh overlay, targets.
  Path, Route, Trail, SensorRay, SensorHit, NavRect, NavPortal, Target, Arm, Preview,
};
inline constexpr int kDrawRoleCount = static_cast<int>(DrawRole::Preview) + 1;

class DrawSink {
 public:
  virtual ~DrawSink() = default;
  virtual void polygon(const Polygon& poly, DrawRole role, Team team, bool filled) = 0;
  virtual void circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) = 0;
  virtual void segment(Vec2 a, Vec2 b, DrawRole role, Team team) = 0;
  virtual void text(Vec2 at, const std::string& s, DrawRole role) = 0;
};

/// The extent of the map in its own units (mm or cells), for fitting a view.
Rect map_extent(const Map& map);

/// Describes the whole map in painter's order: table, zones, obstacles, elements, robots and opponent.
void draw_map(const Map& map, DrawSink& sink);

struct BoardState;
/// A field map during a match: table, zones and obstacles, and the elements where `board` has them (held
/// ones ride on a robot and are not drawn). No robots.
void draw_board(const Map& map, const BoardState& board, DrawSink& sink);
/// A robot: its footprint in `role` (Robot or Opponent) and its heading.
void draw_robot_pose(Vec2 centre, double theta_rad, double radius, DrawRole role, Team team, DrawSink& sink);

}  // namespace eurosim
