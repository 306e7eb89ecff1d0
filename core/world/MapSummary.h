#pragma once
/// What `eurosim map show` and the GUI's map panel report about a map: counts per element type and team,
/// zones per role, obstacles, robots and the most the rules allow on the map.
#include <array>
#include <string>
#include <vector>

#include "core/world/Map.h"
#include "core/world/Scoring.h"

namespace eurosim {

struct MapSummary {
  std::string name;
  MapKind kind = MapKind::Field;
  RuleSet rules = RuleSet::Eurobot2015;
  /// element_counts[type][team]
  std::array<std::array<int, 3>, kElementTypeCount> element_counts{};
  std::array<int, kZoneRoleCount> zone_counts{};
  std::vector<std::string> zone_lines;  ///< "start.yellow (yellow): starting_area, cinema; forbidden to green"
  std::vector<std::string> obstacles;
  std::vector<std::string> robots;      ///< "main (yellow) at (250, 1000), r 150 mm"
  std::string opponent;                 ///< empty when the map places none
  std::array<ScoreBreakdown, 2> max_score{};  ///< field maps, per team (yellow, green)
  GridScoreBound grid_bound;            ///< grid maps
  GridSpec grid;                        ///< grid maps: the layout itself
  int total_elements = 0;

  int elements(ElementType t) const;
  int elements(ElementType t, Team team) const;
  int zones(ZoneRole r) const { return zone_counts[static_cast<std::size_t>(r)]; }
};

MapSummary summarize_map(const Map& map);

/// Plain-text report with aligned columns, as printed by `eurosim map show`.
std::string format_summary(const MapSummary& s);

}  // namespace eurosim
