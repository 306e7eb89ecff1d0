#pragma once
// Comparing replayed boards and scores, shared by the replay tests (a match record against the engine) and the
// loopback test (a live recording of `sim --robot --telemetry` against the match's own record).
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "core/telemetry/Telemetry.h"
#include "core/world/BoardState.h"
#include "core/world/Map.h"
#include "core/world/TeamFrame.h"

namespace eurosim::test {

/// The engine's board (played on `frame`'s map, under the table's names) as the table's: elements in the
/// table's order, positions in table coordinates, the teams' states under the table's colours.
inline BoardState table_board(const Map& table, const OwnFrame& frame, const BoardState& engine) {
  BoardState out = engine;
  if (frame.mirrored) std::swap(out.teams[0], out.teams[1]);
  for (std::size_t k = 0; k < engine.elements.size() && k < frame.map.elements.size(); ++k) {
    const std::string& name = frame.map.elements[k].name;
    const auto i = static_cast<std::size_t>(
        std::find_if(table.elements.begin(), table.elements.end(), [&](const Element& e) { return e.name == name; }) -
        table.elements.begin());
    EXPECT_LT(i, table.elements.size()) << name;
    if (i >= out.elements.size()) continue;
    out.elements[i] = engine.elements[k];
    out.elements[i].position_mm = frame.point(engine.elements[k].position_mm);
  }
  return out;
}

/// Expects every element of `got` to be `want`'s (both on `table`): holder, clapperboard, popcorn, stack and
/// level, carpet steps, and the position of those on the table. The number of elements `want` has held.
inline int expect_same_elements(const Map& table, const BoardState& got, const BoardState& want, const std::string& where) {
  EXPECT_EQ(got.elements.size(), want.elements.size()) << where;
  int held = 0;
  for (std::size_t i = 0; i < got.elements.size() && i < want.elements.size(); ++i) {
    const ElementState& g = got.elements[i];
    const ElementState& w = want.elements[i];
    const std::string at = where + " " + table.elements[i].name;
    EXPECT_EQ(g.held_by, w.held_by) << at;
    EXPECT_EQ(g.closed, w.closed) << at;
    EXPECT_EQ(g.popcorn, w.popcorn) << at;
    EXPECT_EQ(g.stack, w.stack) << at;
    EXPECT_EQ(g.level, w.level) << at;
    EXPECT_EQ(g.steps_covered, w.steps_covered) << at;
    if (!w.on_table()) {
      ++held;
      continue;
    }
    EXPECT_NEAR(g.position_mm.x, w.position_mm.x, 1e-6) << at;
    EXPECT_NEAR(g.position_mm.y, w.position_mm.y, 1e-6) << at;
  }
  return held;
}

/// Expects a team's score per rule (the score topic) to be `want`, rule by rule.
inline void expect_same_score(const std::optional<telemetry::ScoreMsg>& got, const telemetry::ScoreMsg& want,
                              const std::string& where) {
  ASSERT_TRUE(got.has_value()) << where << ": no score message of " << want.team;
  EXPECT_EQ(got->team, want.team) << where;
  EXPECT_EQ(got->stands, want.stands) << where << " stands";
  EXPECT_EQ(got->spotlights, want.spotlights) << where << " spotlights";
  EXPECT_EQ(got->clapperboards, want.clapperboards) << where << " clapperboards";
  EXPECT_EQ(got->popcorn, want.popcorn) << where << " popcorn";
  EXPECT_EQ(got->carpets, want.carpets) << where << " carpets";
  EXPECT_EQ(got->climbing, want.climbing) << where << " climbing";
  EXPECT_EQ(got->bonus, want.bonus) << where << " bonus";
  EXPECT_EQ(got->penalties, want.penalties) << where << " penalties";
  EXPECT_EQ(got->total, want.total) << where << " total";
}

}  // namespace eurosim::test
