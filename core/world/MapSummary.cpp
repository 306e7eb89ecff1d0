#include "core/world/MapSummary.h"

#include <iomanip>
#include <sstream>

#include "core/common/JsonReader.h"

namespace eurosim {
namespace {

std::string pose_text(const Pose& p) {
  return "(" + format_number(p.position_mm.x) + ", " + format_number(p.position_mm.y) + ")";
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

void field_report(const MapSummary& s, std::ostringstream& out) {
  out << "\nElements          yellow   green  common   total\n";
  for (int t = 0; t < kElementTypeCount; ++t) {
    const auto type = static_cast<ElementType>(t);
    if (s.elements(type) == 0) continue;
    out << pad(to_string(type), 16);
    for (Team team : {Team::Yellow, Team::Green, Team::Common}) out << std::setw(8) << s.elements(type, team);
    out << std::setw(8) << s.elements(type) << "\n";
  }
  out << "\nZones by role\n";
  for (int r = 0; r < kZoneRoleCount; ++r) {
    out << "  " << pad(to_string(static_cast<ZoneRole>(r)), 16) << s.zone_counts[static_cast<std::size_t>(r)] << "\n";
  }
  out << "\nZones\n";
  for (const std::string& z : s.zone_lines) out << "  " << z << "\n";
  out << "\nObstacles: ";
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) out << (i ? ", " : "") << s.obstacles[i];
  out << (s.obstacles.empty() ? "none\n" : "\n");
  out << "Robots:    ";
  for (std::size_t i = 0; i < s.robots.size(); ++i) out << (i ? "; " : "") << s.robots[i];
  out << "\nOpponent:  " << (s.opponent.empty() ? "none" : s.opponent) << "\n";
  out << "\nMaximum score the rules allow   yellow   green\n";
  const auto y = s.max_score[0].rows();
  const auto g = s.max_score[1].rows();
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i].first == "penalties") continue;
    out << "  " << pad(y[i].first, 30) << std::setw(6) << y[i].second << std::setw(8) << g[i].second << "\n";
  }
}

void grid_report(const MapSummary& s, std::ostringstream& out) {
  const GridSpec& g = s.grid;
  out << "\n  " << pad("size", 22) << g.width_cells << " x " << g.height_cells << " cells\n";
  out << "  " << pad("blocked cells", 22) << g.blocked.size() << "\n";
  out << "  " << pad("boxes", 22) << g.boxes.size() << "\n";
  out << "  " << pad("stands", 22) << g.stands.size() << "\n";
  out << "  " << pad("capacity", 22) << g.capacity << " boxes\n";
  out << "  " << pad("start cell", 22) << "(" << g.start.x << ", " << g.start.y << ")\n";
  if (g.carried_boxes > 0) out << "  " << pad("carried at start", 22) << g.carried_boxes << "\n";
  out << "  " << pad("time limit", 22)
      << (g.time_limit_updates ? std::to_string(*g.time_limit_updates) + " updates" : std::string("none")) << "\n";
  if (g.opponent) {
    out << "  " << pad("opponent", 22) << "(" << g.opponent->cell.x << ", " << g.opponent->cell.y << "), threat distance "
        << g.opponent->threat_distance_cells << "\n";
  } else {
    out << "  " << pad("opponent", 22) << "none\n";
  }
  out << "\nMaximum score the rules allow (upper bounds)\n";
  out << "  " << pad("game score Gs", 22) << format_number(s.grid_bound.game_score) << "\n";
  out << "  " << pad("performance Pf", 22) << format_number(s.grid_bound.performance) << "\n";
}

}  // namespace

int MapSummary::elements(ElementType t) const {
  const auto& row = element_counts[static_cast<std::size_t>(t)];
  return row[0] + row[1] + row[2];
}

int MapSummary::elements(ElementType t, Team team) const {
  return element_counts[static_cast<std::size_t>(t)][static_cast<std::size_t>(team)];
}

MapSummary summarize_map(const Map& map) {
  MapSummary s;
  s.name = map.name;
  s.kind = map.kind;
  s.rules = map.rules;
  if (map.kind == MapKind::Grid) {
    s.grid_bound = max_score_grid(map.grid);
    s.grid = map.grid;
    return s;
  }
  for (const Element& e : map.elements) {
    ++s.element_counts[static_cast<std::size_t>(e.type)][static_cast<std::size_t>(e.team)];
  }
  s.total_elements = static_cast<int>(map.elements.size());
  for (const Zone& z : map.zones) {
    for (ZoneRole r : z.roles) ++s.zone_counts[static_cast<std::size_t>(r)];
    std::string line = z.name + " (" + to_string(z.team) + "): ";
    for (std::size_t i = 0; i < z.roles.size(); ++i) line += (i ? ", " : "") + std::string(to_string(z.roles[i]));
    if (z.forbidden_to) line += std::string("; forbidden to ") + to_string(*z.forbidden_to);
    s.zone_lines.push_back(line);
    // A zone forbidden to a team counts as a forbidden area even when it has no explicit "forbidden" role.
    if (z.forbidden_to && !z.has_role(ZoneRole::Forbidden)) ++s.zone_counts[static_cast<std::size_t>(ZoneRole::Forbidden)];
  }
  for (const Obstacle& o : map.obstacles) s.obstacles.push_back(o.name);
  for (const RobotSpec& r : map.robots) {
    const RobotCapabilities& c = r.capabilities;
    std::string can = "stacks of " + std::to_string(c.stand_capacity) + " stands";
    if (c.bulb) can += ", the bulb";
    if (c.cups > 0) can += ", a cup (" + std::to_string(c.cup_capacity_popcorn) + " popcorn)";
    if (c.popcorn && c.cups > 0) can += ", popcorn machines and basket";
    if (c.clapper_arm) can += ", clapperboards";
    if (c.carpets > 0) can += ", " + std::to_string(c.carpets) + " carpets";
    if (c.climb) can += ", climbing";
    s.robots.push_back(r.name + " (" + to_string(r.team) + ") at " + pose_text(r.start) + ", r " +
                       format_number(r.radius_mm) + " mm; can do " + can);
  }
  if (map.opponent) {
    const OpponentSpec& o = *map.opponent;
    s.opponent = o.name + " (" + to_string(o.team) + ", " + to_string(o.behaviour) + ") at " + pose_text(o.start);
  }
  s.max_score = {max_score_eurobot2015(map, Team::Yellow), max_score_eurobot2015(map, Team::Green)};
  return s;
}

std::string format_summary(const MapSummary& s) {
  std::ostringstream out;
  out << "Map " << s.name << " (" << to_string(s.kind) << ", rules " << to_string(s.rules) << ")\n";
  if (s.kind == MapKind::Field) {
    field_report(s, out);
  } else {
    grid_report(s, out);
  }
  return out.str();
}

}  // namespace eurosim
