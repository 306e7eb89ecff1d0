#include "render/PolygonFill.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace eurosim::render {
namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Inside or on the boundary of the positively oriented triangle abc.
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

bool no_vertex_inside(const std::vector<Vec2>& pts, const std::vector<std::size_t>& ring, std::size_t a,
                      std::size_t b, std::size_t c) {
  return std::none_of(ring.begin(), ring.end(), [&](std::size_t i) {
    return i != a && i != b && i != c && in_triangle(pts[i], pts[a], pts[b], pts[c]);
  });
}

/// Removes one vertex from `ring` (positively oriented): an ear, emitted as a triangle, or a collinear
/// vertex, which encloses no area. False when no vertex can go (the outline crosses itself).
bool clip_one_ear(const std::vector<Vec2>& pts, std::vector<std::size_t>& ring, std::vector<Triangle>& out) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = ring[(i + n - 1) % n];
    const std::size_t b = ring[i];
    const std::size_t c = ring[(i + 1) % n];
    const double turn = cross(pts[a], pts[b], pts[c]);
    const bool ear = turn > 0.0 && no_vertex_inside(pts, ring, a, b, c);
    if (ear) out.push_back({a, b, c});
    if (ear || turn == 0.0) {
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  }
  return false;
}

/// Where the diagonal line x + y = u crosses the polygon's edges, ordered along the line (by x). Each edge
/// counts its lower end and not its upper one, so a line through a vertex is counted once per side.
std::vector<Vec2> diagonal_crossings(const std::vector<Vec2>& pts, double u) {
  std::vector<Vec2> hits;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2 p = pts[i];
    const Vec2 q = pts[(i + 1) % pts.size()];
    const double up = p.x + p.y;
    const double uq = q.x + q.y;
    if ((up <= u && u < uq) || (uq <= u && u < up)) {
      const double t = (u - up) / (uq - up);
      hits.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  std::sort(hits.begin(), hits.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
  return hits;
}

}  // namespace

double signed_area(const std::vector<Vec2>& points) {
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    const Vec2 q = points[(i + 1) % points.size()];
    sum += p.x * q.y - q.x * p.y;
  }
  return sum / 2.0;
}

bool is_convex(const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  bool left = false;
  bool right = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double turn = cross(points[(i + n - 1) % n], points[i], points[(i + 1) % n]);
    left = left || turn > 0.0;
    right = right || turn < 0.0;
  }
  return n >= 3 && !(left && right);
}

std::vector<Triangle> triangulate(const std::vector<Vec2>& points) {
  std::vector<std::size_t> ring(points.size());
  std::iota(ring.begin(), ring.end(), std::size_t{0});
  if (signed_area(points) < 0.0) std::reverse(ring.begin(), ring.end());
  std::vector<Triangle> out;
  while (ring.size() > 3 && clip_one_ear(points, ring, out)) {
  }
  if (ring.size() == 3 && cross(points[ring[0]], points[ring[1]], points[ring[2]]) > 0.0) {
    out.push_back({ring[0], ring[1], ring[2]});
  }
  return out;
}

std::vector<std::pair<Vec2, Vec2>> hatch_segments(const std::vector<Vec2>& points, double spacing) {
  std::vector<std::pair<Vec2, Vec2>> out;
  if (points.size() < 3 || !(spacing > 0.0)) return out;
  double lo = points[0].x + points[0].y;
  double hi = lo;
  for (const Vec2& p : points) {
    lo = std::min(lo, p.x + p.y);
    hi = std::max(hi, p.x + p.y);
  }
  // Lines sit at whole multiples of the spacing, so the pattern moves with the shape when the view pans.
  for (double k = std::ceil(lo / spacing); k * spacing <= hi; k += 1.0) {
    const std::vector<Vec2> hits = diagonal_crossings(points, k * spacing);
    for (std::size_t i = 0; i + 1 < hits.size(); i += 2) out.emplace_back(hits[i], hits[i + 1]);
  }
  return out;
}

}  // namespace eurosim::render
