// The line chart's view under synthetic mouse input on ImGui's null backend (no display): the wheel zooms
// around the pointer, a left drag pans, a double-click shows the whole span; charts without a view ignore
// the wheel, and the window scrolls as before.
#include <gtest/gtest.h>
#include <imgui.h>

#include <vector>

#include "core/common/ChartModel.h"
#include "render/Plots.h"
#include "tests/gui/NullBackend.h"

namespace eurosim::render {
namespace {

class LineChartInput : public testing::Test {
 protected:
  LineChartInput() {
    for (int i = 0; i <= 1000; ++i) {
      line_.x.push_back(0.1 * i);
      line_.y.push_back(i % 10);
    }
  }
  /// One frame of a 600 x 300 window holding the chart (with `view`, or none) above 800 px of filler.
  void frame(Vec2 mouse, chart::XView* view, float wheel = 0.0f, bool left_down = false) {
    backend_.frame(mouse, [&] {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(600, 300));
      ImGui::Begin("charts");
      line_chart("chart", {line_}, 200.0f, {"time", "s"}, {"value", ""}, std::make_pair(0.0, 100.0), std::nullopt, view);
      ImGui::Dummy(ImVec2(10, 800));
      scroll_y_ = ImGui::GetScrollY();
      ImGui::End();
    }, wheel, false, left_down);
  }

  NullBackend backend_;
  chart::Series line_;
  float scroll_y_ = 0;
};

TEST_F(LineChartInput, TheWheelZoomsAroundThePointerADragPansADoubleClickShowsAll) {
  chart::XView view;
  const Vec2 middle{300, 100};
  frame(middle, &view);
  frame(middle, &view);
  frame(middle, &view, 3.0f);
  ASSERT_TRUE(view.zoomed());
  const double width = 100.0 * 0.8 * 0.8 * 0.8;  // each wheel step: 0.8 of the width
  EXPECT_NEAR(view.x1 - view.x0, width, 1e-9);
  const double at = view.x0 / (1 - width / 100);  // the point that kept its place: x0 = at - (at / 100) * width
  EXPECT_GT(at, 35.0);
  EXPECT_LT(at, 65.0);
  EXPECT_EQ(scroll_y_, 0.0f) << "the wheel zoomed the chart, it did not scroll the window";
  // A drag to the left by 100 px shows later times, by 100 px worth of the visible width (the plot is
  // 400 to 600 px wide).
  const double x0 = view.x0;
  frame(middle, &view, 0.0f, true);
  for (int k = 1; k <= 10; ++k) frame({middle.x - 10.0 * k, middle.y}, &view, 0.0f, true);
  frame({middle.x - 100, middle.y}, &view);
  EXPECT_NEAR(view.x1 - view.x0, width, 1e-9);
  EXPECT_GT(view.x0 - x0, width * 100 / 600);
  EXPECT_LT(view.x0 - x0, width * 100 / 400);
  // A click leaves the view; a double-click shows the whole span. (Half a second between them: ImGui counts
  // two presses within 0.3 s as a double-click.)
  const auto idle = [&] {
    for (int k = 0; k < 30; ++k) frame(middle, &view);
  };
  idle();
  frame(middle, &view, 0.0f, true);
  frame(middle, &view);
  EXPECT_TRUE(view.zoomed());
  idle();
  frame(middle, &view, 0.0f, true);
  frame(middle, &view);
  frame(middle, &view, 0.0f, true);
  frame(middle, &view);
  EXPECT_FALSE(view.zoomed());
}

TEST_F(LineChartInput, WithoutAViewTheWheelScrollsTheWindow) {
  const Vec2 middle{300, 100};
  frame(middle, nullptr);
  frame(middle, nullptr);
  frame(middle, nullptr, -1.0f);
  frame(middle, nullptr);
  EXPECT_GT(scroll_y_, 0.0f);
}

}  // namespace
}  // namespace eurosim::render
