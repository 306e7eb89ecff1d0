// Polygon filling helpers of the board renderer: convexity, ear clipping and hatching.
#include <gtest/gtest.h>

#include <cmath>

#include "render/PolygonFill.h"

namespace eurosim::render {
namespace {

double triangles_area(const std::vector<Vec2>& pts, const std::vector<Triangle>& tris) {
  double sum = 0.0;
  for (const Triangle& t : tris) sum += std::abs(signed_area({pts[t[0]], pts[t[1]], pts[t[2]]}));
  return sum;
}

// An "L": concave at (1, 1).
const std::vector<Vec2> kL{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

TEST(PolygonFill, SignedAreaIsPositiveForClockwiseOnAYDownScreen) {
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 1.0);
  EXPECT_DOUBLE_EQ(signed_area({{0, 1}, {1, 1}, {1, 0}, {0, 0}}), -1.0);
}

TEST(PolygonFill, ConvexityIgnoresCollinearVerticesAndOrientation) {
  EXPECT_TRUE(is_convex({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_TRUE(is_convex({{0, 2}, {2, 2}, {2, 0}, {0, 0}}));
  EXPECT_FALSE(is_convex(kL));
  const Polygon half = half_disc({450, 1000}, 200, 0.0);
  EXPECT_TRUE(is_convex(half.points)) << "the starting area's half-disc goes to the fast path";
}

TEST(PolygonFill, TriangulationCoversAConcavePolygonExactly) {
  for (bool reversed : {false, true}) {
    std::vector<Vec2> pts = kL;
    if (reversed) std::reverse(pts.begin(), pts.end());
    const std::vector<Triangle> tris = triangulate(pts);
    EXPECT_EQ(tris.size(), pts.size() - 2);
    EXPECT_DOUBLE_EQ(triangles_area(pts, tris), 3.0);
  }
}

TEST(PolygonFill, TriangulationOfAStarHasNoTriangleOutsideIt) {
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 == 0 ? 10.0 : 4.0;
    const double a = i * M_PI / 5.0;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const std::vector<Triangle> tris = triangulate(star);
  EXPECT_EQ(tris.size(), 8u);
  EXPECT_NEAR(triangles_area(star, tris), std::abs(signed_area(star)), 1e-9);
}

TEST(PolygonFill, CollinearVerticesGiveNoZeroAreaTriangles) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Triangle> tris = triangulate(pts);
  EXPECT_LE(tris.size(), pts.size() - 2);
  for (const Triangle& t : tris) EXPECT_GT(std::abs(signed_area({pts[t[0]], pts[t[1]], pts[t[2]]})), 0.0);
  EXPECT_DOUBLE_EQ(triangles_area(pts, tris), 4.0);
}

TEST(PolygonFill, HatchSegmentsStayInsideThePolygon) {
  const std::vector<std::pair<Vec2, Vec2>> lines = hatch_segments(kL, 0.25);
  ASSERT_FALSE(lines.empty());
  for (const auto& [a, b] : lines) {
    EXPECT_NEAR(a.x + a.y, b.x + b.y, 1e-12) << "along x + y = const";
    const Vec2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
    EXPECT_TRUE(contains(Polygon{kL}, mid)) << mid.x << ", " << mid.y;
    EXPECT_NEAR(std::remainder(a.x + a.y, 0.25), 0.0, 1e-12) << "lines at whole multiples of the spacing";
  }
  // The line x + y = 2.5 crosses the L's notch: two pieces, one in each arm.
  int pieces = 0;
  for (const auto& [a, b] : lines) pieces += std::abs(a.x + a.y - 2.5) < 1e-12 ? 1 : 0;
  EXPECT_EQ(pieces, 2);
}

TEST(PolygonFill, DegenerateInputGivesNothing) {
  EXPECT_TRUE(hatch_segments({{0, 0}, {1, 1}}, 0.1).empty());
  EXPECT_TRUE(hatch_segments(kL, 0.0).empty());
  EXPECT_TRUE(triangulate({{0, 0}, {1, 0}, {2, 0}}).empty());
}

}  // namespace
}  // namespace eurosim::render
