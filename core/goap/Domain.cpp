#include "goap/Domain.h"

#include <algorithm>

namespace eurosim::goap {

bool operator==(const WorldState& a, const WorldState& b) {
  return a.robot == b.robot && a.heading_rad == b.heading_rad && a.location == b.location && a.time == b.time && a.carried == b.carried &&
         a.carried_cups == b.carried_cups && a.carried_popcorn == b.carried_popcorn && a.box_available == b.box_available && a.depot_open == b.depot_open &&
         a.cup_available == b.cup_available && a.clapper_open == b.clapper_open && a.picked == b.picked &&
         a.delivered == b.delivered && a.score == b.score && a.crashed == b.crashed && a.timed_out == b.timed_out;
}

const char* to_string(ActionKind k) {
  switch (k) {
    case ActionKind::PickBox: return "PickBox";
    case ActionKind::PickPopcorn: return "PickPopcorn";
    case ActionKind::DeliverGoods: return "DeliverGoods";
    case ActionKind::FlipClapper: return "FlipClapper";
  }
  return "?";
}

const char* to_string(Goal::Kind k) {
  switch (k) {
    case Goal::Kind::EndOfMatch: return "EndOfMatch";
    case Goal::Kind::BuildTower: return "BuildTower";
    case Goal::Kind::DeliverPopcorn: return "DeliverPopcorn";
    case Goal::Kind::FlipClapperboards: return "FlipClapperboards";
  }
  return "?";
}

bool Goal::satisfied(const Domain& d, const WorldState& start, const WorldState& s) const {
  switch (kind) {
    case Kind::EndOfMatch: return d.terminal(s);
    case Kind::BuildTower: return s.delivered > start.delivered && s.carried == 0;
    case Kind::DeliverPopcorn:
      return std::count(s.cup_available.begin(), s.cup_available.end(), 0) >
                 std::count(start.cup_available.begin(), start.cup_available.end(), 0) &&
             s.carried_cups == 0;
    case Kind::FlipClapperboards:
      return std::none_of(s.clapper_open.begin(), s.clapper_open.end(), [](std::uint8_t v) { return v != 0; });
  }
  return false;
}

}  // namespace eurosim::goap
