#include "core/nav/NavMesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eurosim::nav {
namespace {

constexpr std::int32_t kBlocked = -1;
constexpr std::int32_t kPending = -2;  // free, not yet part of a rectangle
[[maybe_unused]] constexpr int kMaxCellsPerSide = 4096;  // checked by an assert
constexpr double kOnLineTol = 1e-9;    // in cells: a coordinate this close to a grid line lies on it
constexpr double kZoneTolMm = 1e-6;    // keeps free cells strictly outside forbidden areas, boundary included

CellBox united(const CellBox& a, const CellBox& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

double perimeter_position(const Rect& box, Vec2 p, int side) {
  const double w = box.max.x - box.min.x;
  const double h = box.max.y - box.min.y;
  switch (side) {
    case 0: return p.x - box.min.x;
    case 1: return w + (p.y - box.min.y);
    case 2: return w + h + (box.max.x - p.x);
    default: return 2.0 * w + h + (box.max.y - p.y);
  }
}

NavInput nav_input_from_map(const Map& map, Team team, const std::vector<ElementId>& blocked_elements) {
  NavInput in;
  in.field = map.field;
  for (const Obstacle& o : map.obstacles) in.obstacles.push_back(o.shape);
  for (const Element& e : map.elements) {
    if (e.type == ElementType::PopcornMachine) in.obstacles.push_back(footprint(e));
  }
  for (ElementId id : blocked_elements) {
    const Element& e = map.element(id);
    if (e.type != ElementType::PopcornMachine && e.held_by.empty()) in.removable.push_back(footprint(e));
  }
  for (const Zone& z : map.zones) {
    if (z.forbidden_to == team) in.forbidden.insert(in.forbidden.end(), z.shapes.begin(), z.shapes.end());
  }
  return in;
}

std::vector<ElementId> table_elements_except(const Map& map, ElementId except) {
  std::vector<ElementId> ids;
  for (std::uint32_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    if (e.held_by.empty() && e.type != ElementType::PopcornMachine && ElementId{i} != except) ids.push_back({i});
  }
  return ids;
}

NavMesh::NavMesh(const NavInput& input, const NavMeshConfig& config)
    : config_(config), input_(input), removed_(input.removable.size(), 0),
      inflation_mm_(config.robot_radius_mm + config.margin_mm) {
  assert(config.cell_mm > 0.0 && config.robot_radius_mm > 0.0 && config.margin_mm >= 0.0);
  const double cell = config.cell_mm;
  // Step 1. Rasterise the field at cell_mm; every cell starts free, waiting to be merged.
  nx_ = std::max(1, static_cast<int>(std::ceil(input.field.width_mm / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(input.field.height_mm / cell)));
  assert(nx_ <= kMaxCellsPerSide && ny_ <= kMaxCellsPerSide);
  static_.owner.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), kPending);

  // Step 2. Inflate. A cell is blocked when its centre lies within radius + margin of the border or of an
  // obstacle (signed distances are evaluated only near each obstacle's bounds), or within half a cell
  // diagonal of a forbidden area (so that no point of a free cell lies in it).
  const double r = inflation_mm_;
  const Rect field{{0.0, 0.0}, {input.field.width_mm, input.field.height_mm}};
  block_cells(field, 0.0, [&](Vec2 c) {
    return c.x < r || c.y < r || c.x > field.max.x - r || c.y > field.max.y - r;
  });
  for (const std::vector<Shape>* list : {&input.obstacles, &input.removable}) {
    for (const Shape& s : *list) block_cells(bounds(s), r, [&](Vec2 c) { return signed_distance(s, c) < r; });
  }
  const double half_diagonal = cell * std::sqrt(0.5) + kZoneTolMm;
  for (const Shape& s : input.forbidden) {
    block_cells(bounds(s), half_diagonal, [&](Vec2 c) { return signed_distance(s, c) < half_diagonal; });
  }

  // Step 3. Merge the free cells into large rectangles.
  merge_cells(static_, {0, 0, nx_, ny_});

  // Step 4. Connect rectangles that share an edge segment; the shared segment is the portal.
  for (int i = 0; i < static_cast<int>(static_.rects.size()); ++i) add_portals(static_, i, false, 0);

  active_ = static_;
  rebuild_links();
}

double NavMesh::guaranteed_clearance_mm() const { return inflation_mm_ - config_.cell_mm * std::sqrt(0.5); }

LinkRange NavMesh::links(int rect) const {
  const auto r = static_cast<std::size_t>(rect);
  return {links_.data() + link_begin_[r], links_.data() + link_begin_[r + 1]};
}

int NavMesh::rect_of_cell(int x, int y) const {
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  return std::max(-1, active_.owner[index(x, y)]);
}

bool NavMesh::static_cell_free(int x, int y) const {
  return x >= 0 && y >= 0 && x < nx_ && y < ny_ && static_.owner[index(x, y)] >= 0;
}

int NavMesh::locate(Vec2 p) const {
  // A point on a grid line belongs to the closed squares on both sides: try the cell below it too.
  const double gx = p.x / config_.cell_mm;
  const double gy = p.y / config_.cell_mm;
  const int fx = static_cast<int>(std::floor(gx));
  const int fy = static_cast<int>(std::floor(gy));
  const bool on_x = std::abs(gx - std::round(gx)) < kOnLineTol;
  const bool on_y = std::abs(gy - std::round(gy)) < kOnLineTol;
  const int cx = static_cast<int>(std::round(gx));
  const int cy = static_cast<int>(std::round(gy));
  const int xs[2] = {on_x ? cx : fx, on_x ? cx - 1 : fx};
  const int ys[2] = {on_y ? cy : fy, on_y ? cy - 1 : fy};
  for (int y : ys) {
    for (int x : xs) {
      const int r = rect_of_cell(x, y);
      if (r >= 0) return r;
    }
  }
  return -1;
}

Vec2 NavMesh::centre(int x, int y) const { return {(x + 0.5) * config_.cell_mm, (y + 0.5) * config_.cell_mm}; }

CellBox NavMesh::cells_near(const Rect& box, double grow_mm) const {
  // Cells outside this box have centres farther than grow_mm from `box`.
  const double c = config_.cell_mm;
  const auto lo = [&](double v, int n) { return std::clamp(static_cast<int>(std::floor(v / c)), 0, n); };
  const auto hi = [&](double v, int n) { return std::clamp(static_cast<int>(std::floor(v / c)) + 1, 0, n); };
  return {lo(box.min.x - grow_mm, nx_), lo(box.min.y - grow_mm, ny_), hi(box.max.x + grow_mm, nx_),
          hi(box.max.y + grow_mm, ny_)};
}

template <typename Blocked>
void NavMesh::block_cells(const Rect& box, double grow_mm, Blocked&& blocked) {
  const CellBox b = cells_near(box, grow_mm);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      std::int32_t& o = static_.owner[index(x, y)];
      if (o == kPending && blocked(centre(x, y))) o = kBlocked;
    }
  }
}

std::vector<CellBox> NavMesh::greedy_cover(const Layer& layer, const CellBox& region, bool columns) const {
  // Works in (u, v) = (x, y), or (y, x) for a column-major scan, on a copy of the region's pending cells.
  const int u1 = columns ? region.y1 - region.y0 : region.x1 - region.x0;
  const int v1 = columns ? region.x1 - region.x0 : region.y1 - region.y0;
  std::vector<char> open(static_cast<std::size_t>(u1) * static_cast<std::size_t>(v1), 0);
  const auto at = [&](int u, int v) -> char& { return open[static_cast<std::size_t>(v) * static_cast<std::size_t>(u1) + static_cast<std::size_t>(u)]; };
  for (int v = 0; v < v1; ++v) {
    for (int u = 0; u < u1; ++u) {
      const int x = region.x0 + (columns ? v : u);
      const int y = region.y0 + (columns ? u : v);
      at(u, v) = layer.owner[index(x, y)] == kPending;
    }
  }
  const auto run = [&](int u, int v, int limit) {
    int n = 0;
    while (u + n < limit && at(u + n, v)) ++n;
    return n;
  };
  // Each open cell, in scan order, seeds the largest-area rectangle of open cells that has it as its first
  // corner (widths shrink line by line; the scan stops when no longer rectangle can win).
  std::vector<CellBox> out;
  for (int v = 0; v < v1; ++v) {
    for (int u = 0; u < u1; ++u) {
      if (!at(u, v)) continue;
      int width = run(u, v, u1);
      int best_w = width;
      int best_h = 1;
      for (int vv = v + 1; vv < v1 && width * (v1 - v) > best_w * best_h; ++vv) {
        width = run(u, vv, u + width);
        if (width == 0) break;
        if (width * (vv - v + 1) > best_w * best_h) {
          best_w = width;
          best_h = vv - v + 1;
        }
      }
      for (int vv = v; vv < v + best_h; ++vv) std::fill_n(&at(u, vv), best_w, 0);
      out.push_back(columns ? CellBox{region.x0 + v, region.y0 + u, region.x0 + v + best_h, region.y0 + u + best_w}
                            : CellBox{region.x0 + u, region.y0 + v, region.x0 + u + best_w, region.y0 + v + best_h});
    }
  }
  return out;
}

void NavMesh::merge_cells(Layer& layer, const CellBox& region) const {
  // Both scan orders; the cover with fewer rectangles wins (ties: row-major). Fewer rectangles mean fewer
  // search nodes, and the better order depends on the map (long one-cell strips beside curved obstacles
  // appear in one order or the other).
  const std::vector<CellBox> rows = greedy_cover(layer, region, false);
  const std::vector<CellBox> cols = greedy_cover(layer, region, true);
  const double c = config_.cell_mm;
  for (const CellBox& b : cols.size() < rows.size() ? cols : rows) {
    const auto id = static_cast<std::int32_t>(layer.rects.size());
    for (int y = b.y0; y < b.y1; ++y) std::fill_n(layer.owner.begin() + static_cast<std::ptrdiff_t>(index(b.x0, y)), b.x1 - b.x0, id);
    layer.rects.push_back({b, {{b.x0 * c, b.y0 * c}, {b.x1 * c, b.y1 * c}}});
  }
}

void NavMesh::add_portals(Layer& layer, int rect, bool lower_sides, int first_new) const {
  // Walks the cells just outside one side of `rect`; each run of one neighbour is one portal. The upper sides
  // (x1, y1) find every pair once during the build. After a dynamic re-merge the new rectangles also walk
  // their lower sides, for old neighbours only (pairs of new ones are found from an upper side).
  const CellBox b = layer.rects[static_cast<std::size_t>(rect)].cells;
  const double c = config_.cell_mm;
  const auto neighbour = [&](bool vertical, int outside, int k) {
    const int x = vertical ? outside : k;
    const int y = vertical ? k : outside;
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return kBlocked;
    return layer.owner[index(x, y)];
  };
  // vertical: the side is the segment x = line (cells) beside column `outside`; else y = line beside a row.
  const auto walk = [&](bool vertical, int outside, int line, int below) {
    const int to = vertical ? b.y1 : b.x1;
    for (int k = vertical ? b.y0 : b.x0; k < to;) {
      const std::int32_t n = neighbour(vertical, outside, k);
      int end = k + 1;
      while (end < to && neighbour(vertical, outside, end) == n) ++end;
      if (n >= 0 && n < below) {
        const Vec2 from = vertical ? Vec2{line * c, k * c} : Vec2{k * c, line * c};
        const Vec2 to_mm = vertical ? Vec2{line * c, end * c} : Vec2{end * c, line * c};
        layer.portals.push_back({rect, n, from, to_mm});
      }
      k = end;
    }
  };
  constexpr int kAny = INT32_MAX;
  walk(true, b.x1, b.x1, kAny);
  walk(false, b.y1, b.y1, kAny);
  if (lower_sides) {
    walk(true, b.x0 - 1, b.x0, first_new);
    walk(false, b.y0 - 1, b.y0, first_new);
  }
}

bool NavMesh::reflex_vertex(int x, int y) const {
  return cell_free(x - 1, y - 1) + cell_free(x, y - 1) + cell_free(x - 1, y) + cell_free(x, y) == 3;
}

void NavMesh::rebuild_links() {
  // Compressed adjacency: the links of rectangle r are links_[link_begin_[r] .. link_begin_[r + 1]), in
  // portal order, so that searches visit neighbours in a deterministic order. A portal's two links point at
  // each other (`back`).
  const std::size_t n = active_.rects.size();
  link_begin_.assign(n + 1, 0);
  for (const Portal& p : active_.portals) {
    ++link_begin_[static_cast<std::size_t>(p.rect_a) + 1];
    ++link_begin_[static_cast<std::size_t>(p.rect_b) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) link_begin_[i + 1] += link_begin_[i];
  links_.assign(static_cast<std::size_t>(link_begin_[n]), {});
  std::vector<int> fill(link_begin_.begin(), link_begin_.end() - 1);
  for (int k = 0; k < static_cast<int>(active_.portals.size()); ++k) {
    const Portal& p = active_.portals[static_cast<std::size_t>(k)];
    const int a = fill[static_cast<std::size_t>(p.rect_a)]++;
    const int b = fill[static_cast<std::size_t>(p.rect_b)]++;
    links_[static_cast<std::size_t>(a)] = describe_link(p.rect_a, p.rect_b, k, b);
    links_[static_cast<std::size_t>(b)] = describe_link(p.rect_b, p.rect_a, k, a);
  }
}

NavLink NavMesh::describe_link(int rect, int neighbour, int portal, int back) const {
  // Where the portal lies on `rect`'s perimeter, and whether its ends are corners a path may turn round.
  const Rect& box = active_.rects[static_cast<std::size_t>(rect)].mm;
  const Portal& p = active_.portals[static_cast<std::size_t>(portal)];
  NavLink l;
  l.rect = neighbour;
  l.portal = portal;
  l.back = back;
  l.side = p.from.x == p.to.x ? (p.from.x == box.max.x ? 1 : 3) : (p.from.y == box.min.y ? 0 : 2);
  const double sf = perimeter_position(box, p.from, l.side);
  const double st = perimeter_position(box, p.to, l.side);
  const Vec2 v0 = sf <= st ? p.from : p.to;
  const Vec2 v1 = sf <= st ? p.to : p.from;
  l.s0 = std::min(sf, st);
  l.s1 = std::max(sf, st);
  // Portal ends lie on grid lines (non-negative): adding one half and truncating rounds them, several times
  // faster than std::lround.
  const auto grid = [&](double mm) { return static_cast<int>(mm / config_.cell_mm + 0.5); };
  l.vertex0 = grid(v0.y) * (nx_ + 1) + grid(v0.x);
  l.vertex1 = grid(v1.y) * (nx_ + 1) + grid(v1.x);
  l.reflex0 = reflex_vertex(grid(v0.x), grid(v0.y));
  l.reflex1 = reflex_vertex(grid(v1.x), grid(v1.y));
  return l;
}

bool NavMesh::blocked_by_input(Vec2 c, const std::vector<const Shape*>& solid, const std::vector<const Shape*>& forbidden) const {
  // The same tests as build step 2, for one cell centre, against the shapes that remain near it.
  const double r = inflation_mm_;
  if (c.x < r || c.y < r || c.x > input_.field.width_mm - r || c.y > input_.field.height_mm - r) return true;
  for (const Shape* s : solid) {
    if (signed_distance(*s, c) < r) return true;
  }
  const double half_diagonal = config_.cell_mm * std::sqrt(0.5) + kZoneTolMm;
  for (const Shape* s : forbidden) {
    if (signed_distance(*s, c) < half_diagonal) return true;
  }
  return false;
}

bool NavMesh::obstacle_removed(int which) const {
  return which >= 0 && static_cast<std::size_t>(which) < removed_.size() && removed_[static_cast<std::size_t>(which)];
}

bool NavMesh::remove_obstacle(int which) {
  if (which < 0 || static_cast<std::size_t>(which) >= removed_.size() || removed_[static_cast<std::size_t>(which)]) return false;
  removed_[static_cast<std::size_t>(which)] = 1;
  // 1. Only cells near the removed shape can change: re-test the blocked ones against what remains.
  const Rect gone = bounds(input_.removable[static_cast<std::size_t>(which)]);
  const CellBox region = cells_near(gone, inflation_mm_);
  const double c = config_.cell_mm;
  const Rect area{{region.x0 * c, region.y0 * c}, {region.x1 * c, region.y1 * c}};  // the cells' centres lie inside
  const auto near = [&](const Shape& s, double grow) {
    const Rect b = bounds(s);
    return b.min.x - grow <= area.max.x && b.max.x + grow >= area.min.x && b.min.y - grow <= area.max.y &&
           b.max.y + grow >= area.min.y;
  };
  std::vector<const Shape*> solid;
  std::vector<const Shape*> forbidden;
  for (const Shape& s : input_.obstacles) {
    if (near(s, inflation_mm_)) solid.push_back(&s);
  }
  for (std::size_t i = 0; i < input_.removable.size(); ++i) {
    if (!removed_[i] && near(input_.removable[i], inflation_mm_)) solid.push_back(&input_.removable[i]);
  }
  for (const Shape& s : input_.forbidden) {
    if (near(s, c)) forbidden.push_back(&s);
  }
  for (int y = region.y0; y < region.y1; ++y) {
    for (int x = region.x0; x < region.x1; ++x) {
      std::int32_t& o = static_.owner[index(x, y)];
      if (o == kBlocked && !blocked_by_input(centre(x, y), solid, forbidden)) o = kPending;
    }
  }
  // 2. Merge the freed cells into new rectangles (the old ones keep their cells) and connect them: their
  //    upper sides to any neighbour, their lower sides to old ones (new pairs meet on an upper side).
  const int first_new = static_cast<int>(static_.rects.size());
  merge_cells(static_, region);
  for (int i = first_new; i < static_cast<int>(static_.rects.size()); ++i) add_portals(static_, i, true, first_new);
  // 3. Dynamic obstacles on top, links, revision.
  rebuild_dynamic();
  return true;
}

int NavMesh::add_dynamic_obstacle(Disc disc) {
  assert(disc.radius > 0.0);
  const int id = next_dynamic_id_++;
  dynamic_.push_back({id, disc});
  rebuild_dynamic();
  return id;
}

bool NavMesh::move_dynamic_obstacle(int id, Disc disc) {
  assert(disc.radius > 0.0);
  const auto it = std::find_if(dynamic_.begin(), dynamic_.end(), [&](const DynamicObstacle& d) { return d.id == id; });
  if (it == dynamic_.end()) return false;
  it->disc = disc;
  rebuild_dynamic();
  return true;
}

bool NavMesh::remove_dynamic_obstacle(int id) {
  const auto it = std::find_if(dynamic_.begin(), dynamic_.end(), [&](const DynamicObstacle& d) { return d.id == id; });
  if (it == dynamic_.end()) return false;
  dynamic_.erase(it);
  rebuild_dynamic();
  return true;
}

void NavMesh::rebuild_dynamic() {
  // The active mesh is a function of the static mesh and the set of discs only, whatever the order of
  // changes: removing every disc gives back the static mesh exactly.
  // 1. Start from the static mesh.
  ++revision_;
  active_ = static_;
  if (dynamic_.empty()) {
    rebuild_links();
    return;
  }
  // 2. Block the free cells whose centres lie within disc radius + robot radius + margin; note the
  //    rectangles they cut.
  auto& owner = active_.owner;
  std::vector<char> cut(static_.rects.size(), 0);
  for (const DynamicObstacle& d : dynamic_) {
    const double reach = d.disc.radius + inflation_mm_;
    const CellBox b = cells_near(bounds(Shape{d.disc}), inflation_mm_);
    for (int y = b.y0; y < b.y1; ++y) {
      for (int x = b.x0; x < b.x1; ++x) {
        std::int32_t& o = owner[index(x, y)];
        if (o >= 0 && distance(centre(x, y), d.disc.center) < reach) {
          cut[static_cast<std::size_t>(o)] = 1;
          o = kBlocked;
        }
      }
    }
  }
  // 3. Return the cells left in cut rectangles to the pool; renumber the others, keeping their order and
  //    the portals between them.
  std::vector<std::int32_t> renumber(static_.rects.size(), kPending);
  std::vector<NavRect> kept;
  CellBox pool{nx_, ny_, 0, 0};
  for (std::size_t i = 0; i < static_.rects.size(); ++i) {
    if (cut[i]) {
      pool = united(pool, static_.rects[i].cells);
    } else {
      renumber[i] = static_cast<std::int32_t>(kept.size());
      kept.push_back(static_.rects[i]);
    }
  }
  for (std::int32_t& o : owner) {
    if (o >= 0) o = renumber[static_cast<std::size_t>(o)];
  }
  active_.rects = std::move(kept);
  active_.portals.clear();
  for (Portal p : static_.portals) {
    p.rect_a = renumber[static_cast<std::size_t>(p.rect_a)];
    p.rect_b = renumber[static_cast<std::size_t>(p.rect_b)];
    if (p.rect_a >= 0 && p.rect_b >= 0) active_.portals.push_back(p);
  }
  // 4. Re-merge the pool (build step 3, inside the cut rectangles only) and connect the new rectangles
  //    (build step 4).
  const int first_new = static_cast<int>(active_.rects.size());
  merge_cells(active_, pool);
  for (int i = first_new; i < static_cast<int>(active_.rects.size()); ++i) add_portals(active_, i, true, first_new);
  rebuild_links();
}

}  // namespace eurosim::nav
