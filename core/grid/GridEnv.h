#pragma once
/// The thesis's grid experiment (DESIGN.md, "The thesis's grid experiment"): GOAP-level decisions PickBox(b)
/// and Deliver(s) on a 4-connected grid, one cell per update. Shortest paths come from distance fields
/// computed once per map, so a decision costs a table look-up, not a search.
#include <cstdint>
#include <vector>

#include "core/world/Map.h"
#include "core/world/Scoring.h"

namespace eurosim::grid {

struct GridAction {
  enum class Kind : std::uint8_t { PickBox, Deliver };
  Kind kind = Kind::PickBox;
  int target = 0;  ///< box index (PickBox) or stand index (Deliver) into the map's lists
  friend bool operator==(GridAction a, GridAction b) { return a.kind == b.kind && a.target == b.target; }
};

/// Reward shaping of the experiment variants, on top of the change of Pf that every action earns.
struct GridRewardConfig {
  double crash_penalty = -100.0;     ///< added when PickBox ends in a crash with the opponent [Limit: <= 0]
  double full_stand_bonus = 0.0;     ///< the thesis's "bonus" variants: added per delivery of a full load
};

/// Everything that changes during an episode. Small and copyable: planners and solvers branch on copies.
struct GridState {
  Cell robot;
  std::vector<std::uint8_t> box_available;  ///< per box: still on the board
  std::vector<std::uint8_t> stand_open;     ///< per stand: not yet delivered to
  int carried = 0;
  int updates = 0;
  GridOutcome outcome;                      ///< delivered, picked, updates so far (for Gs and Pf)
  bool crashed = false;
  bool timed_out = false;
};

struct StepResult {
  double reward = 0.0;   ///< change of Pf plus the variant's penalty or bonus
  int duration = 0;      ///< updates the action took (path length + 1, or what was left before the limit)
  bool done = false;     ///< the episode ended with this action
};

class GridEnv {
 public:
  /// `grid` must be valid (MapValidation): every box and stand reachable from the start.
  explicit GridEnv(const GridSpec& grid, GridRewardConfig rewards = {});

  GridState initial_state() const;
  /// Makes `s` the initial state, reusing its storage (a training episode's start without allocating).
  void reset(GridState& s) const;

  /// Actions whose preconditions hold: PickBox for available boxes while below capacity, Deliver to open
  /// stands while carrying. Appends to `out` after clearing it.
  void legal_actions(const GridState& s, std::vector<GridAction>& out) const;

  /// True when no action is legal, the time limit is reached, or the robot crashed.
  bool is_terminal(const GridState& s) const;

  /// Updates the action takes from `s`: shortest-path length to its target plus one for the pick or drop.
  int duration(const GridState& s, GridAction a) const {
    return (a.kind == GridAction::Kind::PickBox ? box_distance(a.target, s.robot) : stand_distance(a.target, s.robot)) + 1;
  }

  /// True when PickBox(b) is within the opponent's threat distance (Manhattan) and so ends in a crash.
  bool is_threatened(int box) const;

  /// Applies a legal action. Past the time limit the action is cut short: the robot spends the updates
  /// that were left and the episode ends with the action undone (boxes carried then score nothing in Gs).
  StepResult step(GridState& s, GridAction a) const;

  /// Shortest-path length in moves between two cells (-1 when unreachable); `to` must be a box or stand.
  int box_distance(int box, Cell from) const { return box_dist_[box][index(from)]; }
  int stand_distance(int stand, Cell from) const { return stand_dist_[stand][index(from)]; }

  const GridSpec& spec() const { return grid_; }
  const GridRewardConfig& rewards() const { return rewards_; }

 private:
  std::size_t index(Cell c) const { return static_cast<std::size_t>(c.y) * grid_.width_cells + c.x; }

  GridSpec grid_;
  GridRewardConfig rewards_;
  std::vector<std::vector<int>> box_dist_;    // per box: distance field over all cells
  std::vector<std::vector<int>> stand_dist_;  // per stand: distance field over all cells
  std::vector<std::uint8_t> threatened_;      // per box
};

}  // namespace eurosim::grid
