#pragma once
/// The state of the board at one moment (usually the end of a match): where every element is and what each
/// team has achieved besides elements. Scoring (Scoring.h) is a pure function of this state.
#include <array>
#include <string>
#include <vector>

#include "core/world/Map.h"

namespace eurosim {

/// State of one element; parallel to `Map::elements` (same index as the element's ElementId).
struct ElementState {
  Vec2 position_mm;
  std::string held_by;       ///< robot holding it, empty when on the table; held elements score nothing
  bool upright = true;       ///< stands and cups: false once knocked over
  int popcorn = 0;           ///< cups and machines: popcorn inside
  bool closed = false;       ///< clapperboards: closed (flipped)
  int stack = -1;            ///< stands and bulbs: stack number when stacked (-1: not part of a stack)
  int level = 0;             ///< position in the stack, 0 = bottom
  int walkway = -1;          ///< carpets: index into the map's stairway zones it lies on (-1: none)
  int steps_covered = 0;     ///< carpets: steps of that walkway covered [Limit: 0..4]
  bool placed = false;       ///< put down on purpose by a robot (a delivered cup): no longer to be picked
  bool on_table() const { return held_by.empty(); }
};

/// What a team achieved that is not an element's position.
struct TeamState {
  int popcorn_in_basket = 0;   ///< [Limit: >= 0]
  int robots_on_stairs = 0;    ///< robots standing on top of the team's own stairway at the end
  int penalties = 0;           ///< referee penalties, -10 each
  bool forfeit = false;        ///< scratched: no non-forfeit bonus
};

struct BoardState {
  std::vector<ElementState> elements;
  std::array<TeamState, 2> teams;  ///< indexed by Team::Yellow, Team::Green
  TeamState& team(Team t) { return teams.at(static_cast<std::size_t>(t)); }
  const TeamState& team(Team t) const { return teams.at(static_cast<std::size_t>(t)); }
};

/// The board as the map sets it up before the match: elements at their positions, nothing scored yet.
BoardState initial_board(const Map& map);

}  // namespace eurosim
