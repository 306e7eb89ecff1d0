#include <gtest/gtest.h>

#include "tests/core/TestUtil.h"
#include "core/world/MapFile.h"
#include "core/world/MapSummary.h"

using namespace eurosim;

namespace {
const std::string kEurobot = test::maps_dir() + "/eurobot2015.json";
}

TEST(MapFile, EurobotMapHasEveryElementOfTheRealField) {
  const MapSummary s = summarize_map(test::load_valid(kEurobot));
  EXPECT_EQ(s.elements(ElementType::Stand), 16);
  EXPECT_EQ(s.elements(ElementType::Stand, Team::Yellow), 8);
  EXPECT_EQ(s.elements(ElementType::Stand, Team::Green), 8);
  EXPECT_EQ(s.elements(ElementType::Cup), 5);
  EXPECT_EQ(s.elements(ElementType::Bulb), 4);
  EXPECT_EQ(s.elements(ElementType::Clapperboard, Team::Yellow), 3);
  EXPECT_EQ(s.elements(ElementType::Clapperboard, Team::Green), 3);
  EXPECT_EQ(s.elements(ElementType::PopcornMachine), 4);
  EXPECT_EQ(s.elements(ElementType::Carpet), 4);
  EXPECT_EQ(s.zones(ZoneRole::StartingArea), 2);
  EXPECT_EQ(s.zones(ZoneRole::Cinema), 6);
  EXPECT_EQ(s.zones(ZoneRole::BuildingArea), 3);  // two starting areas and the common zone
  EXPECT_EQ(s.zones(ZoneRole::Forbidden), 2);     // each starting area is forbidden to the other team
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0], "stairs");
}

TEST(MapFile, PopcornTotalsFortyAsInTheRules) {
  const Map m = test::load_valid(kEurobot);
  int popcorn = 0;
  for (const Element& e : m.elements) popcorn += e.popcorn;
  EXPECT_EQ(popcorn, 40);
}

TEST(MapFile, CommittedMapsAreInCanonicalFormByteForByte) {
  for (const std::string& path : {kEurobot}) {
    const std::string text = test::read_text(path);
    const Map m = test::load_valid(path);
    EXPECT_EQ(serialize_map(m), text) << path << " is not canonical; run eurosim map format " << path;
  }
}

TEST(MapFile, RoundTripIsExactForFieldAndGridMaps) {
  for (const std::string& path : {kEurobot, test::data_dir() + "/tiny_grid.json", test::data_dir() + "/tiny_field.json"}) {
    const Map m = test::load_valid(path);
    const std::string once = serialize_map(m);
    MapLoadResult again = parse_map(once);
    ASSERT_TRUE(again.ok()) << test::all_problems(again);
    EXPECT_EQ(serialize_map(*again.map), once) << path;
  }
}

TEST(MapFile, NonIntegralNumbersSurviveTheRoundTrip) {
  Map m = test::load_valid(test::data_dir() + "/tiny_field.json");
  m.elements[0].position_mm = {850.123456789012, 200.1};
  m.robots[0].start.theta_rad = 0.1 + 0.2;  // not exactly representable: must come back bit-identical
  MapLoadResult r = parse_map(serialize_map(m));
  ASSERT_TRUE(r.ok()) << test::all_problems(r);
  EXPECT_EQ(r.map->elements[0].position_mm.x, 850.123456789012);
  EXPECT_EQ(r.map->robots[0].start.theta_rad, 0.1 + 0.2);
}

TEST(MapFile, GridMapFieldsAreRead) {
  const Map m = test::load_valid(test::data_dir() + "/tiny_grid.json");
  EXPECT_EQ(m.kind, MapKind::Grid);
  EXPECT_EQ(m.rules, RuleSet::ThesisGrid);
  EXPECT_EQ(m.grid.width_cells, 10);
  ASSERT_EQ(m.grid.boxes.size(), 2u);
  EXPECT_EQ(m.grid.boxes[1], (Cell{7, 2}));
  ASSERT_EQ(m.grid.blocked.size(), 1u);
  EXPECT_FALSE(m.grid.time_limit_updates.has_value());
}

TEST(MapFile, AllProblemsAreReportedInOnePass) {
  const std::string text = R"({"format": "eurosim-map", "version": 1, "name": "x", "kind": "grid",
    "grid": {"width_cells": 5, "height_cells": 5, "colour": 1},
    "start_cell": [0, 9], "boxes": [[1, 1], [7, 1]], "stands": [["a", 2]]})";
  MapLoadResult r = parse_map(text);
  ASSERT_FALSE(r.ok());
  const std::string all = test::all_problems(r);
  EXPECT_NE(all.find("grid.colour: unknown key"), std::string::npos) << all;
  EXPECT_NE(all.find("start_cell[1]: expected an integer in [0, 4], got 9"), std::string::npos) << all;
  EXPECT_NE(all.find("boxes[1][0]: expected an integer in [0, 4], got 7"), std::string::npos) << all;
  EXPECT_NE(all.find("stands[0][0]: expected an integer in [0, 4], got \"a\""), std::string::npos) << all;
  EXPECT_EQ(r.problems.size(), 4u) << all;
}

TEST(MapFile, MissingFileIsOneProblemWithTheReason) {
  MapLoadResult r = load_map_file("/no/such/map.json");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems.items()[0].what.find("No such file"), std::string::npos);
}
