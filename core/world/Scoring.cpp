#include "core/world/Scoring.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace eurosim {
namespace {

constexpr int kStandPoints = 2;
constexpr int kSpotlightPointsPerStand = 3;
constexpr int kClapperboardPoints = 5;
constexpr int kCarpetStepPoints = 2;
constexpr int kCarpetFullBonus = 4;
constexpr int kStepsPerWalkway = 4;
constexpr int kClimbPoints = 15;
constexpr int kNotForfeitBonus = 5;
constexpr int kPenaltyPoints = 10;

/// Building areas where `team`'s stands score: its own (starting area) and the common ones.
std::vector<const Zone*> building_areas(const Map& map, Team team) {
  std::vector<const Zone*> out;
  for (const Zone& z : map.zones) {
    if (z.has_role(ZoneRole::BuildingArea) && (z.team == team || z.team == Team::Common)) out.push_back(&z);
  }
  return out;
}

const Zone* zone_at(const std::vector<const Zone*>& zones, Vec2 p) {
  for (const Zone* z : zones) {
    if (z->contains(p)) return z;
  }
  return nullptr;
}

bool scores_on_table(const Map& map, const BoardState& board, std::size_t i, ElementType type, Team team) {
  const Element& e = map.elements[i];
  const ElementState& s = board.elements[i];
  return e.type == type && e.team == team && s.on_table() && s.upright;
}

int stand_points(const Map& map, const BoardState& board, Team team) {
  const auto areas = building_areas(map, team);
  int points = 0;
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    if (scores_on_table(map, board, i, ElementType::Stand, team) && zone_at(areas, board.elements[i].position_mm)) {
      points += kStandPoints;
    }
  }
  return points;
}

/// A spotlight is a stack whose top is a bulb; it earns 3 per level holding one of the team's stands, if it
/// stands in one of the team's building areas. Only the best spotlight of each starting area counts.
int spotlight_points(const Map& map, const BoardState& board, Team team) {
  struct StackInfo {
    int top_level = -1;
    bool top_is_bulb = false;
    bool broken = false;  // a held or knocked element in a stack breaks it
    std::set<int> team_levels;
    Vec2 base;
  };
  std::map<int, StackInfo> stacks;
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const ElementState& s = board.elements[i];
    if (s.stack < 0) continue;
    StackInfo& st = stacks[s.stack];
    const Element& e = map.elements[i];
    if (!s.on_table() || !s.upright) st.broken = true;
    if (s.level == 0) st.base = s.position_mm;
    if (s.level > st.top_level) {
      st.top_level = s.level;
      st.top_is_bulb = e.type == ElementType::Bulb;
    }
    if (e.type == ElementType::Stand && e.team == team) st.team_levels.insert(s.level);
  }
  const auto areas = building_areas(map, team);
  std::map<const Zone*, int> best_per_start_area;
  int common = 0;
  for (const auto& [id, st] : stacks) {
    if (st.broken || !st.top_is_bulb || st.team_levels.empty()) continue;
    const Zone* z = zone_at(areas, st.base);
    if (z == nullptr) continue;
    const int bonus = kSpotlightPointsPerStand * static_cast<int>(st.team_levels.size());
    if (z->has_role(ZoneRole::StartingArea)) {
      int& best = best_per_start_area[z];
      best = std::max(best, bonus);
    } else {
      common += bonus;
    }
  }
  for (const auto& [zone, bonus] : best_per_start_area) common += bonus;
  return common;
}

int clapperboard_points(const Map& map, const BoardState& board, Team team) {
  int points = 0;
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    if (e.type == ElementType::Clapperboard && e.team == team && board.elements[i].closed) points += kClapperboardPoints;
  }
  return points;
}

int popcorn_points(const Map& map, const BoardState& board, Team team) {
  int points = board.team(team).popcorn_in_basket;
  for (const Zone& z : map.zones) {
    if (!z.has_role(ZoneRole::Cinema) || z.team != team) continue;
    int fullest = 0;
    for (std::size_t i = 0; i < map.elements.size(); ++i) {
      const ElementState& s = board.elements[i];
      if (map.elements[i].type == ElementType::Cup && s.on_table() && s.upright && z.contains(s.position_mm)) {
        fullest = std::max(fullest, s.popcorn);
      }
    }
    points += fullest;
  }
  return points;
}

std::vector<std::size_t> stairway_zones(const Map& map) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < map.zones.size(); ++i) {
    if (map.zones[i].has_role(ZoneRole::Stairway)) out.push_back(i);
  }
  return out;
}

int carpet_points(const Map& map, const BoardState& board, Team team) {
  const auto walkways = stairway_zones(map);
  std::map<int, int> steps;  // walkway -> most steps covered by one of the team's carpets
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const ElementState& s = board.elements[i];
    if (e.type != ElementType::Carpet || e.team != team || !s.on_table()) continue;
    if (s.walkway < 0 || static_cast<std::size_t>(s.walkway) >= walkways.size()) continue;
    if (map.zones[walkways[static_cast<std::size_t>(s.walkway)]].team != team) continue;
    int& best = steps[s.walkway];
    best = std::max(best, std::clamp(s.steps_covered, 0, kStepsPerWalkway));
  }
  int points = 0;
  for (const auto& [walkway, n] : steps) points += kCarpetStepPoints * n + (n == kStepsPerWalkway ? kCarpetFullBonus : 0);
  return points;
}

int total_of(ScoreBreakdown& s) {
  const int sum = s.stands + s.spotlights + s.clapperboards + s.popcorn + s.carpets + s.climbing + s.bonus + s.penalties;
  return std::max(0, sum);
}

int count(const Map& map, ElementType type, Team team) {
  return static_cast<int>(std::count_if(map.elements.begin(), map.elements.end(),
                                        [&](const Element& e) { return e.type == type && e.team == team; }));
}

}  // namespace

std::vector<std::pair<std::string, int>> ScoreBreakdown::rows() const {
  return {{"stands", stands},   {"spotlights", spotlights}, {"clapperboards", clapperboards},
          {"popcorn", popcorn}, {"carpets", carpets},       {"climbing", climbing},
          {"not forfeit", bonus}, {"penalties", penalties}, {"total", total}};
}

ScoreBreakdown score_eurobot2015(const Map& map, const BoardState& board, Team team) {
  ScoreBreakdown s;
  s.stands = stand_points(map, board, team);
  s.spotlights = spotlight_points(map, board, team);
  s.clapperboards = clapperboard_points(map, board, team);
  s.popcorn = popcorn_points(map, board, team);
  s.carpets = carpet_points(map, board, team);
  const TeamState& t = board.team(team);
  s.climbing = t.robots_on_stairs > 0 ? kClimbPoints : 0;
  s.bonus = t.forfeit ? 0 : kNotForfeitBonus;
  s.penalties = -kPenaltyPoints * t.penalties;
  s.total = total_of(s);
  return s;
}

ScoreBreakdown max_score_eurobot2015(const Map& map, Team team) {
  ScoreBreakdown s;
  const int stands = count(map, ElementType::Stand, team);
  const bool has_building_area = !building_areas(map, team).empty();
  const bool has_bulb = count(map, ElementType::Bulb, Team::Common) + count(map, ElementType::Bulb, team) > 0;
  s.stands = has_building_area ? kStandPoints * stands : 0;
  // One spotlight can hold all of a team's stands (one per level), so the bound needs a single bulb.
  s.spotlights = has_building_area && has_bulb ? kSpotlightPointsPerStand * stands : 0;
  s.clapperboards = kClapperboardPoints * count(map, ElementType::Clapperboard, team);
  int popcorn = 0;
  for (const Element& e : map.elements) popcorn += e.type == ElementType::Popcorn ? 1 : e.popcorn;
  const bool has_target = std::any_of(map.zones.begin(), map.zones.end(), [&](const Zone& z) {
    return z.team == team && (z.has_role(ZoneRole::Cinema) || z.has_role(ZoneRole::Basket));
  });
  s.popcorn = has_target ? popcorn : 0;
  int own_walkways = 0;
  for (std::size_t i : stairway_zones(map)) own_walkways += map.zones[i].team == team ? 1 : 0;
  const int carpets = std::min(count(map, ElementType::Carpet, team), own_walkways);
  s.carpets = carpets * (kCarpetStepPoints * kStepsPerWalkway + kCarpetFullBonus);
  s.climbing = own_walkways > 0 ? kClimbPoints : 0;
  s.bonus = kNotForfeitBonus;
  s.total = total_of(s);
  return s;
}

double game_score(const GridOutcome& o) { return 30.0 * o.delivered; }

double performance(const GridOutcome& o) { return 30.0 * o.delivered + 10.0 * o.picked - 0.5 * o.updates; }

GridScoreBound max_score_grid(const GridSpec& grid) {
  const int on_board = static_cast<int>(grid.boxes.size());
  const int total = on_board + grid.carried_boxes;
  const int deliverable = std::min(total, grid.capacity * static_cast<int>(grid.stands.size()));
  const int deliveries = deliverable == 0 ? 0 : (deliverable + grid.capacity - 1) / grid.capacity;
  GridScoreBound b;
  b.game_score = game_score({deliverable, 0, 0});
  // Every pick is worth +10 − 0.5 per update ≥ 0, so the bound picks every box, each in one update.
  b.performance = performance({deliverable, on_board, on_board + deliveries});
  return b;
}

}  // namespace eurosim
