#include "core/world/Map.h"

#include <algorithm>

namespace eurosim {

bool operator==(const RobotCapabilities& a, const RobotCapabilities& b) {
  return a.stand_capacity == b.stand_capacity && a.bulb == b.bulb && a.cups == b.cups && a.popcorn == b.popcorn &&
         a.cup_capacity_popcorn == b.cup_capacity_popcorn && a.clapper_arm == b.clapper_arm &&
         a.carpets == b.carpets && a.climb == b.climb;
}

bool Zone::has_role(ZoneRole r) const { return std::find(roles.begin(), roles.end(), r) != roles.end(); }

bool Zone::contains(Vec2 p) const {
  return std::any_of(shapes.begin(), shapes.end(), [&](const Shape& s) { return eurosim::contains(s, p); });
}

ElementId Map::find_element(const std::string& element_name) const {
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (elements[i].name == element_name) return ElementId{static_cast<std::uint32_t>(i)};
  }
  return {};
}

const char* to_string(Team t) {
  switch (t) {
    case Team::Yellow: return "yellow";
    case Team::Green: return "green";
    case Team::Common: return "common";
  }
  return "?";
}

const char* to_string(ElementType t) {
  switch (t) {
    case ElementType::Stand: return "stand";
    case ElementType::Cup: return "cup";
    case ElementType::Bulb: return "bulb";
    case ElementType::Popcorn: return "popcorn";
    case ElementType::PopcornMachine: return "popcorn_machine";
    case ElementType::Clapperboard: return "clapperboard";
    case ElementType::Carpet: return "carpet";
  }
  return "?";
}

const char* to_string(ZoneRole r) {
  switch (r) {
    case ZoneRole::StartingArea: return "starting_area";
    case ZoneRole::Cinema: return "cinema";
    case ZoneRole::BuildingArea: return "building_area";
    case ZoneRole::Basket: return "basket";
    case ZoneRole::Stairway: return "stairway";
    case ZoneRole::Forbidden: return "forbidden";
  }
  return "?";
}

const char* to_string(MapKind k) { return k == MapKind::Field ? "field" : "grid"; }
const char* to_string(RuleSet r) { return r == RuleSet::Eurobot2015 ? "eurobot2015" : "thesis-grid"; }
const char* to_string(OpponentBehaviour b) { return b == OpponentBehaviour::Static ? "static" : "patrol"; }

Team opposite(Team t) {
  if (t == Team::Yellow) return Team::Green;
  if (t == Team::Green) return Team::Yellow;
  return Team::Common;
}

Shape footprint(const Element& e) {
  const Vec2 c = e.position_mm;
  switch (e.type) {
    case ElementType::Stand: return Disc{c, 30.0};
    case ElementType::Cup: return Disc{c, 47.5};
    case ElementType::Bulb: return Disc{c, 32.5};
    case ElementType::Popcorn: return Disc{c, 20.0};
    case ElementType::PopcornMachine: return Rect{{c.x - 35.0, c.y - 35.0}, {c.x + 35.0, c.y + 35.0}};
    case ElementType::Clapperboard: return Rect{{c.x - 80.0, c.y - 15.0}, {c.x + 80.0, c.y + 15.0}};
    case ElementType::Carpet: return Rect{{c.x - 50.0, c.y - 175.0}, {c.x + 50.0, c.y + 175.0}};
  }
  return Disc{c, 1.0};
}

}  // namespace eurosim
