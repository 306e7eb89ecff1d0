// Hand-computed scores for each rule of both rule sets.
#include <gtest/gtest.h>

#include "tests/core/TestUtil.h"
#include "core/world/Scoring.h"

using namespace eurosim;

namespace {

class Eurobot2015Scoring : public ::testing::Test {
 protected:
  void SetUp() override {
    map = test::load_valid(test::maps_dir() + "/eurobot2015.json");
    board = initial_board(map);
  }
  ElementState& el(const std::string& name) {
    const ElementId id = map.find_element(name);
    EXPECT_TRUE(id.valid()) << name;
    return board.elements.at(id.index);
  }
  void stack(const std::vector<std::string>& bottom_to_top, int stack_id, Vec2 at) {
    for (std::size_t i = 0; i < bottom_to_top.size(); ++i) {
      ElementState& s = el(bottom_to_top[i]);
      s.position_mm = at;
      s.stack = stack_id;
      s.level = static_cast<int>(i);
    }
  }
  ScoreBreakdown yellow() const { return score_eurobot2015(map, board, Team::Yellow); }
  ScoreBreakdown green() const { return score_eurobot2015(map, board, Team::Green); }

  Map map;
  BoardState board;
};

}  // namespace

TEST_F(Eurobot2015Scoring, InitialBoardScoresOnlyTheNonForfeitBonus) {
  EXPECT_EQ(yellow().total, 5);
  EXPECT_EQ(yellow().bonus, 5);
  EXPECT_EQ(green().total, 5);
}

TEST_F(Eurobot2015Scoring, StandsScoreTwoInOwnOrCommonBuildingAreas) {
  el("stand.yellow.1").position_mm = {200, 1000};   // own starting area
  el("stand.yellow.2").position_mm = {300, 900};    // own starting area
  el("stand.yellow.3").position_mm = {1500, 1900};  // common building area
  el("stand.yellow.4").position_mm = {2800, 1000};  // green's starting area: not a building area of yellow
  el("stand.yellow.5").position_mm = {300, 1100};
  el("stand.yellow.5").upright = false;             // knocked over: nothing
  el("stand.yellow.6").position_mm = {320, 1000};
  el("stand.yellow.6").held_by = "main";            // still held at the end: nothing
  el("stand.green.1").position_mm = {150, 1000};    // opponent's stand in our area scores for nobody
  EXPECT_EQ(yellow().stands, 3 * 2);
  EXPECT_EQ(green().stands, 0);
  EXPECT_EQ(yellow().total, 6 + 5);
}

TEST_F(Eurobot2015Scoring, SpotlightAddsThreePerStandAndOnlyTheBestPerStartingAreaCounts) {
  stack({"stand.yellow.1", "stand.yellow.2", "stand.yellow.3", "bulb.1"}, 1, {200, 1000});
  stack({"stand.yellow.4", "bulb.2"}, 2, {300, 1150});                       // smaller spotlight, same area
  stack({"stand.yellow.5", "stand.yellow.6", "bulb.3"}, 3, {1400, 1900});    // common zone: counts as well
  stack({"stand.yellow.7", "stand.yellow.8"}, 4, {1700, 1880});              // no bulb on top: no spotlight
  const ScoreBreakdown s = yellow();
  EXPECT_EQ(s.stands, 8 * 2);
  EXPECT_EQ(s.spotlights, 3 * 3 + 2 * 3);  // best of the starting area (3 stands) + the common one (2)
  EXPECT_EQ(s.total, 16 + 15 + 5);
}

TEST_F(Eurobot2015Scoring, SpotlightWithAKnockedStandDoesNotCount) {
  stack({"stand.yellow.1", "stand.yellow.2", "bulb.1"}, 1, {200, 1000});
  el("stand.yellow.2").upright = false;
  EXPECT_EQ(yellow().spotlights, 0);
  EXPECT_EQ(yellow().stands, 2);
}

TEST_F(Eurobot2015Scoring, ClapperboardsScoreFiveForTheirOwner) {
  el("clapperboard.yellow.1").closed = true;
  el("clapperboard.yellow.2").closed = true;
  el("clapperboard.green.3").closed = true;  // closed by yellow or not: the points go to green
  EXPECT_EQ(yellow().clapperboards, 10);
  EXPECT_EQ(green().clapperboards, 5);
}

TEST_F(Eurobot2015Scoring, PopcornCountsTheFullestCupPerCinemaPlusTheBasket) {
  el("cup.1").position_mm = {200, 1000};   // yellow start (a yellow cinema), 4 popcorn
  el("cup.2").position_mm = {300, 850};    // same cinema, fuller
  el("cup.2").popcorn = 6;
  el("cup.3").position_mm = {2800, 600};   // cinema.yellow.back, 3 popcorn
  el("cup.3").popcorn = 3;
  el("cup.4").position_mm = {2800, 1400};  // cinema.yellow.front but knocked over
  el("cup.4").upright = false;
  el("cup.5").position_mm = {2800, 1450};  // same cinema, held by a robot
  el("cup.5").held_by = "main";
  board.team(Team::Yellow).popcorn_in_basket = 5;
  EXPECT_EQ(yellow().popcorn, 6 + 3 + 5);
  EXPECT_EQ(green().popcorn, 0);
}

TEST_F(Eurobot2015Scoring, CarpetsScorePerStepWithAFullWalkwayBonus) {
  ElementState& c1 = el("carpet.yellow.1");
  c1.held_by.clear();
  c1.walkway = 0;  // walkway.yellow.1
  c1.steps_covered = 4;
  ElementState& c2 = el("carpet.yellow.2");
  c2.held_by.clear();
  c2.walkway = 1;  // walkway.yellow.2
  c2.steps_covered = 2;
  EXPECT_EQ(yellow().carpets, (4 * 2 + 4) + 2 * 2);
  c2.walkway = 2;  // walkway.green.1: not ours
  EXPECT_EQ(yellow().carpets, 12);
  c1.held_by = "main";  // never laid
  EXPECT_EQ(yellow().carpets, 0);
}

TEST_F(Eurobot2015Scoring, ClimbingPenaltiesForfeitAndTheFloorAtZero) {
  board.team(Team::Yellow).robots_on_stairs = 1;
  EXPECT_EQ(yellow().climbing, 15);
  EXPECT_EQ(yellow().total, 20);
  board.team(Team::Yellow).penalties = 1;
  EXPECT_EQ(yellow().total, 10);
  board.team(Team::Yellow).robots_on_stairs = 0;
  board.team(Team::Yellow).penalties = 2;
  EXPECT_EQ(yellow().penalties, -20);
  EXPECT_EQ(yellow().total, 0);  // 5 - 20 floored
  board.team(Team::Green).forfeit = true;
  EXPECT_EQ(green().bonus, 0);
  EXPECT_EQ(green().total, 0);
}

TEST_F(Eurobot2015Scoring, MaximumOnTheRealFieldIsTheSumOfEveryCategory) {
  const ScoreBreakdown m = max_score_eurobot2015(map, Team::Yellow);
  EXPECT_EQ(m.stands, 16);
  EXPECT_EQ(m.spotlights, 24);
  EXPECT_EQ(m.clapperboards, 15);
  EXPECT_EQ(m.popcorn, 40);
  EXPECT_EQ(m.carpets, 24);
  EXPECT_EQ(m.climbing, 15);
  EXPECT_EQ(m.total, 139);
  EXPECT_EQ(max_score_eurobot2015(map, Team::Green).total, 139);
}

TEST(ThesisScoring, GameScoreAndPerformanceFollowEquations51And52) {
  const GridOutcome o{5, 6, 40};
  EXPECT_DOUBLE_EQ(game_score(o), 150.0);
  EXPECT_DOUBLE_EQ(performance(o), 150.0 + 60.0 - 20.0);
  EXPECT_DOUBLE_EQ(performance({0, 3, 7}), 30.0 - 3.5);  // picked but never delivered
  EXPECT_DOUBLE_EQ(game_score({0, 3, 7}), 0.0);
}

TEST(ThesisScoring, GridUpperBound) {
  const Map m = test::load_valid(test::data_dir() + "/tiny_grid.json");
  const GridScoreBound b = max_score_grid(m.grid);
  EXPECT_DOUBLE_EQ(b.game_score, 60.0);                 // 2 boxes into 1 stand of capacity 5
  EXPECT_DOUBLE_EQ(b.performance, 60 + 20 - 0.5 * 3);  // 2 picks + 1 delivery, one update each at best
}
