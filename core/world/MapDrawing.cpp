#include "core/world/DrawSink.h"

#include "core/world/BoardState.h"
#include "core/world/DrawOverlays.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace eurosim {
namespace {

DrawRole element_role(ElementType t) {
  switch (t) {
    case ElementType::Stand: return DrawRole::Stand;
    case ElementType::Cup: return DrawRole::Cup;
    case ElementType::Bulb: return DrawRole::Bulb;
    case ElementType::Popcorn: return DrawRole::Popcorn;
    case ElementType::PopcornMachine: return DrawRole::PopcornMachine;
    case ElementType::Clapperboard: return DrawRole::Clapperboard;
    case ElementType::Carpet: return DrawRole::Carpet;
  }
  return DrawRole::Stand;
}

void draw_shape(const Shape& s, DrawRole role, Team team, bool filled, DrawSink& sink) {
  if (const auto* d = std::get_if<Disc>(&s)) {
    sink.circle(d->center, d->radius, role, team, filled);
  } else {
    sink.polygon(outline(s), role, team, filled);
  }
}

void draw_robot(Vec2 c, double theta, double radius, DrawRole role, Team team, DrawSink& sink) {
  sink.circle(c, radius, role, team, true);
  sink.circle(c, radius, DrawRole::Border, team, false);
  sink.segment(c, {c.x + radius * std::cos(theta), c.y + radius * std::sin(theta)}, DrawRole::Heading, team);
}

void draw_table(const Map& map, DrawSink& sink) {
  sink.polygon(outline(Rect{{0, 0}, {map.field.width_mm, map.field.height_mm}}), DrawRole::Table, Team::Common, true);
  // Zones that are forbidden to someone are drawn first so that the owner's colour stays visible on top.
  for (const Zone& z : map.zones) {
    const DrawRole role = z.has_role(ZoneRole::StartingArea) || z.has_role(ZoneRole::Cinema) ||
                                  z.has_role(ZoneRole::BuildingArea)
                              ? DrawRole::Zone
                              : DrawRole::ForbiddenZone;
    if (role == DrawRole::ForbiddenZone && !z.has_role(ZoneRole::Forbidden)) continue;
    for (const Shape& s : z.shapes) draw_shape(s, role, z.team, true, sink);
  }
  for (const Obstacle& o : map.obstacles) draw_shape(o.shape, DrawRole::Obstacle, Team::Common, true, sink);
  for (const Zone& z : map.zones) {
    if (!z.has_role(ZoneRole::Stairway) && !z.has_role(ZoneRole::Basket)) continue;
    for (const Shape& s : z.shapes) draw_shape(s, DrawRole::Border, z.team, false, sink);
  }
  sink.polygon(outline(Rect{{0, 0}, {map.field.width_mm, map.field.height_mm}}), DrawRole::Border, Team::Common, false);
}

/// Elements where `board` has them; held ones ride on a robot and are not drawn here. Closed clapperboards
/// and knocked-over elements are drawn as outlines; stacks get their height on top.
void draw_elements(const Map& map, const BoardState& board, DrawSink& sink) {
  struct Stack {
    Vec2 base;
    Team team = Team::Common;
    int height = 0;
  };
  std::map<int, Stack> stacks;
  for (std::size_t i = 0; i < map.elements.size() && i < board.elements.size(); ++i) {
    const ElementState& s = board.elements[i];
    if (!s.on_table()) continue;
    Element e = map.elements[i];
    e.position_mm = s.position_mm;
    const bool solid = s.upright && !s.closed;
    draw_shape(footprint(e), element_role(e.type), e.team, solid, sink);
    if (s.stack < 0) continue;
    Stack& st = stacks[s.stack];
    st.height = std::max(st.height, s.level + 1);
    if (s.level == 0) {
      st.base = s.position_mm;
      st.team = e.team;
    }
  }
  for (const auto& [id, st] : stacks) draw_stack_height(st.base, st.height, st.team, sink);
}

void draw_field(const Map& map, DrawSink& sink) {
  draw_table(map, sink);
  draw_elements(map, initial_board(map), sink);
  for (const RobotSpec& r : map.robots) {
    draw_robot(r.start.position_mm, r.start.theta_rad, r.radius_mm, DrawRole::Robot, r.team, sink);
  }
  if (map.opponent) {
    const OpponentSpec& o = *map.opponent;
    for (std::size_t i = 0; i + 1 < o.waypoints_mm.size(); ++i) {
      sink.segment(o.waypoints_mm[i], o.waypoints_mm[i + 1], DrawRole::Waypoint, o.team);
    }
    for (const Vec2& w : o.waypoints_mm) sink.circle(w, 20.0, DrawRole::Waypoint, o.team, true);
    draw_robot(o.start.position_mm, o.start.theta_rad, o.radius_mm, DrawRole::Opponent, o.team, sink);
  }
}

Polygon cell_square(Cell c, double inset) {
  return outline(Rect{{c.x + inset, c.y + inset}, {c.x + 1.0 - inset, c.y + 1.0 - inset}});
}

void draw_grid(const Map& map, DrawSink& sink) {
  const GridSpec& g = map.grid;
  sink.polygon(outline(Rect{{0, 0}, {double(g.width_cells), double(g.height_cells)}}), DrawRole::Table, Team::Common, true);
  if (g.opponent) {
    // The threat area: every cell within the threat distance (Manhattan), where picking a box is a crash.
    const int d = g.opponent->threat_distance_cells;
    for (int dy = -d; dy <= d; ++dy) {
      for (int dx = -d; dx <= d; ++dx) {
        const Cell c{g.opponent->cell.x + dx, g.opponent->cell.y + dy};
        if (std::abs(dx) + std::abs(dy) > d || c.x < 0 || c.y < 0 || c.x >= g.width_cells || c.y >= g.height_cells) continue;
        sink.polygon(cell_square(c, 0.0), DrawRole::ThreatArea, Team::Green, true);
      }
    }
  }
  for (Cell c : g.blocked) sink.polygon(cell_square(c, 0.0), DrawRole::GridBlocked, Team::Common, true);
  for (int x = 0; x <= g.width_cells; ++x) sink.segment({double(x), 0}, {double(x), double(g.height_cells)}, DrawRole::GridCell, Team::Common);
  for (int y = 0; y <= g.height_cells; ++y) sink.segment({0, double(y)}, {double(g.width_cells), double(y)}, DrawRole::GridCell, Team::Common);
  for (Cell c : g.stands) sink.polygon(cell_square(c, 0.08), DrawRole::GridStand, Team::Yellow, true);
  for (Cell c : g.boxes) sink.polygon(cell_square(c, 0.22), DrawRole::GridBox, Team::Yellow, true);
  sink.circle({g.start.x + 0.5, g.start.y + 0.5}, 0.4, DrawRole::GridStart, Team::Yellow, true);
  if (g.opponent) sink.circle({g.opponent->cell.x + 0.5, g.opponent->cell.y + 0.5}, 0.4, DrawRole::GridOpponent, Team::Green, true);
}

}  // namespace

Rect map_extent(const Map& map) {
  if (map.kind == MapKind::Grid) return {{0, 0}, {double(map.grid.width_cells), double(map.grid.height_cells)}};
  return {{0, 0}, {map.field.width_mm, map.field.height_mm}};
}

void draw_board(const Map& map, const BoardState& board, DrawSink& sink) {
  draw_table(map, sink);
  draw_elements(map, board, sink);
}

void draw_stack_height(Vec2 base, int height, Team team, DrawSink& sink) {
  if (height < 2) return;
  Element stand;
  stand.position_mm = base;
  const double stand_radius = std::get<Disc>(footprint(stand)).radius;  // a default Element is a stand
  for (int k = 1; k < height; ++k) sink.circle(base, stand_radius + k * kStackRingStepMm, DrawRole::Border, team, false);
  sink.text(base, std::to_string(height), DrawRole::Label);
}

bool clip_segment(const Rect& r, Vec2& a, Vec2& b) {
  // a + t (b - a) for t in [t0, t1]; each edge narrows the interval from its side.
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  double t0 = 0.0;
  double t1 = 1.0;
  const auto narrow = [&](double p, double q) {  // p t <= q
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    return t0 <= t1;
  };
  if (!narrow(-dx, a.x - r.min.x) || !narrow(dx, r.max.x - a.x) || !narrow(-dy, a.y - r.min.y) ||
      !narrow(dy, r.max.y - a.y)) {
    return false;
  }
  // An end inside stays exactly where it was; a cut end is put on the edge exactly (no rounding past it).
  const auto on_rect = [&](double t) {
    return Vec2{std::clamp(a.x + t * dx, r.min.x, r.max.x), std::clamp(a.y + t * dy, r.min.y, r.max.y)};
  };
  const Vec2 cut_a = t0 > 0.0 ? on_rect(t0) : a;
  if (t1 < 1.0) b = on_rect(t1);
  a = cut_a;
  return true;
}

bool is_overlay(DrawRole role) {
  switch (role) {
    case DrawRole::Path: case DrawRole::Route: case DrawRole::Trail: case DrawRole::SensorRay:
    case DrawRole::SensorHit: case DrawRole::NavRect: case DrawRole::NavPortal: case DrawRole::Target:
    case DrawRole::Preview:
      return true;
    default:
      return false;
  }
}

void TableClipSink::polygon(const Polygon& poly, DrawRole role, Team team, bool filled) {
  inner_.polygon(poly, role, team, filled);
}

void TableClipSink::circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) {
  if (is_overlay(role) && !contains(table_, centre)) return;
  inner_.circle(centre, radius, role, team, filled);
}

void TableClipSink::segment(Vec2 a, Vec2 b, DrawRole role, Team team) {
  if (is_overlay(role) && !clip_segment(table_, a, b)) return;
  inner_.segment(a, b, role, team);
}

void TableClipSink::text(Vec2 at, const std::string& s, DrawRole role) {
  if (is_overlay(role) && !contains(table_, at)) return;
  inner_.text(at, s, role);
}

void draw_robot_pose(Vec2 centre, double theta_rad, double radius, DrawRole role, Team team, DrawSink& sink) {
  draw_robot(centre, theta_rad, radius, role, team, sink);
}

void draw_map(const Map& map, DrawSink& sink) {
  if (map.kind == MapKind::Grid) {
    draw_grid(map, sink);
  } else {
    draw_field(map, sink);
  }
}

}  // namespace eurosim
