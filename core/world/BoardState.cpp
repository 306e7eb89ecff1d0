#include "core/world/BoardState.h"

namespace eurosim {

BoardState initial_board(const Map& map) {
  BoardState board;
  board.elements.reserve(map.elements.size());
  for (const Element& e : map.elements) {
    ElementState s;
    s.position_mm = e.position_mm;
    s.held_by = e.held_by;
    s.popcorn = e.popcorn;
    board.elements.push_back(s);
  }
  return board;
}

}  // namespace eurosim
