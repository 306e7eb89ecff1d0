#include "world/MapValidation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "common/JsonReader.h"

namespace eurosim {
namespace {

constexpr double kTolMm = 1e-6;
constexpr double kRasterCellMm = 10.0;        // resolution of the reachability check
constexpr double kApproachReachMm = 60.0;     // how far beyond touching a robot may be to handle an element

std::string at(Vec2 p) { return "(" + format_number(p.x) + ", " + format_number(p.y) + ")"; }

bool inside_field(const Rect& r, const FieldSpec& f) {
  return r.min.x >= -kTolMm && r.min.y >= -kTolMm && r.max.x <= f.width_mm + kTolMm &&
         r.max.y <= f.height_mm + kTolMm;
}

/// Records every id with the path that introduced it; reports reuse with both paths.
class IdRegistry {
 public:
  explicit IdRegistry(Diagnostics& out) : out_(out) {}
  void add(const std::string& id, const std::string& path) {
    auto [it, fresh] = first_.emplace(id, path);
    if (!fresh) out_.add(path + ".id", "duplicate id \"" + id + "\" (first used at " + it->second + ".id)");
  }
  bool has(const std::string& id) const { return first_.count(id) != 0; }

 private:
  Diagnostics& out_;
  std::map<std::string, std::string> first_;
};

/// Free space for a disc robot of one radius, rasterised at kRasterCellMm, with a flood fill from a start.
class ReachabilityRaster {
 public:
  ReachabilityRaster(const Map& map, double radius_mm, Team team) : radius_(radius_mm) {
    nx_ = std::max(1, static_cast<int>(std::ceil(map.field.width_mm / kRasterCellMm)));
    ny_ = std::max(1, static_cast<int>(std::ceil(map.field.height_mm / kRasterCellMm)));
    free_.assign(static_cast<std::size_t>(nx_) * ny_, 1);
    // Step 1. The border: the robot's centre stays one radius away from every edge.
    for (int y = 0; y < ny_; ++y) {
      for (int x = 0; x < nx_; ++x) {
        const Vec2 c = centre(x, y);
        if (c.x < radius_mm || c.y < radius_mm || c.x > map.field.width_mm - radius_mm ||
            c.y > map.field.height_mm - radius_mm) {
          free_[index(x, y)] = 0;
        }
      }
    }
    // Step 2. Obstacles and popcorn machines, inflated by the radius; only cells near each one are tested.
    for (const Obstacle& o : map.obstacles) block_inflated(o.shape);
    for (const Element& e : map.elements) {
      if (e.type == ElementType::PopcornMachine) block_inflated(footprint(e));
    }
    // Step 3. Zones the team may not enter (the robot's centre must stay out).
    for (const Zone& z : map.zones) {
      if (z.forbidden_to != team) continue;
      for (const Shape& s : z.shapes) block_cells(s, 0.0, [&](Vec2 c) { return z.contains(c); });
    }
  }

  /// Flood fill from the cell holding `start`; afterwards `reached(p, reach)` tells whether some reachable
  /// cell centre lies within `reach` of p.
  void flood(Vec2 start) {
    reached_.assign(free_.size(), 0);
    const int sx = std::clamp(static_cast<int>(start.x / kRasterCellMm), 0, nx_ - 1);
    const int sy = std::clamp(static_cast<int>(start.y / kRasterCellMm), 0, ny_ - 1);
    std::deque<std::pair<int, int>> queue{{sx, sy}};
    reached_[index(sx, sy)] = 1;
    while (!queue.empty()) {
      auto [x, y] = queue.front();
      queue.pop_front();
      const int dx[4] = {1, -1, 0, 0};
      const int dy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nx = x + dx[k];
        const int ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= nx_ || ny >= ny_) continue;
        const std::size_t i = index(nx, ny);
        if (free_[i] && !reached_[i]) {
          reached_[i] = 1;
          queue.emplace_back(nx, ny);
        }
      }
    }
  }

  bool reached(Vec2 p, double reach) const {
    const int x0 = std::max(0, static_cast<int>((p.x - reach) / kRasterCellMm));
    const int x1 = std::min(nx_ - 1, static_cast<int>((p.x + reach) / kRasterCellMm));
    const int y0 = std::max(0, static_cast<int>((p.y - reach) / kRasterCellMm));
    const int y1 = std::min(ny_ - 1, static_cast<int>((p.y + reach) / kRasterCellMm));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (reached_[index(x, y)] && distance(centre(x, y), p) <= reach) return true;
      }
    }
    return false;
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
  Vec2 centre(int x, int y) const { return {(x + 0.5) * kRasterCellMm, (y + 0.5) * kRasterCellMm}; }

  void block_inflated(const Shape& s) {
    block_cells(s, radius_, [&](Vec2 c) { return overlaps_disc(s, c, radius_); });
  }

  /// Marks blocked the cells within `margin` of the shape's bounds for which `blocked(centre)` holds.
  template <typename Pred>
  void block_cells(const Shape& s, double margin, Pred&& blocked) {
    const Rect b = bounds(s);
    const int x0 = std::clamp(static_cast<int>((b.min.x - margin) / kRasterCellMm) - 1, 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((b.max.x + margin) / kRasterCellMm) + 1, 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((b.min.y - margin) / kRasterCellMm) - 1, 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((b.max.y + margin) / kRasterCellMm) + 1, 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        std::uint8_t& f = free_[index(x, y)];
        if (f && blocked(centre(x, y))) f = 0;
      }
    }
  }

  double radius_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<std::uint8_t> reached_;
};

void check_shape_in_field(const Shape& s, const FieldSpec& f, const std::string& path, Diagnostics& out) {
  if (!inside_field(bounds(s), f)) {
    out.add(path, "shape extends outside the field (0..." + format_number(f.width_mm) + " × 0..." +
                      format_number(f.height_mm) + " mm)");
  }
}

void check_elements(const Map& map, IdRegistry& ids, Diagnostics& out) {
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const std::string path = index_path("elements", i);
    ids.add(e.name, path);
    const bool holds_popcorn = e.type == ElementType::Cup || e.type == ElementType::PopcornMachine;
    if (e.popcorn != 0 && !holds_popcorn) {
      out.add(path + ".popcorn", std::string("a ") + to_string(e.type) + " holds no popcorn (only cups and machines do)");
    }
    if (!e.held_by.empty()) continue;  // preloaded elements ride on their robot: no table geometry to check
    const Shape fp = footprint(e);
    const std::string what = std::string(to_string(e.type)) + " \"" + e.name + "\" at " + at(e.position_mm);
    if (!inside_field(bounds(fp), map.field)) out.add(path, what + " extends outside the field");
    for (const Obstacle& o : map.obstacles) {
      if (shapes_overlap(fp, o.shape)) out.add(path, what + " lies inside obstacle \"" + o.name + "\"");
    }
    for (std::size_t k = 0; k < i; ++k) {
      const Element& other = map.elements[k];
      if (other.held_by.empty() && shapes_overlap(fp, footprint(other))) {
        out.add(path, what + " overlaps " + index_path("elements", k) + " (\"" + other.name + "\")");
      }
    }
  }
}

void check_start(const Map& map, const Pose& start, double radius, Team team, const std::string& path,
                 Diagnostics& out) {
  const Vec2 c = start.position_mm;
  const std::string who = "a robot of radius " + format_number(radius) + " mm at " + at(c);
  bool blocked = false;
  if (c.x < radius || c.y < radius || c.x > map.field.width_mm - radius || c.y > map.field.height_mm - radius) {
    out.add(path, who + " crosses the field border");
    blocked = true;
  }
  for (const Obstacle& o : map.obstacles) {
    if (overlaps_disc(o.shape, c, radius)) {
      out.add(path, who + " overlaps obstacle \"" + o.name + "\"");
      blocked = true;
    }
  }
  for (const Element& e : map.elements) {
    if (e.held_by.empty() && shapes_overlap(footprint(e), Disc{c, radius})) {
      out.add(path, who + " overlaps element \"" + e.name + "\"");
      blocked = true;
    }
  }
  for (const Zone& z : map.zones) {
    if (z.forbidden_to == team && z.contains(c)) {
      out.add(path, who + " starts in zone \"" + z.name + "\", which is forbidden to " + to_string(team));
      blocked = true;
    }
  }
  if (blocked) return;
  // Reachable start: from it the robot must be able to approach at least one element it can score with.
  ReachabilityRaster raster(map, radius, team);
  raster.flood(c);
  int candidates = 0;
  for (const Element& e : map.elements) {
    if (!e.held_by.empty() || (e.team != team && e.team != Team::Common)) continue;
    ++candidates;
    const Rect b = bounds(footprint(e));
    const double half = std::max(b.max.x - b.min.x, b.max.y - b.min.y) / 2.0;
    if (raster.reached(e.position_mm, radius + half + kApproachReachMm)) return;
  }
  if (candidates > 0) {
    out.add(path, "unreachable start: from " + at(c) + " the robot cannot get near any of the " +
                      std::to_string(candidates) + " elements it could score with");
  }
}

/// Capabilities must agree with the map: the robot can only lay carpets the map preloads on it (carpet
/// elements it holds), and a cup it can take must fit its cup holder.
void check_capabilities(const Map& map, const RobotSpec& r, const std::string& path, Diagnostics& out) {
  const RobotCapabilities& c = r.capabilities;
  int held = 0;
  int fullest_cup = 0;
  for (const Element& e : map.elements) {
    if (e.type == ElementType::Carpet && e.held_by == r.name) ++held;
    if (e.type == ElementType::Cup && e.held_by.empty()) fullest_cup = std::max(fullest_cup, e.popcorn);
  }
  if (c.carpets > held) {
    out.add(path + ".carpets", "expected at most the carpet elements the map preloads on \"" + r.name + "\" (" +
                                   std::to_string(held) + "), got " + std::to_string(c.carpets));
  }
  if (c.cups > 0 && fullest_cup > c.cup_capacity_popcorn) {
    out.add(path + ".cup_capacity_popcorn", "a cup of this map holds " + std::to_string(fullest_cup) +
                                                " popcorn, more than the robot's cup takes (" +
                                                std::to_string(c.cup_capacity_popcorn) + ")");
  }
}

void validate_field(const Map& map, Diagnostics& out) {
  IdRegistry ids(out);
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) {
    const std::string path = index_path("obstacles", i);
    ids.add(map.obstacles[i].name, path);
    check_shape_in_field(map.obstacles[i].shape, map.field, path + ".shape", out);
  }
  for (std::size_t i = 0; i < map.zones.size(); ++i) {
    const Zone& z = map.zones[i];
    const std::string path = index_path("zones", i);
    ids.add(z.name, path);
    for (std::size_t k = 0; k < z.shapes.size(); ++k) {
      check_shape_in_field(z.shapes[k], map.field, index_path(path + ".shapes", k), out);
    }
    if (z.forbidden_to && *z.forbidden_to == z.team) {
      out.add(path + ".forbidden_to", "a zone cannot be forbidden to the team that owns it");
    }
  }
  check_elements(map, ids, out);
  if (map.robots.empty()) out.add("robots", "a field map needs at least one robot of ours");
  for (std::size_t i = 0; i < map.robots.size(); ++i) {
    const RobotSpec& r = map.robots[i];
    const std::string path = index_path("robots", i);
    ids.add(r.name, path);
    check_start(map, r.start, r.radius_mm, r.team, path + ".start", out);
    check_capabilities(map, r, path + ".capabilities", out);
  }
  if (map.opponent) {
    const OpponentSpec& o = *map.opponent;
    ids.add(o.name, "opponent");
    check_start(map, o.start, o.radius_mm, o.team, "opponent.start", out);
    for (const RobotSpec& r : map.robots) {
      if (r.team == o.team) out.add("opponent.team", "the opponent plays for the same team as robot \"" + r.name + "\"");
      if (distance(r.start.position_mm, o.start.position_mm) < r.radius_mm + o.radius_mm) {
        out.add("opponent.start", "the opponent starts on top of robot \"" + r.name + "\"");
      }
    }
  }
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const std::string& holder = map.elements[i].held_by;
    const bool is_robot = std::any_of(map.robots.begin(), map.robots.end(), [&](const RobotSpec& r) { return r.name == holder; }) ||
                          (map.opponent && map.opponent->name == holder);
    if (!holder.empty() && !is_robot) {
      out.add(index_path("elements", i) + ".held_by", "no robot is called \"" + holder + "\"");
    }
  }
}

std::string cell_text(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

void validate_grid(const Map& map, Diagnostics& out) {
  const GridSpec& g = map.grid;
  const auto idx = [&](Cell c) { return static_cast<std::size_t>(c.y) * g.width_cells + c.x; };
  // What occupies each cell, with the path that put it there, so that clashes name both entries.
  std::vector<std::string> owner(static_cast<std::size_t>(g.width_cells) * g.height_cells);
  const auto claim = [&](Cell c, const std::string& path, const char* what) {
    std::string& o = owner[idx(c)];
    if (!o.empty()) {
      out.add(path, std::string(what) + " on cell " + cell_text(c) + ", already taken by " + o);
      return false;
    }
    o = path;
    return true;
  };
  for (std::size_t i = 0; i < g.blocked.size(); ++i) claim(g.blocked[i], index_path("grid.blocked", i), "blocked cell");
  claim(g.start, "start_cell", "start");
  for (std::size_t i = 0; i < g.stands.size(); ++i) claim(g.stands[i], index_path("stands", i), "stand");
  for (std::size_t i = 0; i < g.boxes.size(); ++i) claim(g.boxes[i], index_path("boxes", i), "box");
  if (g.stands.empty()) out.add("stands", "a grid map needs at least one stand");
  if (g.boxes.empty() && g.carried_boxes == 0) out.add("boxes", "a grid map needs at least one box to pick or carry");
  if (g.opponent) {
    const std::string& o = owner[idx(g.opponent->cell)];
    if (o.rfind("grid.blocked", 0) == 0) out.add("opponent.cell", "the opponent stands on blocked cell " + cell_text(g.opponent->cell));
  }
  const std::vector<int> dist = grid_distances(g, g.start);
  const auto reach = [&](const std::vector<Cell>& cells, const char* key) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (dist[idx(cells[i])] < 0) {
        out.add(index_path(key, i), "cell " + cell_text(cells[i]) + " cannot be reached from the start " + cell_text(g.start));
      }
    }
  };
  reach(g.boxes, "boxes");
  reach(g.stands, "stands");
}

}  // namespace

std::vector<int> grid_distances(const GridSpec& grid, Cell from) {
  const int w = grid.width_cells;
  const int h = grid.height_cells;
  std::vector<int> dist(static_cast<std::size_t>(w) * h, -1);
  std::vector<std::uint8_t> blocked(dist.size(), 0);
  for (Cell c : grid.blocked) blocked[static_cast<std::size_t>(c.y) * w + c.x] = 1;
  const std::size_t start = static_cast<std::size_t>(from.y) * w + from.x;
  if (blocked[start]) return dist;
  std::deque<Cell> queue{from};
  dist[start] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const int d = dist[static_cast<std::size_t>(c.y) * w + c.x];
    const Cell next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (Cell n : next) {
      if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h) continue;
      const std::size_t i = static_cast<std::size_t>(n.y) * w + n.x;
      if (blocked[i] || dist[i] >= 0) continue;
      dist[i] = d + 1;
      queue.push_back(n);
    }
  }
  return dist;
}

void validate_map(const Map& map, Diagnostics& out) {
  if (map.kind == MapKind::Field) {
    validate_field(map, out);
  } else {
    validate_grid(map, out);
  }
}

}  // namespace eurosim
