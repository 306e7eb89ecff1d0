// The reachability check of map validation, on a wall with a gap across the field: a robot of radius
// 150 mm passes a gap wider than 300 mm and not a narrower one, whether the wall is made of rectangles or
// polygons (filled row by row), as an obstacle or as a zone forbidden to its team, on a 3 m field (10 mm
// raster) and on a 100 m one (100 mm raster).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/world/MapFile.h"
#include "core/world/MapLimits.h"
#include "core/world/MapValidation.h"

using namespace eurosim;

namespace {

using J = nlohmann::ordered_json;

enum class Wall { Rects, Polygons, ForbiddenPolygonZone, Comb };

J rect(double x0, double y0, double x1, double y1) {
  return {{"type", "rect"}, {"x_min_mm", x0}, {"y_min_mm", y0}, {"x_max_mm", x1}, {"y_max_mm", y1}};
}

/// A quadrilateral with a slanted side, so that the rows cross edges that are neither vertical nor horizontal.
J slab(double x0, double y0, double x1, double y1) {
  return {{"type", "polygon"}, {"points_mm", {{x0, y0}, {x1, y0}, {x1 + 20, y1}, {x0, y1}}}};
}

/// A field `w` x `h` with a wall at x = w / 2 from bottom to top but for a gap of `gap` mm around y = h / 2;
/// our robot on the left, the only element on the right.
std::string wall_map(double w, double h, double gap, Wall kind) {
  J m = {{"format", "eurosim-map"}, {"version", 1}, {"name", "wall"}, {"kind", "field"},
         {"field", {{"width_mm", w}, {"height_mm", h}}}, {"obstacles", J::array()}, {"zones", J::array()},
         {"elements", J::array({{{"id", "s"}, {"type", "stand"}, {"team", "common"}, {"x_mm", w - 500}, {"y_mm", h / 2}}})},
         {"robots", J::array({{{"id", "r"}, {"team", "yellow"}, {"start", {{"x_mm", 500}, {"y_mm", h / 2}, {"theta_rad", 0}}},
                               {"radius_mm", 150}}})}};
  const double x0 = w / 2 - 50;
  const double x1 = w / 2 + 50;
  const double low = h / 2 - gap / 2;
  const double high = h / 2 + gap / 2;
  if (kind == Wall::Rects || kind == Wall::Polygons) {
    const J a = kind == Wall::Rects ? rect(x0, 0, x1, low) : slab(x0, 0, x1, low);
    const J b = kind == Wall::Rects ? rect(x0, high, x1, h) : slab(x0, high, x1, h);
    m["obstacles"] = J::array({{{"id", "a"}, {"shape", a}}, {{"id", "b"}, {"shape", b}}});
  } else if (kind == Wall::ForbiddenPolygonZone) {
    // The robot's centre may not enter: the wall is 300 mm thicker on each side than the obstacle one.
    m["zones"] = J::array({{{"id", "z"}, {"team", "green"}, {"roles", {"forbidden"}}, {"forbidden_to", "yellow"},
                            {"shapes", {slab(x0 - 150, 0, x1 + 150, low + 150), slab(x0 - 150, high - 150, x1 + 150, h)}}}});
  } else {
    // The upper wall is the first tooth of a comb hanging from the top border, whose 60 teeth reach down to
    // the gap's upper edge all the way to the right: the polygon's bounds cover half the field.
    J pts = J::array({{x0, h}, {x0, high}, {x1, high}});
    const double pitch = (w - 200 - x1) / 60;
    for (int t = 0; t < 60; ++t) {
      const double x = x1 + pitch * t;
      pts.push_back({x, h - 100});
      pts.push_back({x + pitch / 2, h - 100});
      pts.push_back({x + pitch / 2, high});
      pts.push_back({x + pitch, high});
    }
    pts.push_back({w - 200, h});
    m["obstacles"] = J::array({{{"id", "comb"}, {"shape", {{"type", "polygon"}, {"points_mm", pts}}}},
                               {{"id", "a"}, {"shape", slab(x0, 0, x1, low)}}});
  }
  return m.dump();
}

bool reachable(double w, double h, double gap, Wall kind) {
  const MapLoadResult r = parse_map(wall_map(w, h, gap, kind));
  for (const Diagnostic& d : r.problems.items()) {
    EXPECT_NE(d.what.find("unreachable start"), std::string::npos) << d.where << ": " << d.what;  // nothing else
  }
  return r.ok();
}

}  // namespace

TEST(Reachability, AGapWiderThanTheRobotIsPassableANarrowerOneIsNot) {
  for (const Wall kind : {Wall::Rects, Wall::Polygons, Wall::ForbiddenPolygonZone, Wall::Comb}) {
    const int k = static_cast<int>(kind);
    EXPECT_TRUE(reachable(3000, 2000, 360, kind)) << k;   // 10 mm cells: 30 mm to spare
    EXPECT_FALSE(reachable(3000, 2000, 280, kind)) << k;
    EXPECT_TRUE(reachable(100000, 100000, 600, kind)) << k;  // 100 mm cells: a coarser check
    EXPECT_FALSE(reachable(100000, 100000, 200, kind)) << k;
  }
}

TEST(MapLimits, ValidationRefusesAMapBuiltOverTheLimitsInMemory) {
  // The editor builds maps in memory: validation holds them to the loader's limits, and stops there.
  Map m = *parse_map(wall_map(3000, 2000, 400, Wall::Rects)).map;
  Element e = m.elements.front();
  for (std::size_t i = 0; i < kMaxMapElements; ++i) m.elements.push_back(e);  // 1,001, all on one spot
  Diagnostics d;
  validate_map(m, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.format("m").front(), "m: elements: 1001 items is over the limit of 1000");
}
