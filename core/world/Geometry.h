#pragma once
/// Plane geometry of the field. Units: millimetres on the continuous field, cells on grid maps.
#include <variant>
#include <vector>

namespace eurosim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }

/// Axis-aligned rectangle, `min` inclusive corner, `max` opposite corner. [Limit: min < max]
struct Rect {
  Vec2 min;
  Vec2 max;
};

/// Disc of `radius` around `center`. [Limit: radius > 0]
struct Disc {
  Vec2 center;
  double radius = 0.0;
};

/// Simple polygon (not self-intersecting), vertices in order, implicitly closed. [Limit: >= 3 vertices]
struct Polygon {
  std::vector<Vec2> points;
};

using Shape = std::variant<Rect, Disc, Polygon>;

inline bool operator==(const Rect& a, const Rect& b) { return a.min == b.min && a.max == b.max; }
inline bool operator==(const Disc& a, const Disc& b) { return a.center == b.center && a.radius == b.radius; }
inline bool operator==(const Polygon& a, const Polygon& b) { return a.points == b.points; }

double distance(Vec2 a, Vec2 b);

/// Distance from `p` to the segment ab (to `a` when a == b).
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

/// True when `p` lies inside the shape or on its boundary.
bool contains(const Shape& shape, Vec2 p);

/// Signed distance from `p` to the shape's boundary: negative inside, positive outside.
double signed_distance(const Shape& shape, Vec2 p);

/// True when a disc of `radius` around `center` overlaps the shape's interior (touching does not count).
bool overlaps_disc(const Shape& shape, Vec2 center, double radius);

/// Smallest axis-aligned rectangle that holds the shape.
Rect bounds(const Shape& shape);

/// Area of the shape (polygons: absolute value of the shoelace sum).
double area(const Shape& shape);

/// True when the polygon has two non-adjacent edges that cross, or a repeated vertex.
bool self_intersects(const Polygon& polygon);

/// The shape's outline as a closed polygon; discs become `segments`-gons (used by drawing and rasterising).
Polygon outline(const Shape& shape, int segments = 32);

/// Half-disc of `radius` around `center` on the side given by the direction angle `towards_rad`
/// (0 = +x), as a polygon with `segments` arc pieces.
Polygon half_disc(Vec2 center, double radius, double towards_rad, int segments = 24);

}  // namespace eurosim

namespace eurosim {
/// True when the interiors of two shapes overlap (touching boundaries do not count). Discs are exact against
/// discs; other pairs compare outlines (discs as 32-gons), which is ample for map validation.
bool shapes_overlap(const Shape& a, const Shape& b);
}  // namespace eurosim
