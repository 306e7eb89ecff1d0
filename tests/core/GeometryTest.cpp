#include <gtest/gtest.h>

#include <cmath>

#include "core/world/Geometry.h"

using namespace eurosim;

TEST(Geometry, RectSignedDistanceInsideAndOutside) {
  const Shape r = Rect{{0, 0}, {100, 50}};
  EXPECT_DOUBLE_EQ(signed_distance(r, {50, 25}), -25.0);
  EXPECT_DOUBLE_EQ(signed_distance(r, {150, 25}), 50.0);
  EXPECT_DOUBLE_EQ(signed_distance(r, {103, 54}), 5.0);  // corner: 3-4-5 triangle
  EXPECT_TRUE(contains(r, {100, 50}));                   // boundary counts as inside
}

TEST(Geometry, DiscOverlapIsStrict) {
  const Shape d = Disc{{0, 0}, 10};
  EXPECT_TRUE(overlaps_disc(d, {15, 0}, 5.5));
  EXPECT_FALSE(overlaps_disc(d, {15, 0}, 5.0));  // touching only
}

TEST(Geometry, PolygonContainsConcaveShape) {
  // An L shape: the notch at the top right is outside.
  const Shape l = Polygon{{{0, 0}, {100, 0}, {100, 40}, {40, 40}, {40, 100}, {0, 100}}};
  EXPECT_TRUE(contains(l, {20, 80}));
  EXPECT_TRUE(contains(l, {80, 20}));
  EXPECT_FALSE(contains(l, {80, 80}));
  EXPECT_NEAR(signed_distance(l, {80, 80}), 40.0, 1e-9);  // 40 mm to either inner edge
  EXPECT_DOUBLE_EQ(area(l), 100 * 40 + 40 * 60);
}

TEST(Geometry, SelfIntersectionIsDetected) {
  EXPECT_TRUE(self_intersects(Polygon{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}));
  EXPECT_FALSE(self_intersects(Polygon{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}));
  EXPECT_TRUE(self_intersects(Polygon{{{0, 0}, {10, 0}, {0, 0}, {0, 10}}}));
}

TEST(Geometry, ShapesOverlapRectRectAndIdentical) {
  const Shape a = Rect{{0, 0}, {10, 10}};
  EXPECT_TRUE(shapes_overlap(a, Rect{{5, 5}, {15, 15}}));
  EXPECT_TRUE(shapes_overlap(a, a));
  EXPECT_FALSE(shapes_overlap(a, Rect{{10, 0}, {20, 10}}));  // shared edge only
  EXPECT_TRUE(shapes_overlap(a, Rect{{-5, 2}, {15, 8}}));    // crossing bars, no vertex inside
}

TEST(Geometry, HalfDiscSpansTheRequestedSide) {
  const Polygon p = half_disc({450, 1000}, 200, 0.0, 24);
  ASSERT_EQ(p.points.size(), 25u);
  EXPECT_NEAR(p.points.front().y, 800.0, 1e-9);
  EXPECT_NEAR(p.points[12].x, 650.0, 1e-9);
  EXPECT_NEAR(p.points.back().y, 1200.0, 1e-9);
  EXPECT_NEAR(area(p), M_PI * 200 * 200 / 2, 400.0);
}
