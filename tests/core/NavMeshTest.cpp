// NavMesh and PathQuery (thesis section 4.5) on maps/eurobot2015.json (yellow, radius 150 mm, margin 20 mm,
// cell 10 mm) and on 200 seeded random obstacle maps: footprint clearance of every path, reachability equal
// to the raster's, lengths against a visibility-graph shortest path, statuses, dynamic obstacles, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iostream>
#include <limits>
#include <optional>
#include <queue>
#include <sstream>

#include "tests/core/TestUtil.h"
#include "core/common/Random.h"
#include "core/nav/NavMesh.h"
#include "core/nav/PathQuery.h"

namespace {

using namespace eurosim;
using namespace eurosim::nav;

constexpr double kRadius = 150.0;
constexpr double kMargin = 20.0;
constexpr double kCell = 10.0;
constexpr double kInflation = kRadius + kMargin;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

NavMeshConfig test_config() { return {kCell, kRadius, kMargin}; }

Map eurobot_map() { return test::load_valid(test::maps_dir() + "/eurobot2015.json"); }

NavInput eurobot_input(bool block_elements) {
  const Map map = eurobot_map();
  return nav_input_from_map(map, Team::Yellow, block_elements ? table_elements_except(map) : std::vector<ElementId>{});
}

std::string at(Vec2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

/// Everything the footprint must keep clear of: the fixed obstacles and the removable ones still there.
std::vector<Shape> solid(const NavInput& in) {
  std::vector<Shape> all = in.obstacles;
  all.insert(all.end(), in.removable.begin(), in.removable.end());
  return all;
}

bool near_box(const Shape& s, Vec2 p, double reach) {
  const Rect b = bounds(s);
  return p.x >= b.min.x - reach && p.x <= b.max.x + reach && p.y >= b.min.y - reach && p.y <= b.max.y + reach;
}

// ---- Random obstacle maps --------------------------------------------------------------------------------

/// A convex polygon, counter-clockwise, around `c`.
Polygon random_convex(Rng& rng, Vec2 c) {
  const int k = 3 + static_cast<int>(rng.below(5));
  const double radius = 60.0 + 240.0 * rng.uniform();
  std::vector<double> angles;
  for (int i = 0; i < k; ++i) angles.push_back(2.0 * kPi * rng.uniform());
  std::sort(angles.begin(), angles.end());
  Polygon p;
  for (double a : angles) p.points.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
  return p;
}

NavInput random_input(std::uint64_t seed) {
  Rng rng(seed);
  NavInput in;
  in.field = {3000.0, 2000.0};
  const int n = 3 + static_cast<int>(rng.below(8));
  for (int i = 0; i < n; ++i) {
    const Vec2 c{3000.0 * rng.uniform(), 2000.0 * rng.uniform()};
    switch (rng.below(3)) {
      case 0: {
        const double hx = 25.0 + 225.0 * rng.uniform();
        const double hy = 25.0 + 225.0 * rng.uniform();
        in.obstacles.push_back(Rect{{c.x - hx, c.y - hy}, {c.x + hx, c.y + hy}});
        break;
      }
      case 1: in.obstacles.push_back(Disc{c, 20.0 + 180.0 * rng.uniform()}); break;
      default: in.obstacles.push_back(random_convex(rng, c)); break;
    }
  }
  return in;
}

// ---- The raster, recomputed independently, and its 8-connected components (no corner cutting) -----------

struct Raster {
  int nx = 0;
  int ny = 0;
  std::vector<char> free;
  std::vector<int> component;  // -1 on blocked cells

  bool is_free(int x, int y) const { return x >= 0 && y >= 0 && x < nx && y < ny && free[static_cast<std::size_t>(y * nx + x)]; }
  int component_of(Vec2 p) const {
    const int x = static_cast<int>(std::floor(p.x / kCell));
    const int y = static_cast<int>(std::floor(p.y / kCell));
    return is_free(x, y) ? component[static_cast<std::size_t>(y * nx + x)] : -1;
  }
};

bool cell_blocked(const NavInput& in, Vec2 c) {
  if (c.x < kInflation || c.y < kInflation || c.x > in.field.width_mm - kInflation ||
      c.y > in.field.height_mm - kInflation) {
    return true;
  }
  for (const Shape& s : solid(in)) {
    if (near_box(s, c, kInflation) && signed_distance(s, c) < kInflation) return true;
  }
  const double half_diagonal = kCell * std::sqrt(0.5) + 1e-6;
  for (const Shape& s : in.forbidden) {
    if (near_box(s, c, half_diagonal) && signed_distance(s, c) < half_diagonal) return true;
  }
  return false;
}

void label_components(Raster& r) {
  r.component.assign(r.free.size(), -1);
  int label = 0;
  std::deque<std::pair<int, int>> queue;
  for (int y0 = 0; y0 < r.ny; ++y0) {
    for (int x0 = 0; x0 < r.nx; ++x0) {
      if (!r.is_free(x0, y0) || r.component[static_cast<std::size_t>(y0 * r.nx + x0)] >= 0) continue;
      r.component[static_cast<std::size_t>(y0 * r.nx + x0)] = label;
      queue.emplace_back(x0, y0);
      while (!queue.empty()) {
        const auto [x, y] = queue.front();
        queue.pop_front();
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            // A diagonal step needs both orthogonal cells free: squeezing through one corner point is no way.
            const bool ok = r.is_free(x + dx, y + dy) && r.is_free(x + dx, y) && r.is_free(x, y + dy);
            int& c = r.component[static_cast<std::size_t>((y + dy) * r.nx + x + dx)];
            if (ok && c < 0) {
              c = label;
              queue.emplace_back(x + dx, y + dy);
            }
          }
        }
      }
      ++label;
    }
  }
}

Raster rasterise(const NavInput& in) {
  Raster r;
  r.nx = static_cast<int>(std::ceil(in.field.width_mm / kCell));
  r.ny = static_cast<int>(std::ceil(in.field.height_mm / kCell));
  r.free.assign(static_cast<std::size_t>(r.nx * r.ny), 0);
  for (int y = 0; y < r.ny; ++y) {
    for (int x = 0; x < r.nx; ++x) {
      r.free[static_cast<std::size_t>(y * r.nx + x)] = !cell_blocked(in, {(x + 0.5) * kCell, (y + 0.5) * kCell});
    }
  }
  label_components(r);
  return r;
}

// ---- Reference: shortest any-angle path by a visibility graph over the inflated obstacles ----------------

struct ConvexPoly {
  std::vector<Vec2> pts;  // counter-clockwise
  Rect box;
};

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

ConvexPoly finish(std::vector<Vec2> pts) {
  ConvexPoly p{std::move(pts), {}};
  p.box = bounds(Polygon{p.pts});
  return p;
}

constexpr int kArcSegments = 32;  // per full turn; polygons circumscribe the arcs, so they hold the true shape

/// The convex polygon (counter-clockwise) grown by `by`: its Minkowski sum with a disc, arcs circumscribed.
ConvexPoly grow_convex(std::vector<Vec2> pts, double by) {
  double area2 = 0.0;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) area2 += pts[j].x * pts[i].y - pts[i].x * pts[j].y;
  if (area2 < 0.0) std::reverse(pts.begin(), pts.end());
  const std::size_t n = pts.size();
  const auto normal_angle = [&](std::size_t i) {  // outward normal of edge i → i+1
    const Vec2 a = pts[i];
    const Vec2 b = pts[(i + 1) % n];
    return std::atan2(-(b.x - a.x), b.y - a.y);
  };
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a0 = normal_angle((i + n - 1) % n);
    double a1 = normal_angle(i);
    while (a1 < a0) a1 += 2.0 * kPi;
    const int m = std::max(1, static_cast<int>(std::ceil((a1 - a0) / (2.0 * kPi / kArcSegments) - 1e-9)));
    const double step = (a1 - a0) / m;
    const double reach = by / std::cos(step / 2.0);
    for (int j = 0; j < m; ++j) {
      const double a = a0 + (j + 0.5) * step;
      out.push_back({pts[i].x + reach * std::cos(a), pts[i].y + reach * std::sin(a)});
    }
  }
  return finish(std::move(out));
}

ConvexPoly grow_shape(const Shape& s, double by) {
  if (const auto* d = std::get_if<Disc>(&s)) {
    std::vector<Vec2> out;
    const double reach = (d->radius + by) / std::cos(kPi / kArcSegments);
    for (int j = 0; j < kArcSegments; ++j) {
      const double a = 2.0 * kPi * (j + 0.5) / kArcSegments;
      out.push_back({d->center.x + reach * std::cos(a), d->center.y + reach * std::sin(a)});
    }
    return finish(std::move(out));
  }
  return grow_convex(outline(s).points, by);
}

class VisibilityGraph {
 public:
  VisibilityGraph(std::vector<ConvexPoly> polys, Rect box) : polys_(std::move(polys)), box_(box) {
    for (int p = 0; p < static_cast<int>(polys_.size()); ++p) {
      for (int k = 0; k < static_cast<int>(polys_[static_cast<std::size_t>(p)].pts.size()); ++k) {
        const Vec2 v = polys_[static_cast<std::size_t>(p)].pts[static_cast<std::size_t>(k)];
        if (free_point(v)) nodes_.push_back({v, p, k});
      }
    }
    adj_.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
        if (tangent(i, nodes_[j].p) && tangent(j, nodes_[i].p) && clear(nodes_[i].p, nodes_[j].p)) {
          const double d = distance(nodes_[i].p, nodes_[j].p);
          adj_[i].push_back({static_cast<int>(j), d});
          adj_[j].push_back({static_cast<int>(i), d});
        }
      }
    }
  }

  /// In the box and outside the interior of every polygon.
  bool free_point(Vec2 p) const {
    if (p.x < box_.min.x - 1e-9 || p.y < box_.min.y - 1e-9 || p.x > box_.max.x + 1e-9 || p.y > box_.max.y + 1e-9) return false;
    for (const ConvexPoly& poly : polys_) {
      if (strictly_inside(poly, p)) return false;
    }
    return true;
  }

  /// Length of the shortest path from s to g among the polygons, or nothing. [Limit: both free points]
  std::optional<double> shortest(Vec2 s, Vec2 g) const {
    if (clear(s, g)) return distance(s, g);
    const std::size_t n = nodes_.size();
    std::vector<double> dist(n, kInf);
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> open;
    for (std::size_t i = 0; i < n; ++i) {
      if (tangent(i, s) && clear(s, nodes_[i].p)) {
        dist[i] = distance(s, nodes_[i].p);
        open.push({dist[i], static_cast<int>(i)});
      }
    }
    double best = kInf;
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > dist[static_cast<std::size_t>(u)] || d >= best) continue;
      const Node& nu = nodes_[static_cast<std::size_t>(u)];
      if (tangent(static_cast<std::size_t>(u), g) && clear(nu.p, g)) best = std::min(best, d + distance(nu.p, g));
      for (const auto& [v, w] : adj_[static_cast<std::size_t>(u)]) {
        if (d + w < dist[static_cast<std::size_t>(v)]) {
          dist[static_cast<std::size_t>(v)] = d + w;
          open.push({d + w, v});
        }
      }
    }
    if (best == kInf) return std::nullopt;
    return best;
  }

 private:
  struct Node {
    Vec2 p;
    int poly = 0;
    int k = 0;
  };

  static bool strictly_inside(const ConvexPoly& poly, Vec2 p) {
    if (p.x <= poly.box.min.x || p.y <= poly.box.min.y || p.x >= poly.box.max.x || p.y >= poly.box.max.y) return false;
    const std::size_t n = poly.pts.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (cross(poly.pts[i], poly.pts[(i + 1) % n], p) <= 1e-7) return false;
    }
    return true;
  }

  /// The segment a–b passes through no polygon's interior (clipped against each polygon's half-planes).
  bool clear(Vec2 a, Vec2 b) const {
    const Rect sb{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    for (const ConvexPoly& poly : polys_) {
      if (sb.max.x <= poly.box.min.x || sb.min.x >= poly.box.max.x || sb.max.y <= poly.box.min.y ||
          sb.min.y >= poly.box.max.y) {
        continue;
      }
      if (crosses_interior(poly, a, b)) return false;
    }
    return true;
  }

  static bool crosses_interior(const ConvexPoly& poly, Vec2 a, Vec2 b) {
    double t0 = 0.0;
    double t1 = 1.0;
    const std::size_t n = poly.pts.size();
    for (std::size_t i = 0; i < n && t0 < t1; ++i) {
      const Vec2 p = poly.pts[i];
      const Vec2 q = poly.pts[(i + 1) % n];
      // Inside: left of the edge by more than a hair. f(t) = f0 + t·df must exceed eps.
      const double len = distance(p, q);
      const double f0 = cross(p, q, a) / len - 1e-6;
      const double df = (cross(p, q, b) - cross(p, q, a)) / len;
      if (std::abs(df) < 1e-15) {
        if (f0 <= 0.0) return false;
        continue;
      }
      const double t = -f0 / df;
      if (df > 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
    return t1 - t0 > 1e-9;
  }

  /// The line from node i towards `other` does not enter node i's own polygon.
  bool tangent(std::size_t i, Vec2 other) const {
    const Node& nd = nodes_[i];
    const auto& pts = polys_[static_cast<std::size_t>(nd.poly)].pts;
    const std::size_t n = pts.size();
    const double s1 = cross(nd.p, other, pts[(static_cast<std::size_t>(nd.k) + n - 1) % n]);
    const double s2 = cross(nd.p, other, pts[(static_cast<std::size_t>(nd.k) + 1) % n]);
    return s1 * s2 >= -1e-9;
  }

  std::vector<ConvexPoly> polys_;
  Rect box_;
  std::vector<Node> nodes_;
  std::vector<std::vector<std::pair<int, double>>> adj_;
};

VisibilityGraph reference_for(const NavInput& in) {
  std::vector<ConvexPoly> polys;
  for (const Shape& s : solid(in)) polys.push_back(grow_shape(s, kInflation));
  for (const Shape& s : in.forbidden) polys.push_back(grow_shape(s, kCell * std::sqrt(0.5)));
  const Rect box{{kInflation, kInflation}, {in.field.width_mm - kInflation, in.field.height_mm - kInflation}};
  return VisibilityGraph(std::move(polys), box);
}

// ---- Checks ------------------------------------------------------------------------------------------------

/// Empty when the robot's footprint, sampled every 2 mm along the path, keeps clear of the border, the
/// obstacles and `discs` (footprint radius added), and its centre stays out of forbidden areas.
std::string clearance_problem(const NavInput& in, const std::vector<Vec2>& path, const std::vector<Disc>& discs = {}) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1];
    const Vec2 b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / 2.0)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (p.x < kRadius || p.y < kRadius || p.x > in.field.width_mm - kRadius || p.y > in.field.height_mm - kRadius) {
        return "footprint crosses the border at " + at(p);
      }
      for (const Shape& s : solid(in)) {
        if (near_box(s, p, kRadius) && signed_distance(s, p) < kRadius) return "footprint hits an obstacle at " + at(p);
      }
      for (const Shape& s : in.forbidden) {
        if (contains(s, p)) return "centre enters a forbidden zone at " + at(p);
      }
      for (const Disc& d : discs) {
        if (distance(p, d.center) < d.radius + kRadius) return "footprint hits a dynamic obstacle at " + at(p);
      }
    }
  }
  return "";
}

/// A point in a free raster cell that is also free for the reference, when one is given.
Vec2 random_free_point(Rng& rng, const NavInput& in, const Raster& raster, const VisibilityGraph* ref) {
  for (;;) {
    const Vec2 p{in.field.width_mm * rng.uniform(), in.field.height_mm * rng.uniform()};
    if (raster.component_of(p) >= 0 && (!ref || ref->free_point(p))) return p;
  }
}

struct Tally {
  int queries = 0;
  int found = 0;
  int reference_found = 0;
  int within_5_percent = 0;   // of the queries the reference solves
  int mismatched_reachability = 0;
  double worst_ratio = 0.0;
  std::string report(const std::string& what) const {
    std::ostringstream s;
    s << what << ": " << queries << " queries, " << found << " paths found, reference solves " << reference_found
      << ", within 5% of the shortest: " << within_5_percent << " (" << 100.0 * within_5_percent / std::max(1, reference_found)
      << "%), worst ratio " << worst_ratio << ", raster and reference disagree on reachability " << mismatched_reachability;
    return s.str();
  }
};

/// Runs `n` random queries on one map and checks clearance (a) and reachability (b); tallies (c).
PathQueryConfig method(PathMethod m) {
  PathQueryConfig c;
  c.method = m;
  return c;
}

/// Runs `n` random queries on one map with both methods and checks clearance (a) and reachability (b);
/// tallies lengths against the reference (c).
void check_queries(const NavInput& in, int n, std::uint64_t seed, Tally& exact, Tally& corridor) {
  const NavMesh mesh(in, test_config());
  const Raster raster = rasterise(in);
  const VisibilityGraph ref = reference_for(in);
  PathQuery exact_query(mesh, method(PathMethod::Exact));
  PathQuery corridor_query(mesh, method(PathMethod::Corridor));
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const Vec2 s = random_free_point(rng, in, raster, &ref);
    const Vec2 g = random_free_point(rng, in, raster, &ref);
    const std::optional<double> best = ref.shortest(s, g);
    for (PathQuery* query : {&exact_query, &corridor_query}) {
    Tally& tally = query == &exact_query ? exact : corridor;
    const PathResult r = query->find_path(s, g);
    SCOPED_TRACE("seed " + std::to_string(seed) + " query " + std::to_string(i) + " from " + at(s) + " to " + at(g) +
                 (query == &exact_query ? " exact" : " corridor"));
    ++tally.queries;
    const bool reachable = raster.component_of(s) == raster.component_of(g);
    ASSERT_EQ(r.status, reachable ? PathStatus::Found : PathStatus::NoPath);
    if (best.has_value() != reachable) ++tally.mismatched_reachability;
    if (best) ++tally.reference_found;
    if (r.status != PathStatus::Found) continue;
    ++tally.found;
    ASSERT_GE(r.waypoints.size(), 2u);
    EXPECT_EQ(r.waypoints.front(), s);
    EXPECT_EQ(r.waypoints.back(), g);
    ASSERT_EQ(clearance_problem(in, r.waypoints), "");
    if (best) {
      const double ratio = r.length_mm / std::max(*best, 1e-9);
      if (ratio <= 1.05) ++tally.within_5_percent;
      tally.worst_ratio = std::max(tally.worst_ratio, ratio);
    }
    }
  }
}

void expect_partition(const NavMesh& mesh) {
  // Every free cell lies in exactly the rectangle `rect_of_cell` names; rectangles hold free cells only.
  std::vector<int> covered(static_cast<std::size_t>(mesh.width_cells() * mesh.height_cells()), 0);
  for (int i = 0; i < static_cast<int>(mesh.rects().size()); ++i) {
    const NavRect& r = mesh.rects()[static_cast<std::size_t>(i)];
    ASSERT_LT(r.cells.x0, r.cells.x1);
    ASSERT_LT(r.cells.y0, r.cells.y1);
    EXPECT_EQ(r.mm.min.x, r.cells.x0 * kCell);
    EXPECT_EQ(r.mm.max.y, r.cells.y1 * kCell);
    for (int y = r.cells.y0; y < r.cells.y1; ++y) {
      for (int x = r.cells.x0; x < r.cells.x1; ++x) {
        ASSERT_EQ(mesh.rect_of_cell(x, y), i);
        ++covered[static_cast<std::size_t>(y * mesh.width_cells() + x)];
      }
    }
  }
  for (int y = 0; y < mesh.height_cells(); ++y) {
    for (int x = 0; x < mesh.width_cells(); ++x) {
      ASSERT_EQ(covered[static_cast<std::size_t>(y * mesh.width_cells() + x)], mesh.cell_free(x, y) ? 1 : 0);
    }
  }
  // Portals lie on both rectangles' boundaries; links are symmetric.
  for (int k = 0; k < static_cast<int>(mesh.portals().size()); ++k) {
    const Portal& p = mesh.portals()[static_cast<std::size_t>(k)];
    EXPECT_TRUE(p.from.x == p.to.x ? p.from.y < p.to.y : p.from.y == p.to.y && p.from.x < p.to.x);
    for (int rect : {p.rect_a, p.rect_b}) {
      const Rect& b = mesh.rects()[static_cast<std::size_t>(rect)].mm;
      const bool on_x = p.from.x == p.to.x && (p.from.x == b.min.x || p.from.x == b.max.x);
      const bool on_y = p.from.y == p.to.y && (p.from.y == b.min.y || p.from.y == b.max.y);
      EXPECT_TRUE(on_x || on_y);
      EXPECT_TRUE(p.from.x >= b.min.x && p.to.x <= b.max.x && p.from.y >= b.min.y && p.to.y <= b.max.y);
    }
    int seen = 0;
    for (const NavLink& l : mesh.links(p.rect_a)) seen += l.portal == k && l.rect == p.rect_b;
    for (const NavLink& l : mesh.links(p.rect_b)) seen += l.portal == k && l.rect == p.rect_a;
    EXPECT_EQ(seen, 2);
  }
}

void expect_same_mesh(const NavMesh& a, const NavMesh& b) {
  ASSERT_EQ(a.rects().size(), b.rects().size());
  for (std::size_t i = 0; i < a.rects().size(); ++i) {
    ASSERT_EQ(a.rects()[i].cells, b.rects()[i].cells) << "rectangle " << i;
  }
  ASSERT_EQ(a.portals().size(), b.portals().size());
  for (std::size_t i = 0; i < a.portals().size(); ++i) ASSERT_EQ(a.portals()[i], b.portals()[i]) << "portal " << i;
}

// ---- Tests ---------------------------------------------------------------------------------------------------

TEST(NavMeshBuild, RasterMatchesAnIndependentInflationAndRectanglesPartitionIt) {
  for (bool elements : {false, true}) {
    const NavInput in = eurobot_input(elements);
    const NavMesh mesh(in, test_config());
    const Raster raster = rasterise(in);
    ASSERT_EQ(mesh.width_cells(), 300);
    ASSERT_EQ(mesh.height_cells(), 200);
    for (int y = 0; y < raster.ny; ++y) {
      for (int x = 0; x < raster.nx; ++x) ASSERT_EQ(mesh.cell_free(x, y), raster.is_free(x, y)) << x << ", " << y;
    }
    expect_partition(mesh);
    std::cout << "[ NavMesh  ] eurobot2015" << (elements ? " with table elements" : "") << ": "
              << mesh.rects().size() << " rectangles, " << mesh.portals().size() << " portals\n";
  }
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const NavMesh mesh(random_input(seed), test_config());
    expect_partition(mesh);
  }
}

TEST(NavMeshBuild, GuaranteedClearanceCoversTheRobotRadius) {
  const NavMesh mesh(eurobot_input(false), test_config());
  EXPECT_DOUBLE_EQ(mesh.inflation_mm(), 170.0);
  EXPECT_NEAR(mesh.guaranteed_clearance_mm(), 170.0 - 5.0 * std::sqrt(2.0), 1e-9);
  EXPECT_GE(mesh.guaranteed_clearance_mm(), kRadius);
}

TEST(NavMeshBuild, BuildingTwiceGivesIdenticalRectangles) {
  expect_same_mesh(NavMesh(eurobot_input(true), test_config()), NavMesh(eurobot_input(true), test_config()));
  expect_same_mesh(NavMesh(random_input(7), test_config()), NavMesh(random_input(7), test_config()));
}

TEST(NavMeshBuild, InputFromMapHoldsObstaclesMachinesForbiddenZonesAndBlockedElements) {
  const Map map = eurobot_map();
  const NavInput bare = nav_input_from_map(map, Team::Yellow, {});
  EXPECT_EQ(bare.obstacles.size(), map.obstacles.size() + 4);  // the stairs and four popcorn machines
  EXPECT_EQ(bare.forbidden.size(), 3u);                        // the green start area's three shapes
  const std::vector<ElementId> others = table_elements_except(map, map.find_element("stand.yellow.1"));
  for (ElementId id : others) {
    EXPECT_TRUE(map.element(id).held_by.empty());
    EXPECT_NE(map.element(id).type, ElementType::PopcornMachine);
    EXPECT_NE(map.element(id).name, "stand.yellow.1");
  }
  const NavInput blocked = nav_input_from_map(map, Team::Yellow, others);
  EXPECT_EQ(blocked.obstacles.size(), bare.obstacles.size());
  EXPECT_EQ(blocked.removable.size(), others.size());
}

TEST(NavMeshBuild, RemovingObstaclesFreesExactlyTheirCellsAndKeepsTheMeshConnected) {
  // Game elements leave the table one by one, in a random order: after each removal the free cells are those
  // of a mesh built from scratch without the removed ones, the rectangles still partition them, every pair
  // of neighbouring free cells in different rectangles is joined by a portal, and paths use the new space.
  const NavInput full = eurobot_input(true);
  Rng rng(5);
  std::vector<int> order(full.removable.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  NavMesh mesh(full, test_config());
  ASSERT_GT(mesh.removable_count(), 10u);
  std::vector<char> gone(full.removable.size(), 0);
  for (std::size_t step = 0; step < order.size(); ++step) {
    const int which = order[step];
    const std::uint64_t before = mesh.revision();
    ASSERT_TRUE(mesh.remove_obstacle(which));
    ASSERT_FALSE(mesh.remove_obstacle(which));  // only once
    EXPECT_TRUE(mesh.obstacle_removed(which));
    EXPECT_GT(mesh.revision(), before);
    gone[static_cast<std::size_t>(which)] = 1;
    if (step % 4 != 3 && step + 1 != order.size()) continue;  // compare every few removals (and at the end)
    NavInput rest = full;
    rest.removable.clear();
    for (std::size_t i = 0; i < full.removable.size(); ++i) {
      if (!gone[i]) rest.removable.push_back(full.removable[i]);
    }
    const NavMesh fresh(rest, test_config());
    for (int y = 0; y < mesh.height_cells(); ++y) {
      for (int x = 0; x < mesh.width_cells(); ++x) {
        ASSERT_EQ(mesh.cell_free(x, y), fresh.cell_free(x, y)) << "after " << step + 1 << " removals, cell " << x << ", " << y;
      }
    }
    expect_partition(mesh);
    if (HasFatalFailure()) return;
    for (int y = 0; y < mesh.height_cells(); ++y) {
      for (int x = 0; x < mesh.width_cells(); ++x) {
        const int a = mesh.rect_of_cell(x, y);
        for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
          const int b = mesh.rect_of_cell(nx, ny);
          if (a < 0 || b < 0 || a == b) continue;
          bool linked = false;
          for (const NavLink& l : mesh.links(a)) linked = linked || l.rect == b;
          ASSERT_TRUE(linked) << "cells " << x << ", " << y << " and " << nx << ", " << ny << " share no portal";
        }
      }
    }
  }
  // With every element gone the free space is that of the bare field, and so are the path lengths.
  const NavMesh bare(eurobot_input(false), test_config());
  PathQuery on_removed(mesh);
  PathQuery on_bare(bare);
  Rng points(9);
  for (int i = 0; i < 200; ++i) {
    const Vec2 a{3000.0 * points.uniform(), 2000.0 * points.uniform()};
    const Vec2 b{3000.0 * points.uniform(), 2000.0 * points.uniform()};
    const PathResult p = on_removed.find_path(a, b);
    const PathResult q = on_bare.find_path(a, b);
    ASSERT_EQ(p.status, q.status) << at(a) << " -> " << at(b);
    if (p.status == PathStatus::Found) {
      EXPECT_NEAR(p.length_mm, q.length_mm, 1e-6 * q.length_mm + 1e-6);
    }
  }
}

void expect_near_shortest(const Tally& exact, const Tally& corridor, const std::string& what) {
  std::cout << "[ NavMesh  ] " << exact.report(what + ", exact") << "\n";
  std::cout << "[ NavMesh  ] " << corridor.report(what + ", corridor") << "\n";
  EXPECT_GE(exact.within_5_percent, 0.95 * exact.reference_found) << exact.report(what);
  EXPECT_GE(corridor.within_5_percent, 0.95 * corridor.reference_found) << corridor.report(what);
}

TEST(NavMeshQuery, EurobotPathsAreClearCompleteAndNearShortest) {
  Tally exact;
  Tally corridor;
  check_queries(eurobot_input(false), 400, 11, exact, corridor);
  if (HasFatalFailure()) return;
  check_queries(eurobot_input(true), 400, 12, exact, corridor);
  if (HasFatalFailure()) return;
  expect_near_shortest(exact, corridor, "eurobot2015");
}

// 200 random maps in Release; 50 under the sanitizers (the same checks, a quarter of the maps: the rest of
// that phase's budget).
#ifndef EUROSIM_NAVMESH_RANDOM_MAPS
#define EUROSIM_NAVMESH_RANDOM_MAPS 200
#endif

TEST(NavMeshQuery, RandomMapPathsAreClearCompleteAndNearShortest) {
  Tally exact;
  Tally corridor;
  for (std::uint64_t seed = 1; seed <= EUROSIM_NAVMESH_RANDOM_MAPS; ++seed) {
    check_queries(random_input(seed), 20, 1000 + seed, exact, corridor);
    if (HasFatalFailure()) return;
  }
  RecordProperty("exact_within_5_percent", exact.within_5_percent);
  RecordProperty("corridor_within_5_percent", corridor.within_5_percent);
  RecordProperty("reference_found", exact.reference_found);
  expect_near_shortest(exact, corridor, std::to_string(EUROSIM_NAVMESH_RANDOM_MAPS) + " random maps");
}

TEST(NavMeshQuery, StatusesForBlockedEndsAndDisconnectedSpace) {
  const NavInput in = eurobot_input(false);
  const NavMesh mesh(in, test_config());
  PathQuery query(mesh);
  const Vec2 open{1500.0, 1200.0};
  EXPECT_EQ(query.find_path({1500.0, 300.0}, open).status, PathStatus::StartBlocked);  // on the stairs
  EXPECT_EQ(query.find_path(open, {2700.0, 1000.0}).status, PathStatus::GoalBlocked);  // green start area
  EXPECT_EQ(query.find_path(open, {100.0, 1000.0}).status, PathStatus::GoalBlocked);   // against the border
  EXPECT_TRUE(query.find_path(open, {100.0, 1000.0}).waypoints.empty());
  // A wall across the field: both sides are free, neither reaches the other.
  NavInput split = random_input(1);
  split.obstacles = {Rect{{1400.0, 0.0}, {1600.0, 2000.0}}};
  const NavMesh walled(split, test_config());
  PathQuery q2(walled);
  const PathResult r = q2.find_path({500.0, 1000.0}, {2500.0, 1000.0});
  EXPECT_EQ(r.status, PathStatus::NoPath);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_EQ(r.length_mm, 0.0);
  EXPECT_EQ(q2.find_path({500.0, 1000.0}, {500.0, 600.0}).status, PathStatus::Found);
}

TEST(NavMeshQuery, SnappingMovesABlockedStartOntoTheMesh) {
  const NavInput in = eurobot_input(false);
  const NavMesh mesh(in, test_config());
  const Vec2 start{1500.0, 1840.0};  // 160 mm from the front border: clear, but inside the margin
  const Vec2 goal{1500.0, 1200.0};
  PathQuery strict(mesh);
  EXPECT_EQ(strict.find_path(start, goal).status, PathStatus::StartBlocked);
  PathQueryConfig snap;
  snap.snap_radius_mm = 30.0;
  PathQuery snapping(mesh, snap);
  const PathResult r = snapping.find_path(start, goal);
  ASSERT_EQ(r.status, PathStatus::Found);
  EXPECT_TRUE(r.start_snapped);
  EXPECT_FALSE(r.goal_snapped);
  ASSERT_GE(r.waypoints.size(), 3u);
  EXPECT_EQ(r.waypoints[0], start);
  EXPECT_LE(distance(r.waypoints[0], r.waypoints[1]), 30.0);
  EXPECT_EQ(clearance_problem(in, {r.waypoints.begin() + 1, r.waypoints.end()}), "");
  EXPECT_EQ(snapping.find_path(goal, {1500.0, 1900.0}).status, PathStatus::GoalBlocked);  // 100 mm: too far
}

TEST(NavMeshQuery, ReplanningFromACornerWaypointContinuesThePath) {
  // A robot that stops on a waypoint (a corner of the free space, on grid lines) and replans from there.
  const NavInput in = eurobot_input(true);
  const NavMesh mesh(in, test_config());
  const Raster raster = rasterise(in);
  Rng rng(21);
  int corners = 0;
  for (PathMethod m : {PathMethod::Exact, PathMethod::Corridor}) {
    PathQuery query(mesh, method(m));
    for (int i = 0; i < 200; ++i) {
      const Vec2 s = random_free_point(rng, in, raster, nullptr);
      Vec2 g = random_free_point(rng, in, raster, nullptr);
      while (raster.component_of(g) != raster.component_of(s)) g = random_free_point(rng, in, raster, nullptr);
      const PathResult first = query.find_path(s, g);
      ASSERT_EQ(first.status, PathStatus::Found);
      double done = 0.0;
      for (std::size_t k = 1; k + 1 < first.waypoints.size(); ++k) {
        done += distance(first.waypoints[k - 1], first.waypoints[k]);
        const PathResult rest = query.find_path(first.waypoints[k], g);
        ASSERT_EQ(rest.status, PathStatus::Found) << "from waypoint " << at(first.waypoints[k]);
        EXPECT_EQ(clearance_problem(in, rest.waypoints), "");
        if (m == PathMethod::Exact) {
          EXPECT_NEAR(rest.length_mm, first.length_mm - done, 1e-6);  // the rest of a shortest path
        }
        ++corners;
      }
    }
  }
  EXPECT_GT(corners, 100);
}

TEST(NavMeshQuery, SegmentFreeIsSoundOnCellSamples) {
  // Whenever segment_free says yes, every sampled point lies in a free cell's closed square.
  const NavMesh mesh(eurobot_input(true), test_config());
  Rng rng(5);
  int yes = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 a{3000.0 * rng.uniform(), 2000.0 * rng.uniform()};
    const Vec2 b{a.x + 800.0 * (rng.uniform() - 0.5), a.y + 800.0 * (rng.uniform() - 0.5)};
    if (!segment_free(mesh, a, b)) continue;
    ++yes;
    const int n = static_cast<int>(std::ceil(distance(a, b) / 0.5)) + 1;
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      ASSERT_GE(mesh.locate({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}), 0) << at(a) << " → " << at(b);
    }
  }
  EXPECT_GT(yes, 300);
  // Along the edge of a rectangle and through its corner: inside the closed free area.
  const NavRect& r = mesh.rects().front();
  EXPECT_TRUE(segment_free(mesh, r.mm.min, r.mm.max));
  EXPECT_TRUE(segment_free(mesh, r.mm.min, {r.mm.max.x, r.mm.min.y}));
}

class NavMeshDynamic : public testing::TestWithParam<PathMethod> {};

TEST_P(NavMeshDynamic, OpponentBlocksTheWayAndRemovalRestoresThePath) {
  const NavInput in = eurobot_input(false);
  NavMesh mesh(in, test_config());
  const NavMesh pristine(in, test_config());
  PathQuery query(mesh, method(GetParam()));
  // Across the middle of the field: the opponent on the straight line forces a detour around it.
  const Vec2 s{300.0, 1000.0};
  const Vec2 g{2200.0, 1000.0};
  const PathResult before = query.find_path(s, g);
  ASSERT_EQ(before.status, PathStatus::Found);
  EXPECT_NEAR(before.length_mm, 1900.0, 1e-9);
  const Disc opponent{{1250.0, 1000.0}, 150.0};
  const std::uint64_t revision = mesh.revision();
  const int id = mesh.add_dynamic_obstacle(opponent);
  EXPECT_GT(mesh.revision(), revision);
  expect_partition(mesh);
  const PathResult around = query.find_path(s, g);
  ASSERT_EQ(around.status, PathStatus::Found);
  EXPECT_GT(around.length_mm, before.length_mm + 50.0);
  EXPECT_EQ(clearance_problem(in, around.waypoints, {opponent}), "");
  // Into the pocket left of the stairs: the opponent in its mouth closes it.
  const Vec2 pocket{480.0, 300.0};
  const int id2 = mesh.add_dynamic_obstacle({{480.0, 650.0}, 150.0});
  EXPECT_EQ(query.find_path(g, pocket).status, PathStatus::NoPath);
  // Removal restores the identical mesh and path.
  EXPECT_TRUE(mesh.remove_dynamic_obstacle(id));
  EXPECT_TRUE(mesh.remove_dynamic_obstacle(id2));
  EXPECT_FALSE(mesh.remove_dynamic_obstacle(id2));
  EXPECT_EQ(mesh.dynamic_obstacle_count(), 0u);
  expect_same_mesh(mesh, pristine);
  const PathResult after = query.find_path(s, g);
  EXPECT_EQ(after.waypoints, before.waypoints);
  EXPECT_EQ(after.length_mm, before.length_mm);
  EXPECT_EQ(query.find_path(g, pocket).status, PathStatus::Found);
}

INSTANTIATE_TEST_SUITE_P(NavMesh, NavMeshDynamic, testing::Values(PathMethod::Exact, PathMethod::Corridor),
                         [](const testing::TestParamInfo<PathMethod>& p) {
                           return std::string(p.param == PathMethod::Exact ? "Exact" : "Corridor");
                         });

TEST(NavMeshDynamicSet, MeshDependsOnlyOnTheSetOfObstacles) {
  const NavInput in = eurobot_input(true);
  NavMesh a(in, test_config());
  NavMesh b(in, test_config());
  const Disc d1{{1200.0, 1300.0}, 150.0};
  const Disc d2{{2000.0, 900.0}, 150.0};
  const int a1 = a.add_dynamic_obstacle(d1);
  a.add_dynamic_obstacle({{700.0, 700.0}, 150.0});
  const int a3 = a.add_dynamic_obstacle(d2);
  EXPECT_TRUE(a.remove_dynamic_obstacle(2));
  EXPECT_TRUE(a.move_dynamic_obstacle(a1, d2));
  EXPECT_TRUE(a.move_dynamic_obstacle(a3, d1));
  b.add_dynamic_obstacle(d1);
  b.add_dynamic_obstacle(d2);
  expect_same_mesh(a, b);
  expect_partition(a);
  EXPECT_FALSE(a.move_dynamic_obstacle(99, d1));
  // Cells blocked: exactly the static ones plus those within disc radius + inflation of a centre.
  for (int y = 0; y < a.height_cells(); ++y) {
    for (int x = 0; x < a.width_cells(); ++x) {
      const Vec2 c{(x + 0.5) * kCell, (y + 0.5) * kCell};
      const bool hit = distance(c, d1.center) < 150.0 + kInflation || distance(c, d2.center) < 150.0 + kInflation;
      ASSERT_EQ(a.cell_free(x, y), a.static_cell_free(x, y) && !hit) << x << ", " << y;
    }
  }
}

}  // namespace
