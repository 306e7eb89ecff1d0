#pragma once
/// Turning polygon outlines into what a triangle rasteriser can fill: convexity test, ear-clipping
/// triangulation and hatch lines. Pure geometry (any units), no SDL or ImGui.
#include <array>
#include <utility>
#include <vector>

#include "core/world/Geometry.h"

namespace eurosim::render {

/// Shoelace sum / 2: positive when the vertices turn clockwise on a y-down screen (counter-clockwise in
/// y-up maths), negative for the other orientation.
double signed_area(const std::vector<Vec2>& points);

/// True when every turn of the closed outline goes the same way (collinear vertices allowed).
/// [Limit: >= 3 points, simple polygon]
bool is_convex(const std::vector<Vec2>& points);

/// Indices into `points`, three per triangle.
using Triangle = std::array<std::size_t, 3>;

/// Ear-clipping triangulation of a simple polygon in either orientation: n − 2 triangles for n vertices,
/// fewer when some vertices are collinear with their neighbours (no triangle has zero area). A
/// self-intersecting outline yields the triangles found before clipping got stuck. O(n³) worst case: meant for map outlines (tens of vertices).
std::vector<Triangle> triangulate(const std::vector<Vec2>& points);

/// Pieces of the diagonal lines x + y = k · spacing that lie inside the polygon (even-odd rule), for
/// hatching. [Limit: spacing > 0]
std::vector<std::pair<Vec2, Vec2>> hatch_segments(const std::vector<Vec2>& points, double spacing);

}  // namespace eurosim::render
