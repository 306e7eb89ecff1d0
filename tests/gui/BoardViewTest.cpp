// The board's input handling, driven through ImGui with no platform or renderer backend (the "null backend"):
// no display is needed, frames are built and discarded.
#include <gtest/gtest.h>
#include <imgui.h>

#include "render/BoardView.h"
#include "render/Layout.h"
#include "render/Theme.h"
#include "tests/gui/NullBackend.h"

namespace eurosim::render {
namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 800;

class BoardViewTest : public testing::Test {
 protected:
  void board_frame(Vec2 mouse, float wheel = 0.0f, bool right_down = false) {
    backend_.frame(mouse, [&] { board_.frame(map_, board_area_, true); }, wheel, right_down);
  }
  void expect_near(Vec2 a, Vec2 b) {
    EXPECT_NEAR(a.x, b.x, 1e-3);
    EXPECT_NEAR(a.y, b.y, 1e-3);
  }

  NullBackend backend_;
  Map map_;
  Viewport board_area_ = layout_for(kWidth, kHeight).board;
  Theme theme_;  // input handling only: the colours do not matter here
  BoardView board_{theme_};
};

TEST_F(BoardViewTest, StartsWithTheScreenshotView) {
  board_frame({-1, -1});
  expect_near(board_.view().to_screen({850, 200}), board_view_for(map_, kWidth, kHeight).to_screen({850, 200}));
  EXPECT_DOUBLE_EQ(board_.zoom(), 1.0);
}

TEST_F(BoardViewTest, WheelZoomsAboutTheCursor) {
  const Vec2 cursor{400, 300};
  board_frame(cursor);
  const Vec2 under = board_.view().to_field(cursor);
  board_frame(cursor, 2.0f);
  EXPECT_GT(board_.zoom(), 1.3);
  expect_near(board_.view().to_field(cursor), under);
  ASSERT_TRUE(board_.cursor_field());
}

TEST_F(BoardViewTest, ZoomIsLimited) {
  for (int i = 0; i < 100; ++i) board_frame({400, 300}, 5.0f);
  EXPECT_LE(board_.zoom(), 50.0 + 1e-9);
  for (int i = 0; i < 100; ++i) board_frame({400, 300}, -5.0f);
  EXPECT_GE(board_.zoom(), 0.25 - 1e-9);
}

TEST_F(BoardViewTest, RightDragPansAndFitRestores) {
  board_frame({500, 400});
  const Vec2 before = board_.view().to_screen({1500, 1000});
  board_frame({500, 400}, 0.0f, true);
  board_frame({530, 380}, 0.0f, true);
  board_frame({560, 360}, 0.0f, true);
  board_frame({560, 360});
  expect_near(board_.view().to_screen({1500, 1000}), {before.x + 60, before.y - 40});
  board_.request_fit();
  board_frame({560, 360});
  expect_near(board_.view().to_screen({1500, 1000}), before);
}

TEST_F(BoardViewTest, InputOverAnImGuiWindowIsLeftToImGui) {
  const auto with_window = [&] {
    ImGui::SetNextWindowPos(ImVec2(300, 200));
    ImGui::SetNextWindowSize(ImVec2(300, 200));
    ImGui::Begin("blocker");
    ImGui::End();
    board_.frame(map_, board_area_, true);
  };
  const Vec2 cursor{400, 300};
  backend_.frame(cursor, with_window);
  backend_.frame(cursor, with_window, 3.0f);
  EXPECT_TRUE(ImGui::GetIO().WantCaptureMouse);
  EXPECT_DOUBLE_EQ(board_.zoom(), 1.0);
  EXPECT_FALSE(board_.cursor_field());
}

TEST_F(BoardViewTest, TheBoardIgnoresTheMouseOutsideItsArea) {
  board_frame({kWidth - 10.0, 400}, 3.0f);  // over the side panel's area
  EXPECT_DOUBLE_EQ(board_.zoom(), 1.0);
  EXPECT_FALSE(board_.cursor_field());
}

}  // namespace
}  // namespace eurosim::render
