#include "core/goap/Domain.h"

#include <algorithm>
#include <cmath>

namespace eurosim::goap {

bool operator==(const WorldState& a, const WorldState& b) {
  return a.robot == b.robot && a.heading_rad == b.heading_rad && a.location == b.location && a.time == b.time && a.carried == b.carried &&
         a.carried_cups == b.carried_cups && a.carried_popcorn == b.carried_popcorn && a.box_available == b.box_available && a.depot_open == b.depot_open &&
         a.cup_available == b.cup_available && a.clapper_open == b.clapper_open && a.picked == b.picked &&
         a.delivered == b.delivered && a.score == b.score && a.crashed == b.crashed && a.timed_out == b.timed_out &&
         a.carried_bulb == b.carried_bulb && a.bulb_available == b.bulb_available &&
         a.machine_popcorn == b.machine_popcorn && a.walkway_open == b.walkway_open &&
         a.carpets_left == b.carpets_left && a.drops == b.drops && a.spotlight_points == b.spotlight_points &&
         a.climbed == b.climbed;
}

std::uint64_t configuration_hash(const WorldState& s) {
  // Word by word: a multiply and a shift per value (the planner and the solver hash every state they make).
  std::uint64_t h = 14695981039346656037ULL;
  const auto mix = [&h](std::uint64_t v) {
    h = (h ^ v) * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 29;
  };
  const auto flags = [&](const std::vector<std::uint8_t>& v) {
    std::uint64_t word = 0;
    std::size_t n = 0;
    for (std::uint8_t f : v) {
      word = (word << 8) | f;
      if (++n % 8 == 0) mix(word), word = 0;
    }
    mix(word);
    mix(0x7C00 | v.size());
  };
  const auto ints = [&](const std::vector<int>& v) {
    for (int x : v) mix(static_cast<std::uint32_t>(x));
    mix(0x7D00 | v.size());
  };
  flags(s.box_available);
  flags(s.depot_open);
  flags(s.cup_available);
  flags(s.clapper_open);
  flags(s.bulb_available);
  flags(s.walkway_open);
  ints(s.machine_popcorn);
  ints(s.drops);
  ints(s.spotlight_points);
  for (long long w : {static_cast<long long>(s.location), static_cast<long long>(s.carried),
                      static_cast<long long>(s.carried_cups), static_cast<long long>(s.carried_popcorn),
                      static_cast<long long>(s.carried_bulb), static_cast<long long>(s.carpets_left),
                      static_cast<long long>(s.climbed), static_cast<long long>(s.crashed),
                      static_cast<long long>(s.timed_out), std::llround(s.robot.x * 1000),
                      std::llround(s.robot.y * 1000), std::llround(s.heading_rad * 1e6)}) {
    mix(static_cast<std::uint64_t>(w));
  }
  return h;
}

const char* to_string(ActionKind k) {
  switch (k) {
    case ActionKind::PickBox: return "PickBox";
    case ActionKind::DeliverGoods: return "DeliverGoods";
    case ActionKind::PickStand: return "PickStand";
    case ActionKind::PickBulb: return "PickBulb";
    case ActionKind::BuildSpotlight: return "BuildSpotlight";
    case ActionKind::PickCup: return "PickCup";
    case ActionKind::CollectPopcorn: return "CollectPopcorn";
    case ActionKind::DeliverCup: return "DeliverCup";
    case ActionKind::EmptyPopcorn: return "EmptyPopcorn";
    case ActionKind::FlipClapper: return "FlipClapper";
    case ActionKind::LayCarpet: return "LayCarpet";
    case ActionKind::Climb: return "Climb";
  }
  return "?";
}

const char* file_name(ActionKind k) {
  switch (k) {
    case ActionKind::PickBox: return "pick_box";
    case ActionKind::DeliverGoods: return "deliver";
    case ActionKind::PickStand: return "pick_stand";
    case ActionKind::PickBulb: return "pick_bulb";
    case ActionKind::BuildSpotlight: return "build_spotlight";
    case ActionKind::PickCup: return "pick_cup";
    case ActionKind::CollectPopcorn: return "collect_popcorn";
    case ActionKind::DeliverCup: return "deliver_cup";
    case ActionKind::EmptyPopcorn: return "empty_popcorn";
    case ActionKind::FlipClapper: return "flip_clapper";
    case ActionKind::LayCarpet: return "lay_carpet";
    case ActionKind::Climb: return "climb";
  }
  return "?";
}

const char* to_string(Goal::Kind k) {
  switch (k) {
    case Goal::Kind::EndOfMatch: return "EndOfMatch";
    case Goal::Kind::BuildTower: return "BuildTower";
    case Goal::Kind::DeliverPopcorn: return "DeliverPopcorn";
    case Goal::Kind::FlipClapperboards: return "FlipClapperboards";
    case Goal::Kind::LayCarpets: return "LayCarpets";
  }
  return "?";
}

bool Goal::satisfied(const Domain& d, const WorldState& start, const WorldState& s) const {
  switch (kind) {
    case Kind::EndOfMatch: return d.terminal(s);
    case Kind::BuildTower: return s.delivered > start.delivered && s.carried == 0;
    case Kind::DeliverPopcorn:  // a cup set down or emptied: none held, and one taken since (or held then)
      return s.carried_cups == 0 && (start.carried_cups > 0 || std::count(s.cup_available.begin(), s.cup_available.end(), 0) >
                                                                   std::count(start.cup_available.begin(), start.cup_available.end(), 0));
    case Kind::FlipClapperboards:
      return std::none_of(s.clapper_open.begin(), s.clapper_open.end(), [](std::uint8_t v) { return v != 0; });
    case Kind::LayCarpets:
      return s.carpets_left == 0 || std::none_of(s.walkway_open.begin(), s.walkway_open.end(), [](std::uint8_t v) { return v != 0; });
  }
  return false;
}

}  // namespace eurosim::goap
