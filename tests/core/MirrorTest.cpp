// The 2015 field is mirror symmetric about x = 1500 with the colours swapped.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/TestUtil.h"

using namespace eurosim;

namespace {

const Element* find_at(const Map& m, ElementType type, Team team, Vec2 p) {
  for (const Element& e : m.elements) {
    if (e.type == type && e.team == team && std::abs(e.position_mm.x - p.x) < 1e-6 &&
        std::abs(e.position_mm.y - p.y) < 1e-6) {
      return &e;
    }
  }
  return nullptr;
}

}  // namespace

TEST(Mirror, EveryTeamElementHasItsMirrorImageForTheOtherTeam) {
  const Map m = test::load_valid(test::maps_dir() + "/eurobot2015.json");
  int checked = 0;
  for (const Element& e : m.elements) {
    const Vec2 mirrored{m.field.width_mm - e.position_mm.x, e.position_mm.y};
    EXPECT_NE(find_at(m, e.type, opposite(e.team), mirrored), nullptr)
        << e.name << " at (" << e.position_mm.x << ", " << e.position_mm.y << ") has no mirror image";
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(m.elements.size()));
}

TEST(Mirror, ZonesOfOneTeamMirrorTheOther) {
  const Map m = test::load_valid(test::maps_dir() + "/eurobot2015.json");
  for (const Zone& z : m.zones) {
    if (z.team == Team::Common) continue;
    bool found = false;
    for (const Zone& other : m.zones) {
      if (other.team != opposite(z.team) || other.roles != z.roles || other.shapes.size() != z.shapes.size()) continue;
      bool all = true;
      for (std::size_t i = 0; i < z.shapes.size(); ++i) {
        const Rect a = bounds(z.shapes[i]);
        const Rect b = bounds(other.shapes[i]);
        all = all && std::abs(a.min.x - (m.field.width_mm - b.max.x)) < 1e-6 && std::abs(a.min.y - b.min.y) < 1e-6 &&
              std::abs(area(z.shapes[i]) - area(other.shapes[i])) < 1e-3;
      }
      found = found || all;
    }
    EXPECT_TRUE(found) << z.name << " has no mirror image";
  }
}
