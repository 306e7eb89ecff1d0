#include "core/world/MapValidation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <unordered_map>

#include "core/common/JsonReader.h"
#include "core/world/MapLimits.h"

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

/// Free space for a disc robot of one radius, rasterised at kRasterCellMm (coarser on fields so large that
/// this would take more than kMaxReachabilityCells cells), with a flood fill from a start. Building it costs
/// O(cells + rows x polygon points + cells covered by shapes): polygons are filled row by row, never by
/// testing each cell against each edge.
class ReachabilityRaster {
 public:
  ReachabilityRaster(const Map& map, double radius_mm, Team team) : radius_(radius_mm) {
    const double area = map.field.width_mm * map.field.height_mm;
    cell_ = std::max(kRasterCellMm, std::sqrt(area / static_cast<double>(kMaxReachabilityCells)));
    nx_ = std::max(1, static_cast<int>(std::ceil(map.field.width_mm / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(map.field.height_mm / cell_)));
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
    // Step 2. Obstacles and popcorn machines, inflated by the radius: cells whose centre is closer than the
    // radius to the shape (or inside it).
    for (const Obstacle& o : map.obstacles) block(o.shape, radius_);
    for (const Element& e : map.elements) {
      if (e.type == ElementType::PopcornMachine) block(footprint(e), radius_);
    }
    // Step 3. Zones the team may not enter (the robot's centre must stay out): cells whose centre lies in one
    // of the zone's shapes.
    for (const Zone& z : map.zones) {
      if (z.forbidden_to != team) continue;
      for (const Shape& s : z.shapes) block(s, 0.0);
    }
  }

  /// Flood fill from the cell holding `start`; afterwards `reached(p, reach)` tells whether some reachable
  /// cell centre lies within `reach` of p.
  void flood(Vec2 start) {
    reached_.assign(free_.size(), 0);
    const int sx = std::clamp(static_cast<int>(start.x / cell_), 0, nx_ - 1);
    const int sy = std::clamp(static_cast<int>(start.y / cell_), 0, ny_ - 1);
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
    const int x0 = std::max(0, static_cast<int>((p.x - reach) / cell_));
    const int x1 = std::min(nx_ - 1, static_cast<int>((p.x + reach) / cell_));
    const int y0 = std::max(0, static_cast<int>((p.y - reach) / cell_));
    const int y1 = std::min(ny_ - 1, static_cast<int>((p.y + reach) / cell_));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (reached_[index(x, y)] && distance(centre(x, y), p) <= reach) return true;
      }
    }
    return false;
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
  Vec2 centre(int x, int y) const { return {(x + 0.5) * cell_, (y + 0.5) * cell_}; }
  double centre_x(int x) const { return (x + 0.5) * cell_; }
  int column_at(double x) const { return std::clamp(static_cast<int>(std::floor(x / cell_ - 0.5)), -1, nx_); }

  /// Blocks the cells within `margin` of shape `s` (margin 0: the cells whose centre lies in it).
  void block(const Shape& s, double margin) {
    if (const auto* poly = std::get_if<Polygon>(&s)) {
      block_polygon(*poly, margin);
      return;
    }
    // Rectangles and discs: each cell of the shape's bounds is tested, at constant cost.
    if (margin > 0.0) block_cells(s, margin, [&](Vec2 c) { return overlaps_disc(s, c, margin); });
    else block_cells(s, 0.0, [&](Vec2 c) { return contains(s, c); });
  }

  /// Marks blocked the cells within `margin` of the shape's bounds for which `blocked(centre)` holds.
  template <typename Pred>
  void block_cells(const Shape& s, double margin, Pred&& blocked) {
    const Rect b = bounds(s);
    const int x0 = std::clamp(static_cast<int>((b.min.x - margin) / cell_) - 1, 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((b.max.x + margin) / cell_) + 1, 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((b.min.y - margin) / cell_) - 1, 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((b.max.y + margin) / cell_) + 1, 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        std::uint8_t& f = free_[index(x, y)];
        if (f && blocked(centre(x, y))) f = 0;
      }
    }
  }

  /// A polygon, row by row: the cells inside it (even-odd, as Geometry's polygon_contains counts crossings)
  /// and the cells closer than the margin to one of its edges (distance_to_segment, as overlaps_disc judges).
  void block_polygon(const Polygon& poly, double margin) {
    // overlaps_disc(c, margin) blocks at a distance under margin - 1e-9; contains() up to 1e-9.
    const double reach = margin > 0.0 ? margin - 1e-9 : 1e-9;
    const Rect b = bounds(poly);
    const int y0 = std::clamp(static_cast<int>((b.min.y - reach) / cell_) - 1, 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((b.max.y + reach) / cell_) + 1, 0, ny_ - 1);
    std::vector<double> crossings;
    const std::size_t n = poly.points.size();
    for (int y = y0; y <= y1; ++y) {
      const double cy = (y + 0.5) * cell_;
      // Step 1. Inside: a centre is inside when an odd number of edges cross its row to its right.
      crossings.clear();
      for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = poly.points[i];
        const Vec2 c = poly.points[j];
        if ((a.y > cy) != (c.y > cy)) crossings.push_back(a.x + (cy - a.y) * (c.x - a.x) / (c.y - a.y));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        // Centres x with crossings[k] <= x < crossings[k + 1] have an odd number of crossings beyond them.
        int x = std::max(0, column_at(crossings[k]));
        while (x < nx_ && centre_x(x) < crossings[k]) ++x;
        for (; x < nx_ && centre_x(x) < crossings[k + 1]; ++x) free_[index(x, y)] = 0;
      }
      // Step 2. Near an edge: each edge's span on this row, exact at both ends.
      for (std::size_t i = 0, j = n - 1; i < n; j = i++) block_near_segment(poly.points[j], poly.points[i], reach, y, cy);
    }
  }

  /// The cells of row `y` (centre height `cy`) whose centre is closer than `reach` to segment ab.
  void block_near_segment(Vec2 a, Vec2 b, double reach, int y, double cy) {
    double lo = 0.0;
    double hi = 0.0;
    if (!capsule_span(a, b, reach, cy, lo, hi)) return;
    // The span is an interval (the set is convex); its ends are settled by the exact distance.
    int x0 = std::max(0, column_at(lo) - 1);
    int x1 = std::min(nx_ - 1, column_at(hi) + 2);
    const auto near = [&](int x) { return distance_to_segment({centre_x(x), cy}, a, b) < reach; };
    while (x0 <= x1 && !near(x0)) ++x0;
    while (x1 >= x0 && !near(x1)) --x1;
    if (x0 <= x1) std::fill(free_.begin() + static_cast<std::ptrdiff_t>(index(x0, y)),
                            free_.begin() + static_cast<std::ptrdiff_t>(index(x1, y)) + 1, std::uint8_t{0});
  }

  /// Where the row at height `cy` meets the capsule of radius `r` around segment ab: [lo, hi], or false.
  static bool capsule_span(Vec2 a, Vec2 b, double r, double cy, double& lo, double& hi) {
    bool any = false;
    const auto take = [&](double l, double h) {
      lo = any ? std::min(lo, l) : l;
      hi = any ? std::max(hi, h) : h;
      any = true;
    };
    for (const Vec2 p : {a, b}) {  // the end discs
      const double dy = cy - p.y;
      if (std::abs(dy) < r) {
        const double w = std::sqrt(r * r - dy * dy);
        take(p.x - w, p.x + w);
      }
    }
    const double len = distance(a, b);
    if (len > 0.0) {  // the band: the rectangle a ± n r, b ± n r
      const Vec2 n{-(b.y - a.y) / len * r, (b.x - a.x) / len * r};
      const Vec2 q[4] = {{a.x + n.x, a.y + n.y}, {b.x + n.x, b.y + n.y}, {b.x - n.x, b.y - n.y}, {a.x - n.x, a.y - n.y}};
      for (int k = 0; k < 4; ++k) {
        const Vec2 p = q[k];
        const Vec2 s = q[(k + 1) % 4];
        if ((p.y <= cy && cy <= s.y) || (s.y <= cy && cy <= p.y)) {
          if (p.y == s.y) {
            take(std::min(p.x, s.x), std::max(p.x, s.x));
          } else {
            const double x = p.x + (cy - p.y) * (s.x - p.x) / (s.y - p.y);
            take(x, x);
          }
        }
      }
    }
    return any;
  }

  double radius_ = 0.0;
  double cell_ = kRasterCellMm;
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

bool rects_overlap(const Rect& a, const Rect& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

/// The elements already on the table, in a uniform grid, for the overlap check. Only elements that overlap
/// no earlier one are added: they do not overlap each other, so few fit in any cell, and checking an element
/// costs a bounded number of tests however many elements are stacked on one spot. (Every overlapping pair
/// thus has at least one of its elements reported.)
class PlacedElements {
 public:
  /// Larger than every footprint (a carpet: 100 x 350 mm), so a footprint spans at most 2 x 2 cells.
  static constexpr double kCellMm = 400.0;

  /// The index of the lowest placed element whose footprint overlaps `fp`, or nullopt.
  std::optional<std::size_t> overlapping(const Shape& fp, const Rect& b, const Map& map) const {
    std::optional<std::size_t> found;
    for_cells(b, [&](std::int64_t key) {
      const auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (const std::size_t k : it->second) {
        if ((!found || k < *found) && rects_overlap(b, bounds_[k]) && shapes_overlap(fp, footprint(map.elements[k]))) found = k;
      }
    });
    return found;
  }

  void place(std::size_t index, const Rect& b) {
    if (bounds_.size() <= index) bounds_.resize(index + 1);
    bounds_[index] = b;
    for_cells(b, [&](std::int64_t key) { cells_[key].push_back(index); });
  }

 private:
  template <typename F>
  static void for_cells(const Rect& b, F&& f) {
    const auto cell = [](double v) { return static_cast<std::int64_t>(std::floor(v / kCellMm)); };
    for (std::int64_t y = cell(b.min.y); y <= cell(b.max.y); ++y) {
      for (std::int64_t x = cell(b.min.x); x <= cell(b.max.x); ++x) f(y * 1'000'000 + x);
    }
  }

  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
  std::vector<Rect> bounds_;
};

void check_elements(const Map& map, IdRegistry& ids, Diagnostics& out) {
  std::vector<Rect> obstacle_bounds;
  for (const Obstacle& o : map.obstacles) obstacle_bounds.push_back(bounds(o.shape));
  PlacedElements placed;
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
    const Rect b = bounds(fp);
    const std::string what = std::string(to_string(e.type)) + " \"" + e.name + "\" at " + at(e.position_mm);
    if (!inside_field(b, map.field)) out.add(path, what + " extends outside the field");
    for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
      if (rects_overlap(b, obstacle_bounds[k]) && shapes_overlap(fp, map.obstacles[k].shape)) {
        out.add(path, what + " lies inside obstacle \"" + map.obstacles[k].name + "\"");
      }
    }
    if (const std::optional<std::size_t> k = placed.overlapping(fp, b, map)) {
      out.add(path, what + " overlaps " + index_path("elements", *k) + " (\"" + map.elements[*k].name + "\")");
    } else {
      placed.place(i, b);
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

/// The complexity limits (MapLimits.h) for maps built in memory (the editor); the loader refuses files over
/// them before this runs. False when over one: the costlier checks are then skipped.
bool within_limits(const Map& map, Diagnostics& out) {
  const std::size_t before = out.size();
  const auto count = [&](std::size_t n, std::size_t limit, const std::string& path, const char* what) {
    if (n > limit) out.add(path, std::to_string(n) + " " + what + " is over the limit of " + std::to_string(limit));
  };
  count(map.elements.size(), kMaxMapElements, "elements", "items");
  count(map.obstacles.size(), kMaxMapObstacles, "obstacles", "items");
  count(map.zones.size(), kMaxMapZones, "zones", "items");
  count(map.robots.size(), kMaxMapRobots, "robots", "items");
  if (map.opponent) count(map.opponent->waypoints_mm.size(), kMaxWaypoints, "opponent.waypoints_mm", "waypoints");
  std::size_t points = 0;
  const auto polygon = [&](const Shape& s, const std::string& path) {
    if (const auto* p = std::get_if<Polygon>(&s)) {
      count(p->points.size(), kMaxPolygonPoints, path + ".points_mm", "points");
      points += p->points.size();
    }
  };
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) polygon(map.obstacles[i].shape, index_path("obstacles", i) + ".shape");
  for (std::size_t i = 0; i < map.zones.size(); ++i) {
    count(map.zones[i].shapes.size(), kMaxZoneShapes, index_path("zones", i) + ".shapes", "shapes");
    for (std::size_t k = 0; k < map.zones[i].shapes.size(); ++k) polygon(map.zones[i].shapes[k], index_path(index_path("zones", i) + ".shapes", k));
  }
  if (points > kMaxMapPolygonPoints) {
    out.add("", "the map's polygons have " + std::to_string(points) + " points in all, over the limit of " +
                    std::to_string(kMaxMapPolygonPoints));
  }
  if (map.field.width_mm > kMaxFieldMm || map.field.height_mm > kMaxFieldMm) {
    out.add("field", "over the limit of " + format_number(kMaxFieldMm) + " mm per side");
  }
  return out.size() == before;
}

void validate_field(const Map& map, Diagnostics& out) {
  if (!within_limits(map, out)) return;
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
