// Hit testing for the board's hover tooltips (pure: no ImGui context needed).
#include <gtest/gtest.h>

#include "render/BoardView.h"

namespace eurosim::render {
namespace {

Map small_map() {
  Map m;
  m.elements.push_back({"stand.yellow.3", ElementType::Stand, Team::Yellow, {850, 200}, 0, ""});
  m.elements.push_back({"cup.1", ElementType::Cup, Team::Common, {250, 1750}, 4, ""});
  m.elements.push_back({"carpet.yellow.1", ElementType::Carpet, Team::Yellow, {250, 1000}, 0, "main"});
  RobotSpec main;
  main.name = "main";
  main.start.position_mm = {250, 1000};
  m.robots.push_back(main);
  return m;
}

TEST(Pick, FindsTheElementUnderTheCursorWithItsFacts) {
  const auto hit = pick(small_map(), {855, 205}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->title, "stand.yellow.3");
  EXPECT_NE(hit->details.find("type: stand"), std::string::npos) << hit->details;
  EXPECT_NE(hit->details.find("team: yellow"), std::string::npos) << hit->details;
  EXPECT_NE(hit->details.find("(850, 200) mm"), std::string::npos) << hit->details;
  const auto cup = pick(small_map(), {250, 1750}, 0.0);
  ASSERT_TRUE(cup);
  EXPECT_NE(cup->details.find("popcorn: 4"), std::string::npos) << cup->details;
}

TEST(Pick, ToleranceWidensSmallTargets) {
  EXPECT_FALSE(pick(small_map(), {885, 200}, 0.0));
  EXPECT_TRUE(pick(small_map(), {885, 200}, 10.0));
}

TEST(Pick, RobotsAreOnTopAndHeldElementsAreNotOnTheTable) {
  const auto hit = pick(small_map(), {250, 1000}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->title, "main") << "the preloaded carpet is inside the robot, not on the table";
  EXPECT_FALSE(pick(small_map(), {1500, 1000}, 5.0));
}

}  // namespace
}  // namespace eurosim::render
