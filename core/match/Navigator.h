#pragma once
/// What the match engine needs from path planning: a collision-free path for our robot's footprint between
/// two points, the nearest point the robot's centre may occupy, the game elements still lying on the table
/// as obstacles, and the opponent as a dynamic obstacle. Implemented on the NavMesh (NavMeshNavigator.h);
/// tests may supply their own.
#include <optional>
#include <vector>

#include "core/world/BoardState.h"
#include "core/world/Geometry.h"

namespace eurosim::match {

struct NavPath {
  bool found = false;
  std::vector<Vec2> waypoints;  ///< after the start, ending at the goal
  double length_mm = 0.0;
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  /// A path from `from` to `to` avoiding static obstacles and, when set, the opponent.
  virtual NavPath path(Vec2 from, Vec2 to) = 0;
  /// The free point nearest to `p` (p itself when free).
  virtual Vec2 nearest_free(Vec2 p) = 0;
  /// Adds (or with nullopt removes) the opponent as a disc to avoid; the margin is the navigator's.
  virtual void set_opponent(std::optional<Disc> opponent) = 0;
  /// Stops avoiding the game elements that have left their place on the table (picked, stacked, placed);
  /// they never come back as obstacles. Returns, as discs, where space was freed: each such element's
  /// footprint grown by the clearance paths keep: a path that stays outside all of them never touched the
  /// space those elements blocked (it may still miss a shortcut through it).
  virtual std::vector<Disc> sync_elements(const BoardState& board) = 0;
};

}  // namespace eurosim::match
