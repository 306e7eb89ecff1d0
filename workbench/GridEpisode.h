#pragma once
/// A grid map in the workbench: the greedy episode of the loaded policy, decision by decision, so that the
/// board shows a grid map with the same layers as a match (robot, path to the next target, route, trail).
#include <vector>

#include "core/grid/GridEnv.h"
#include "core/learn/PolicyFile.h"
#include "workbench/MatchSession.h"
#include "core/world/DrawSink.h"

namespace eurosim::workbench {

class GridEpisode {
 public:
  /// Plays `policy` greedily on `grid_map` (a valid grid map) with the policy's own rewards.
  GridEpisode(const Map& grid_map, const learn::Policy& policy);

  /// Decisions taken; states are indexed 0..decisions() (the start, then after each decision).
  std::size_t decisions() const { return actions_.size(); }
  const grid::GridState& state(std::size_t k) const { return states_.at(k); }
  grid::GridAction action(std::size_t k) const { return actions_.at(k); }
  /// The cell action `k` goes to (its box or stand).
  Cell target(std::size_t k) const;
  /// Game score and performance of the final state (thesis eq. 5.1, 5.2).
  double final_game_score() const;
  double final_performance() const;

  /// The grid at state `k`: the boxes still there, the robot at its cell, and the layers: path (to the next
  /// target), route (the targets after it), trails (the cells visited so far).
  void draw(std::size_t k, const MatchLayers& layers, DrawSink& sink) const;

 private:
  Map map_;
  std::vector<grid::GridAction> actions_;
  std::vector<grid::GridState> states_;
};

}  // namespace eurosim::workbench
