#include "core/nav/PathQuery.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace eurosim::nav {
namespace {

constexpr double kOnLineTol = 1e-9;  // in cells, as in NavMesh::locate
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Euclidean distance without std::hypot's overflow care (field coordinates are small). [Units: mm]
double dist(Vec2 a, Vec2 b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

/// Positive when b lies to the left of the ray o→a (counter-clockwise), negative to the right.
double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Cell index, along one axis, of the cell a point at `v` mm enters when it moves by `dv`: on a grid line
/// the direction decides which side.
int cell_toward(double v, double dv, double cell_mm) {
  const double g = v / cell_mm;
  const double n = std::round(g);
  if (std::abs(g - n) < kOnLineTol) return static_cast<int>(n) - (dv < 0.0 ? 1 : 0);
  return static_cast<int>(std::floor(g));
}

/// The point q of the axis-aligned segment from–to that minimises |p − q| + |q − goal|: where the straight
/// line crosses it, after reflecting `goal` across the segment's line when both lie on the same side, clamped
/// to the segment. `clamped` tells whether the clamp moved it (then the path turns round an end).
Vec2 crossing_point(Vec2 from, Vec2 to, Vec2 p, Vec2 goal, bool* clamped = nullptr) {
  const bool vertical = from.x == to.x;  // u runs along the segment, w across it
  const double line = vertical ? from.x : from.y;
  const double pu = vertical ? p.y : p.x;
  const double gu = vertical ? goal.y : goal.x;
  const double pw = (vertical ? p.x : p.y) - line;
  double gw = (vertical ? goal.x : goal.y) - line;
  if ((pw > 0.0) == (gw > 0.0)) gw = -gw;
  const double dw = pw - gw;
  const double u = std::abs(dw) < 1e-12 ? pu : pu + (gu - pu) * (pw / dw);
  const double lo = vertical ? std::min(from.y, to.y) : std::min(from.x, to.x);
  const double hi = vertical ? std::max(from.y, to.y) : std::max(from.x, to.x);
  const double c = std::clamp(u, lo, hi);
  if (clamped) *clamped = c != u;
  return vertical ? Vec2{line, c} : Vec2{c, line};
}

Vec2 crossing_point(const Portal& p, Vec2 from, Vec2 to) { return crossing_point(p.from, p.to, from, to); }

bool inside(const Rect& box, Vec2 p) {
  return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}

constexpr double kParamTol = 1e-9;  // mm along a perimeter

/// Positions along the boundary of a rectangle (see perimeter_position): points at positions, rays.
class Perimeter {
 public:
  explicit Perimeter(const Rect& box) : b_(box), w_(box.max.x - box.min.x), h_(box.max.y - box.min.y) {}

  double length() const { return 2.0 * (w_ + h_); }

  double position(Vec2 q, int side) const { return perimeter_position(b_, q, side); }

  /// The point at position `s` (taken modulo the length) on `side`.
  Vec2 point(double s, int side) const {
    const double ends[4] = {w_, w_ + h_, 2.0 * w_ + h_, length()};
    while (s > ends[side] + kParamTol) s -= length();
    switch (side) {
      case 0: return {b_.min.x + s, b_.min.y};
      case 1: return {b_.max.x, b_.min.y + (s - w_)};
      case 2: return {b_.max.x - (s - w_ - h_), b_.max.y};
      default: return {b_.min.x, b_.max.y - (s - 2.0 * w_ - h_)};
    }
  }

  /// True when the ray from boundary point p in direction d runs along a side, counter-clockwise (`ccw`) or
  /// clockwise: the boundary it covers is then in plain sight of the ray's origin.
  bool runs_along(Vec2 p, Vec2 d, bool ccw) const {
    // Counter-clockwise runs +x along the bottom, +y up the right, −x along the top, −y down the left.
    const double sense = ccw ? 1.0 : -1.0;
    if (d.y == 0.0 && (p.y == b_.min.y || p.y == b_.max.y)) {
      const double along = (p.y == b_.min.y ? sense : -sense) * d.x;
      return along > 0.0 && (d.x > 0.0 ? p.x < b_.max.x : p.x > b_.min.x);
    }
    if (d.x == 0.0 && (p.x == b_.min.x || p.x == b_.max.x)) {
      const double along = (p.x == b_.max.x ? sense : -sense) * d.y;
      return along > 0.0 && (d.y > 0.0 ? p.y < b_.max.y : p.y > b_.min.y);
    }
    return false;
  }

  /// Position where the ray from boundary point p in direction d leaves the rectangle.
  double exit(Vec2 p, Vec2 d) const {
    const double tx = d.x > 0.0 ? (b_.max.x - p.x) / d.x : d.x < 0.0 ? (b_.min.x - p.x) / d.x : kInf;
    const double ty = d.y > 0.0 ? (b_.max.y - p.y) / d.y : d.y < 0.0 ? (b_.min.y - p.y) / d.y : kInf;
    const double t = std::max(0.0, std::min(tx, ty));
    const Vec2 e{std::clamp(p.x + t * d.x, b_.min.x, b_.max.x), std::clamp(p.y + t * d.y, b_.min.y, b_.max.y)};
    return position(e, tx <= ty ? (d.x > 0.0 ? 1 : 3) : (d.y > 0.0 ? 2 : 0));
  }

 private:
  Rect b_;
  double w_;
  double h_;
};

/// (left, right) ends of portal `p` for a traveller leaving rectangle `box` through it.
std::pair<Vec2, Vec2> gate(const Portal& p, const Rect& box) {
  if (p.from.x == p.to.x) {
    return p.from.x == box.max.x ? std::pair{p.to, p.from} : std::pair{p.from, p.to};  // +x: left is +y
  }
  return p.from.y == box.max.y ? std::pair{p.from, p.to} : std::pair{p.to, p.from};    // +y: left is −x
}

void append(std::vector<Vec2>& path, Vec2 p) {
  if (path.empty() || !(path.back() == p)) path.push_back(p);
}

}  // namespace

const char* to_string(PathStatus s) {
  switch (s) {
    case PathStatus::Found: return "found";
    case PathStatus::NoPath: return "no_path";
    case PathStatus::StartBlocked: return "start_blocked";
    case PathStatus::GoalBlocked: return "goal_blocked";
  }
  return "?";
}

bool segment_free(const NavMesh& mesh, Vec2 a, Vec2 b) {
  // Walks from rectangle to rectangle: clip the segment to the current one (slab test), then step into the
  // cell beyond the exit point (the diagonal cell when it leaves through a corner).
  const double c = mesh.config().cell_mm;
  const Vec2 d{b.x - a.x, b.y - a.y};
  const auto& rects = mesh.rects();
  int r = mesh.rect_of_cell(cell_toward(a.x, d.x, c), cell_toward(a.y, d.y, c));
  for (std::size_t step = 0; r >= 0 && step <= rects.size(); ++step) {
    const NavRect& box = rects[static_cast<std::size_t>(r)];
    const double tx = d.x > 0.0 ? (box.mm.max.x - a.x) / d.x : d.x < 0.0 ? (box.mm.min.x - a.x) / d.x : kInf;
    const double ty = d.y > 0.0 ? (box.mm.max.y - a.y) / d.y : d.y < 0.0 ? (box.mm.min.y - a.y) / d.y : kInf;
    const double t = std::min(tx, ty);
    if (t >= 1.0) return true;
    const int col = tx <= ty ? (d.x > 0.0 ? box.cells.x1 : box.cells.x0 - 1) : cell_toward(a.x + t * d.x, d.x, c);
    const int row = ty <= tx ? (d.y > 0.0 ? box.cells.y1 : box.cells.y0 - 1) : cell_toward(a.y + t * d.y, d.y, c);
    r = mesh.rect_of_cell(col, row);
  }
  return false;
}

PathQuery::PathQuery(const NavMesh& mesh, PathQueryConfig config) : mesh_(mesh), config_(config) {}

PathResult PathQuery::find_path(Vec2 start, Vec2 goal) {
  PathResult out;
  find_path(start, goal, out);
  return out;
}

void PathQuery::find_path(Vec2 start, Vec2 goal, PathResult& out) {
  out.waypoints.clear();
  out.length_mm = 0.0;
  out.expanded = 0;
  // 1. Locate both ends in rectangles, snapping blocked ones when allowed.
  Vec2 s;
  Vec2 g;
  const int start_rect = endpoint_rect(start, s, out.start_snapped);
  const int goal_rect = endpoint_rect(goal, g, out.goal_snapped);
  if (start_rect < 0 || goal_rect < 0) {
    out.status = start_rect < 0 ? PathStatus::StartBlocked : PathStatus::GoalBlocked;
    return;
  }
  // 2. Search. Exact: the shortest path directly. Corridor: A* over the rectangles, string pulling through
  //    the corridor of portals, line-of-sight smoothing.
  pulled_.clear();
  if (config_.method == PathMethod::Exact) {
    if (!search_exact(s, g, pulled_, out.expanded)) {
      out.status = PathStatus::NoPath;
      return;
    }
  } else if (start_rect == goal_rect) {
    append(pulled_, s);
    append(pulled_, g);
  } else {
    if (!search(start_rect, goal_rect, s, g, out.expanded)) {
      out.status = PathStatus::NoPath;
      return;
    }
    pull_string(goal_rect, s, g, pulled_);
    if (config_.smooth) smooth(pulled_);
  }
  // 3. The result: the requested start first, even when it was snapped.
  if (out.start_snapped) out.waypoints.push_back(start);
  out.waypoints.insert(out.waypoints.end(), pulled_.begin(), pulled_.end());
  if (out.waypoints.size() == 1) out.waypoints.push_back(out.waypoints.front());
  for (std::size_t i = 1; i < out.waypoints.size(); ++i) out.length_mm += dist(out.waypoints[i - 1], out.waypoints[i]);
  out.status = PathStatus::Found;
}

int PathQuery::endpoint_rect(Vec2 p, Vec2& snapped, bool& was_snapped) const {
  snapped = p;
  was_snapped = false;
  const int r = mesh_.locate(p);
  if (r >= 0 || config_.snap_radius_mm <= 0.0) return r;
  // The nearest point of any free cell within the snap radius: the nearest point of the nearest rectangle
  // (a rectangle's closed area is the union of its cells' closed squares; the first rectangle wins ties).
  const double reach = config_.snap_radius_mm;
  double best = kInf;
  for (const NavRect& rect : mesh_.rects()) {
    const Rect& b = rect.mm;
    if (b.min.x > p.x + reach || b.max.x < p.x - reach || b.min.y > p.y + reach || b.max.y < p.y - reach) continue;
    const Vec2 q{std::clamp(p.x, b.min.x, b.max.x), std::clamp(p.y, b.min.y, b.max.y)};
    const double d = dist(p, q);
    if (d < best) {
      best = d;
      snapped = q;
    }
  }
  if (best > reach) return -1;
  was_snapped = true;
  return mesh_.locate(snapped);
}

PathQuery::Node& PathQuery::visit(int rect) {
  Node& n = nodes_[static_cast<std::size_t>(rect)];
  if (n.stamp != stamp_) {
    n.stamp = stamp_;
    n.closed = false;
    n.g = kInf;
  }
  return n;
}

bool PathQuery::search(int start_rect, int goal_rect, Vec2 start, Vec2 goal, int& expanded) {
  // Each rectangle is entered at one point of its entry portal, the point that is best locally (see
  // crossing_point); g is the length of the polyline through those points, h the straight distance left.
  nodes_.resize(mesh_.rects().size());
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    for (Node& n : nodes_) n.stamp = 0;
    stamp_ = 1;
  }
  open_.clear();
  const auto push = [&](double f, int rect) {
    open_.emplace_back(f, rect);
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  };
  Node& first = visit(start_rect);
  first = {0.0, start, -1, -1, stamp_, false};
  push(dist(start, goal), start_rect);
  const auto& portals = mesh_.portals();
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const int u = open_.back().second;
    open_.pop_back();
    Node& nu = nodes_[static_cast<std::size_t>(u)];
    if (nu.closed) continue;
    nu.closed = true;
    ++expanded;
    if (u == goal_rect) return true;
    for (const NavLink& link : mesh_.links(u)) {
      Node& nv = visit(link.rect);
      if (nv.closed) continue;
      const Vec2 q = crossing_point(portals[static_cast<std::size_t>(link.portal)], nu.pos, goal);
      const double g = nu.g + dist(nu.pos, q);
      if (g >= nv.g) continue;
      nv.g = g;
      nv.pos = q;
      nv.parent = u;
      nv.portal = link.portal;
      push(g + dist(q, goal), link.rect);
    }
  }
  return false;
}

void PathQuery::pull_string(int goal_rect, Vec2 start, Vec2 goal, std::vector<Vec2>& out) {
  // The corridor's portals as (left, right) gates, start and goal as gates of zero width.
  const auto& rects = mesh_.rects();
  const auto& portals = mesh_.portals();
  gates_.clear();
  gates_.emplace_back(goal, goal);
  for (int r = goal_rect; nodes_[static_cast<std::size_t>(r)].parent >= 0; r = nodes_[static_cast<std::size_t>(r)].parent) {
    const Node& n = nodes_[static_cast<std::size_t>(r)];
    gates_.push_back(gate(portals[static_cast<std::size_t>(n.portal)], rects[static_cast<std::size_t>(n.parent)].mm));
  }
  gates_.emplace_back(start, start);
  std::reverse(gates_.begin(), gates_.end());
  // The funnel ("simple stupid funnel algorithm"): narrow the wedge from the apex gate by gate; when one side
  // crosses the other, the crossed side's end is a corner of the path and the new apex.
  append(out, start);
  Vec2 apex = start;
  Vec2 left = start;
  Vec2 right = start;
  int left_i = 0;
  int right_i = 0;
  const int n = static_cast<int>(gates_.size());
  for (int i = 1; i < n; ++i) {
    const auto [l, r] = gates_[static_cast<std::size_t>(i)];
    if (cross(apex, right, r) >= 0.0) {
      if (apex == right || cross(apex, left, r) < 0.0) {
        right = r;
        right_i = i;
      } else {
        append(out, left);
        apex = right = left;
        i = right_i = left_i;
        continue;
      }
    }
    if (cross(apex, left, l) <= 0.0) {
      if (apex == left || cross(apex, right, l) > 0.0) {
        left = l;
        left_i = i;
      } else {
        append(out, right);
        apex = left = right;
        i = left_i = right_i;
        continue;
      }
    }
  }
  append(out, goal);
}

void PathQuery::smooth(std::vector<Vec2>& path) {
  // From each kept waypoint, jump to the farthest later one in line of sight.
  if (path.size() < 3) return;
  std::size_t i = 0;
  const std::size_t last = path.size() - 1;
  std::vector<Vec2>& kept = scratch_;
  kept.clear();
  kept.push_back(path[0]);
  while (i < last) {
    std::size_t j = last;
    while (j > i + 1 && !segment_free(mesh_, path[i], path[j])) --j;
    kept.push_back(path[j]);
    i = j;
  }
  path.swap(kept);
}

// ---- Exact method --------------------------------------------------------------------------------------------

void PathQuery::push_interval(const IntervalNode& n, Vec2 goal) {
  // Prune: rectangles that lead nowhere else (and hold no goal); roots reached before by a shorter path.
  if (mesh_.links(n.rect).last - mesh_.links(n.rect).first <= 1 &&
      !inside(mesh_.rects()[static_cast<std::size_t>(n.rect)].mm, goal)) {
    return;
  }
  if (n.root_vertex >= 0) {
    const auto v = static_cast<std::size_t>(n.root_vertex);
    if (root_stamp_[v] == stamp_ && n.g > root_g_[v] + kParamTol) return;
    if (root_stamp_[v] != stamp_ || n.g < root_g_[v]) root_g_[v] = n.g;
    root_stamp_[v] = stamp_;
  }
  pool_.push_back(n);
  const int index = static_cast<int>(pool_.size()) - 1;
  const Vec2 q = crossing_point(n.a, n.b, n.root, goal);
  const double f = n.g + dist(n.root, q) + dist(q, goal);
  // Into a rectangle with a single other exit (a sliver along a staircase, a corridor) at the f being
  // expanded: it would come out of the open list next anyway, so expand it at once and skip the heap.
  if (f <= current_f_ + kParamTol && mesh_.links(n.rect).last - mesh_.links(n.rect).first == 2 &&
      !inside(mesh_.rects()[static_cast<std::size_t>(n.rect)].mm, goal)) {
    immediate_.push_back(index);
    return;
  }
  open_.emplace_back(f, index);
  std::push_heap(open_.begin(), open_.end(), std::greater<>());
}

void PathQuery::expand(int index, Vec2 goal) {
  const IntervalNode n = pool_[static_cast<std::size_t>(index)];  // a copy: pushing may move the pool
  const Rect& box = mesh_.rects()[static_cast<std::size_t>(n.rect)].mm;
  // 1. The goal in this rectangle: a final node, straight from the root or round the interval's nearer end.
  if (inside(box, goal)) {
    bool turns = false;
    const Vec2 q = crossing_point(n.a, n.b, n.root, goal, &turns);
    IntervalNode last = n;
    last.rect = -1;
    last.parent = index;
    last.root_vertex = -1;  // the goal node is never pruned
    if (turns) {
      last.root = q;
      last.g = n.g + dist(n.root, q);
    }
    pool_.push_back(last);
    open_.emplace_back(last.g + dist(last.root, goal), static_cast<int>(pool_.size()) - 1);
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  }
  // 2. Where the rays from the root through the interval's ends (a before b counter-clockwise) leave the
  //    rectangle. Positions are unwrapped to [sb, sa + length]: the boundary beyond the interval.
  const Perimeter per(box);
  const double len = per.length();
  const NavLink& entry = mesh_.link(n.link);
  Vec2 pa = n.a;
  Vec2 pb = n.b;
  double sa = per.position(pa, entry.side);
  double sb = per.position(pb, entry.side);
  if (sa > sb) {
    std::swap(sa, sb);
    std::swap(pa, pb);
  }
  const double top = sa + len;
  const auto unwrap = [&](double s) { return s < sb - kParamTol ? s + len : s; };
  const Vec2 r = n.root;
  // A ray running along a side (counter-clockwise from b, clockwise from a) sees the boundary it grazes.
  const Vec2 db{pb.x - r.x, pb.y - r.y};
  const Vec2 da{pa.x - r.x, pa.y - r.y};
  const double sb_exit = pb == r || per.runs_along(pb, db, true) ? sb : std::clamp(unwrap(per.exit(pb, db)), sb, top);
  const double sa_exit = pa == r || per.runs_along(pa, da, false) ? top : std::clamp(unwrap(per.exit(pa, da)), sb_exit, top);
  // Behind an end the root cannot see; the path may turn there if the end is a reflex corner (and the end
  // of the portal: inside a portal, other nodes see that region).
  const bool turn_a = !(pa == r) && std::abs(sa - entry.s0) < kParamTol && entry.reflex0;
  const bool turn_b = !(pb == r) && std::abs(sb - entry.s1) < kParamTol && entry.reflex1;
  const double ga = turn_a ? n.g + dist(r, pa) : 0.0;
  const double gb = turn_b ? n.g + dist(r, pb) : 0.0;
  // 3. Successors on every other portal: the part seen from the root, the parts seen round either end.
  const int last_link = mesh_.link_offset(n.rect + 1);
  for (int k = mesh_.link_offset(n.rect); k < last_link; ++k) {
    if (k == n.link) continue;
    const NavLink& li = mesh_.link(k);
    const double shift = li.s0 < sb - kParamTol ? len : 0.0;
    const double s0 = li.s0 + shift;
    const double s1 = li.s1 + shift;
    const auto emit = [&](Vec2 root, int root_vertex, double g, double lo, double hi) {
      if (hi - lo <= kParamTol) return;
      push_interval({root, per.point(lo, li.side), per.point(hi, li.side), li.rect, li.back, g, root_vertex, index}, goal);
    };
    emit(r, n.root_vertex, n.g, std::max(s0, sb_exit), std::min(s1, sa_exit));
    if (turn_b) emit(pb, entry.vertex1, gb, std::max(s0, sb), std::min(s1, sb_exit));
    if (turn_a) emit(pa, entry.vertex0, ga, std::max(s0, sa_exit), std::min(s1, top));
  }
}

bool PathQuery::search_exact(Vec2 start, Vec2 goal, std::vector<Vec2>& out, int& expanded) {
  // Polyanya on rectangles: a node is a root (the start or a corner the path turns round) and an interval
  // of a portal it sees; f = g(root) + the shortest way from the root through the interval to the goal.
  if (++stamp_ == 0) {
    std::fill(root_stamp_.begin(), root_stamp_.end(), 0);
    stamp_ = 1;
  }
  root_g_.resize(static_cast<std::size_t>((mesh_.width_cells() + 1) * (mesh_.height_cells() + 1)));
  root_stamp_.resize(root_g_.size(), 0);
  pool_.clear();
  open_.clear();
  immediate_.clear();
  current_f_ = -kInf;
  // 1. The rectangles holding the start (several when it lies on an edge): the goal may be in sight at once;
  //    otherwise every portal of theirs starts a node.
  const double c = mesh_.config().cell_mm;
  int rects[4];
  int count = 0;
  for (double dy : {-1e-6, 1e-6}) {
    for (double dx : {-1e-6, 1e-6}) {
      const int r = mesh_.rect_of_cell(static_cast<int>(std::floor((start.x + dx) / c)), static_cast<int>(std::floor((start.y + dy) / c)));
      if (r >= 0 && std::find(rects, rects + count, r) == rects + count) rects[count++] = r;
    }
  }
  const auto& all_rects = mesh_.rects();
  for (int k = 0; k < count; ++k) {
    if (!inside(all_rects[static_cast<std::size_t>(rects[k])].mm, start)) continue;
    if (inside(all_rects[static_cast<std::size_t>(rects[k])].mm, goal)) {
      append(out, start);
      append(out, goal);
      return true;
    }
  }
  for (int i = 0; i < count; ++i) {
    if (!inside(all_rects[static_cast<std::size_t>(rects[i])].mm, start)) continue;
    for (const NavLink& link : mesh_.links(rects[i])) {
      const Portal& p = mesh_.portals()[static_cast<std::size_t>(link.portal)];
      const bool on_line = p.from.x == p.to.x ? start.x == p.from.x && start.y > p.from.y && start.y < p.to.y
                                              : start.y == p.from.y && start.x > p.from.x && start.x < p.to.x;
      if (on_line) continue;  // the start lies inside this portal: the rectangle beyond holds it too
      push_interval({start, p.from, p.to, link.rect, link.back, 0.0, -1, -1}, goal);
    }
  }
  // 2. Best first until the goal node comes out.
  for (;;) {
    while (!immediate_.empty()) {
      const int k = immediate_.back();
      immediate_.pop_back();
      ++expanded;
      expand(k, goal);
    }
    if (open_.empty()) break;
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const int k = open_.back().second;
    current_f_ = open_.back().first;
    open_.pop_back();
    const IntervalNode& n = pool_[static_cast<std::size_t>(k)];
    if (n.root_vertex >= 0 && n.g > root_g_[static_cast<std::size_t>(n.root_vertex)] + kParamTol) continue;
    ++expanded;
    if (n.rect < 0) {
      // 3. The path: the roots along the parent chain, then the goal.
      out.push_back(goal);
      for (int i = k; i >= 0; i = pool_[static_cast<std::size_t>(i)].parent) append(out, pool_[static_cast<std::size_t>(i)].root);
      append(out, start);
      std::reverse(out.begin(), out.end());
      return true;
    }
    expand(k, goal);
  }
  return false;
}

}  // namespace eurosim::nav
