#include "core/world/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool polygon_contains(const Polygon& poly, Vec2 p) {
  // Even-odd ray casting towards +x; points on an edge count as inside.
  bool inside = false;
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly.points[i];
    const Vec2 b = poly.points[j];
    if (distance_to_segment(p, a, b) < 1e-9) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double polygon_boundary_distance(const Polygon& poly, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    best = std::min(best, distance_to_segment(p, poly.points[j], poly.points[i]));
  }
  return best;
}

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(c, d, a);
  const double d2 = cross(c, d, b);
  const double d3 = cross(a, b, c);
  const double d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, {a.x + t * dx, a.y + t * dy});
}

double distance(Vec2 a, Vec2 b) {
  // Field coordinates are small: no need for std::hypot's care about overflow, which costs several times more.
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

bool contains(const Shape& shape, Vec2 p) { return signed_distance(shape, p) <= 1e-9; }

double signed_distance(const Shape& shape, Vec2 p) {
  if (const auto* r = std::get_if<Rect>(&shape)) {
    const double dx = std::max(r->min.x - p.x, p.x - r->max.x);
    const double dy = std::max(r->min.y - p.y, p.y - r->max.y);
    if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
    return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  }
  if (const auto* d = std::get_if<Disc>(&shape)) return distance(p, d->center) - d->radius;
  const auto& poly = std::get<Polygon>(shape);
  const double edge = polygon_boundary_distance(poly, p);
  return polygon_contains(poly, p) ? -edge : edge;
}

bool overlaps_disc(const Shape& shape, Vec2 center, double radius) {
  return signed_distance(shape, center) < radius - 1e-9;
}

Rect bounds(const Shape& shape) {
  if (const auto* r = std::get_if<Rect>(&shape)) return *r;
  if (const auto* d = std::get_if<Disc>(&shape)) {
    return {{d->center.x - d->radius, d->center.y - d->radius}, {d->center.x + d->radius, d->center.y + d->radius}};
  }
  const auto& poly = std::get<Polygon>(shape);
  Rect box{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
           {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  for (const Vec2& v : poly.points) {
    box.min = {std::min(box.min.x, v.x), std::min(box.min.y, v.y)};
    box.max = {std::max(box.max.x, v.x), std::max(box.max.y, v.y)};
  }
  return box;
}

double area(const Shape& shape) {
  if (const auto* r = std::get_if<Rect>(&shape)) return (r->max.x - r->min.x) * (r->max.y - r->min.y);
  if (const auto* d = std::get_if<Disc>(&shape)) return kPi * d->radius * d->radius;
  const auto& pts = std::get<Polygon>(shape).points;
  double sum = 0.0;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    sum += pts[j].x * pts[i].y - pts[i].x * pts[j].y;
  }
  return std::abs(sum) * 0.5;
}

bool self_intersects(const Polygon& polygon) {
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (pts[i] == pts[j]) return true;
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && segments_cross(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n])) return true;
    }
  }
  return false;
}

Polygon outline(const Shape& shape, int segments) {
  if (const auto* r = std::get_if<Rect>(&shape)) {
    return {{r->min, {r->max.x, r->min.y}, r->max, {r->min.x, r->max.y}}};
  }
  if (const auto* d = std::get_if<Disc>(&shape)) {
    Polygon poly;
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * kPi * i / segments;
      poly.points.push_back({d->center.x + d->radius * std::cos(a), d->center.y + d->radius * std::sin(a)});
    }
    return poly;
  }
  return std::get<Polygon>(shape);
}

Polygon half_disc(Vec2 center, double radius, double towards_rad, int segments) {
  Polygon poly;
  for (int i = 0; i <= segments; ++i) {
    const double a = towards_rad - kPi / 2.0 + kPi * i / segments;
    // Round to 0.001 mm so that the polygon survives a save/load round trip unchanged.
    const double x = std::round((center.x + radius * std::cos(a)) * 1000.0) / 1000.0;
    const double y = std::round((center.y + radius * std::sin(a)) * 1000.0) / 1000.0;
    poly.points.push_back({x, y});
  }
  return poly;
}

}  // namespace eurosim

namespace eurosim {

bool shapes_overlap(const Shape& a, const Shape& b) {
  if (const auto* da = std::get_if<Disc>(&a)) return overlaps_disc(b, da->center, da->radius);
  if (const auto* db = std::get_if<Disc>(&b)) return overlaps_disc(a, db->center, db->radius);
  const Polygon pa = outline(a);
  const Polygon pb = outline(b);
  const auto strictly_inside = [](const Shape& s, Vec2 p) { return signed_distance(s, p) < -1e-9; };
  for (const Vec2& v : pa.points) {
    if (strictly_inside(b, v)) return true;
  }
  for (const Vec2& v : pb.points) {
    if (strictly_inside(a, v)) return true;
  }
  const std::size_t na = pa.points.size();
  const std::size_t nb = pb.points.size();
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      if (segments_cross(pa.points[i], pa.points[(i + 1) % na], pb.points[j], pb.points[(j + 1) % nb])) return true;
    }
  }
  // Identical or boundary-sharing outlines: compare the centres of their bounding boxes.
  const Rect ba = bounds(a);
  return strictly_inside(b, {(ba.min.x + ba.max.x) / 2, (ba.min.y + ba.max.y) / 2}) &&
         strictly_inside(a, {(ba.min.x + ba.max.x) / 2, (ba.min.y + ba.max.y) / 2});
}

}  // namespace eurosim
