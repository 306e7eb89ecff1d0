// The window's shared widgets and the side panel's edge, on ImGui's null backend (no display needed): numbers
// never print as nan or inf, dragging the edge moves it, and the workbench remembers the width it was dragged to.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: is the metrics window shown?

#include <cmath>
#include <limits>

#include "render/Layout.h"
#include "render/Widgets.h"
#include "render/WorkbenchWindow.h"
#include "tests/gui/NullBackend.h"
#include "tests/gui/ScreenshotUtil.h"

namespace eurosim::render {
namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 800;

TEST(Widgets, NumbersPrintWithTheirDecimalsAndNeverAsNanOrInf) {
  EXPECT_EQ(num(3.14159), "3.14");
  EXPECT_EQ(num(-2.6, 0), "-3");
  EXPECT_EQ(num(7.26, 1, 6), "   7.3");
  EXPECT_EQ(num(std::numeric_limits<double>::quiet_NaN()), "-");
  EXPECT_EQ(num(std::numeric_limits<double>::infinity(), 1), "-");
  EXPECT_EQ(num(-std::numeric_limits<double>::infinity(), 2, 6), "     -");  // keeps the column
}

TEST(Widgets, DraggingALeftEdgeMovesItWithTheMouse) {
  NullBackend backend(kWidth, kHeight);
  const Viewport panel = layout_for(kWidth, kHeight).side_panel;
  double width = panel.width_px;
  bool dragging = false;
  const auto edge = [&] { dragging = drag_left_edge("##edge", panel, width); };
  const double y = 400.0;
  backend.frame({panel.x_px, y}, edge);                          // hover
  backend.frame({panel.x_px, y}, edge, 0.0f, false, true);       // press on the edge
  backend.frame({panel.x_px - 40.0, y}, edge, 0.0f, false, true);
  EXPECT_TRUE(dragging);
  EXPECT_DOUBLE_EQ(width, panel.width_px + 40.0);
  backend.frame({panel.x_px + 30.0, y}, edge, 0.0f, false, true);  // back past the start: narrower
  EXPECT_DOUBLE_EQ(width, panel.width_px - 30.0);
  backend.frame({panel.x_px + 30.0, y}, edge);                     // release
  EXPECT_FALSE(dragging);
  EXPECT_DOUBLE_EQ(width, panel.width_px - 30.0);
  // A press away from the edge (on the board) moves nothing.
  const double before = width;
  backend.frame({300.0, y}, edge, 0.0f, false, true);
  backend.frame({200.0, y}, edge, 0.0f, false, true);
  backend.frame({200.0, y}, edge);
  EXPECT_DOUBLE_EQ(width, before);
}

TEST(Layout, ThePanelWidthStaysBetweenItsMinimumAndWhatLeavesTheBoardItsRoom) {
  EXPECT_DOUBLE_EQ(side_panel_width(1280, 100), workbench::kMinPanelWidthPx);
  EXPECT_DOUBLE_EQ(side_panel_width(1280, 600), 600);
  EXPECT_DOUBLE_EQ(side_panel_width(1280, 1200), 1280 - kMinBoardWidthPx);
  EXPECT_DOUBLE_EQ(side_panel_width(600, 420), 200);  // a narrow window: a third of it
  EXPECT_DOUBLE_EQ(layout_for(1280, 800).side_panel.width_px, kSidePanelWidthPx);
}

/// The panel width saved in a settings file.
double saved_width(const std::string& path) {
  workbench::WorkbenchSettings s;
  std::string error;
  EXPECT_TRUE(workbench::load_settings(path, s, error)) << error;
  return s.panel_width_px;
}

/// The workbench window on the null backend, interactive, with its settings in `settings` (a missing file
/// starts it on the Editor tab: the editor's board needs no OpenGL, the match's cached layer does).
struct HeadlessWorkbench {
  explicit HeadlessWorkbench(const std::string& settings) : window(model, first_settings(settings), theme, {}) {}
  static const std::string& first_settings(const std::string& path) {
    workbench::WorkbenchSettings s;
    std::string error;
    EXPECT_TRUE(workbench::load_settings(path, s, error)) << error;
    s.panel = "editor";
    EXPECT_TRUE(workbench::save_settings(path, s).ok);
    return path;
  }
  /// One frame with the mouse at `at`, the left button down or up.
  void frame(Vec2 at, bool left_down = false) {
    backend.frame(at, [&] { window.frame(kWidth, kHeight, 1.0 / 60.0, true); }, 0.0f, false, left_down);
  }
  void click(Vec2 at) {
    frame(at);
    frame(at, true);
    frame(at);
  }

  NullBackend backend{kWidth, kHeight};
  Map map = load_reference_map();
  Theme theme;
  workbench::WorkbenchModel model{map, "", ""};
  WorkbenchWindow window;
};

TEST(WorkbenchWindowPanel, TheDraggedPanelWidthIsSavedAndLaidOutOnTheNextStart) {
  TempDir dir;
  const std::string settings = dir.file("workbench.json");
  {
    HeadlessWorkbench w(settings);
    const double edge = layout_for(kWidth, kHeight).side_panel.x_px;
    w.frame({edge, 400.0});
    w.frame({edge, 400.0}, true);
    w.frame({edge - 80.0, 400.0}, true);
    w.frame({edge - 80.0, 400.0});
    w.window.save_settings();
    EXPECT_DOUBLE_EQ(saved_width(settings), kSidePanelWidthPx + 80.0);
    // Far past what leaves the board its room: the panel stops there.
    w.frame({edge - 80.0, 400.0}, true);
    w.frame({60.0, 400.0}, true);
    w.frame({60.0, 400.0});
    w.window.save_settings();
    EXPECT_DOUBLE_EQ(saved_width(settings), kWidth - kMinBoardWidthPx);
  }
  // Back to 500 px, then a new window on the same settings lays the board out beside a 500 px panel.
  workbench::WorkbenchSettings s;
  std::string error;
  ASSERT_TRUE(workbench::load_settings(settings, s, error)) << error;
  s.panel_width_px = 500.0;
  ASSERT_TRUE(workbench::save_settings(settings, s).ok);
  HeadlessWorkbench w(settings);
  w.frame({-1.0, -1.0});
  const ViewTransform expected = fit_board(w.map, layout_for(kWidth, kHeight, 500.0).board);
  const Vec2 a = w.window.board().view().to_screen({3000.0, 2000.0});
  const Vec2 b = expected.to_screen({3000.0, 2000.0});
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
  EXPECT_NE(fit_board(w.map, layout_for(kWidth, kHeight).board).to_screen({3000.0, 2000.0}).x, b.x);
}

TEST(WorkbenchWindowPanel, HelpImGuiMetricsOpensImGuisMetricsWindow) {
  TempDir dir;
  HeadlessWorkbench w(dir.file("workbench.json"));
  const auto metrics_shown = [] {
    const ImGuiWindow* window = ImGui::FindWindowByName("Dear ImGui Metrics/Debugger");
    return window != nullptr && window->WasActive;
  };
  w.frame({-1.0, -1.0});
  EXPECT_FALSE(metrics_shown());
  // The menu bar in ImGui's default font: File, Edit, View, Help; Help's second item is "ImGui metrics".
  w.click({150.0, 9.0});
  w.click({170.0, 48.0});
  w.frame({-1.0, -1.0});
  EXPECT_TRUE(metrics_shown());
  EXPECT_FALSE(w.model.help_open) << "the click hit the first item";
}

}  // namespace
}  // namespace eurosim::render
