#pragma once
/// Scoring of final board states: the Eurobot 2015 rules for the field, and the thesis's game score (Gs,
/// eq. 5.2) and performance (Pf, eq. 5.1) for the grid experiment. Pure functions, no hidden state.
#include <string>
#include <vector>

#include "core/world/BoardState.h"
#include "core/world/Map.h"

namespace eurosim {

/// One team's Eurobot 2015 score, category by category. `total` applies penalties and the floor at 0.
struct ScoreBreakdown {
  int stands = 0;          ///< 2 per own upright stand in a building area
  int spotlights = 0;      ///< 3 per own stand in a spotlight (stack topped by a bulb)
  int clapperboards = 0;   ///< 5 per own clapperboard closed
  int popcorn = 0;         ///< fullest cup per own cinema, plus the own basket
  int carpets = 0;         ///< 2 per covered step of an own walkway, +4 per walkway fully covered
  int climbing = 0;        ///< 15 when a robot of the team stands on top of its own stairway
  int bonus = 0;           ///< 5 when the team is not scratched
  int penalties = 0;       ///< -10 per penalty (negative)
  int total = 0;           ///< sum, floored at 0

  /// (category name, points) in display order, for tables and the GUI's score breakdown.
  std::vector<std::pair<std::string, int>> rows() const;
};

/// Eurobot 2015 score of `team` for `board` on `map`. Interpretation notes in docs/rules.md.
ScoreBreakdown score_eurobot2015(const Map& map, const BoardState& board, Team team);

/// Upper bound of `score_eurobot2015` over every board reachable on this map: what the rules allow at most
/// with the elements the map provides.
ScoreBreakdown max_score_eurobot2015(const Map& map, Team team);

/// Outcome of a grid episode (the thesis's experiment).
struct GridOutcome {
  int delivered = 0;  ///< boxes released into stands (Σ Sb)
  int picked = 0;     ///< boxes picked up from the board (B)
  int updates = 0;    ///< updates the episode lasted (s)
};

/// Gs = 30 · Σ Sb (eq. 5.2): only delivered boxes count, no step penalty.
double game_score(const GridOutcome& o);
/// Pf = 30 · Σ Sb + 10 · B − 0.5 · s (eq. 5.1).
double performance(const GridOutcome& o);

/// Upper bounds of Gs and Pf on a grid map: every box delivered within the capacity of the stands, with the
/// fewest updates any plan could take (one pick per box, one delivery per load, each at least one update).
struct GridScoreBound {
  double game_score = 0.0;
  double performance = 0.0;
};
GridScoreBound max_score_grid(const GridSpec& grid);

}  // namespace eurosim
