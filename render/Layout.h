#pragma once
/// Where the workbench window puts its parts. Pure and deterministic: the GUI places its windows from this,
/// and tests use it to compute where a field point lands in a screenshot.
#include <algorithm>

#include "render/ViewTransform.h"
#include "core/world/DrawSink.h"
#include "core/world/Map.h"
#include "workbench/Settings.h"

namespace eurosim::render {

/// Height reserved for the main menu bar: ImGui's default 13 px font plus twice the default vertical frame
/// padding of 3 px (what ImGui::GetFrameHeight() gives with the default style). [Units: px]
inline constexpr double kMenuBarHeightPx = 19.0;
/// Width of the side panel on the right of the board until the user drags its edge. [Units: px]
inline constexpr double kSidePanelWidthPx = workbench::kDefaultPanelWidthPx;
/// The board keeps at least this width when the side panel is dragged wider. [Units: px]
inline constexpr double kMinBoardWidthPx = 480.0;
/// Free space kept around the table when the board is fitted. [Units: px]
inline constexpr double kBoardMarginPx = 16.0;

struct GuiLayout {
  Viewport menu_bar;    ///< full width, at the top
  Viewport board;       ///< everything left of the side panel and below the menu bar
  Viewport side_panel;  ///< full height below the menu bar, at the right edge
};

/// The side panel's width in a window `width_px` wide when `requested_px` is asked for: at least
/// workbench::kMinPanelWidthPx, and at most what leaves the board kMinBoardWidthPx; narrow windows shrink
/// the panel to a third of the width so the board never disappears. [Units: px]
inline double side_panel_width(double width_px, double requested_px) {
  const double most = std::max(width_px / 3.0, width_px - kMinBoardWidthPx);
  return std::min(std::max(requested_px, workbench::kMinPanelWidthPx), most);
}

/// The layout of a window of `width_px` × `height_px` with the side panel `panel_width_px` wide (as far as
/// side_panel_width allows).
inline GuiLayout layout_for(double width_px, double height_px, double panel_width_px = kSidePanelWidthPx) {
  const double panel_w = side_panel_width(width_px, panel_width_px);
  const double body_h = std::max(height_px - kMenuBarHeightPx, 0.0);
  GuiLayout l;
  l.menu_bar = {0.0, 0.0, width_px, kMenuBarHeightPx};
  l.board = {0.0, kMenuBarHeightPx, width_px - panel_w, body_h};
  l.side_panel = {width_px - panel_w, kMenuBarHeightPx, panel_w, body_h};
  return l;
}

/// The view that shows the whole map in `board`: what the board starts with and returns to on "fit".
inline ViewTransform fit_board(const Map& map, const Viewport& board) {
  return ViewTransform::fit(map_extent(map), board, kBoardMarginPx);
}

/// The exact view a window (or screenshot) of `width_px` × `height_px` shows `map` in before any zoom or pan.
inline ViewTransform board_view_for(const Map& map, int width_px, int height_px) {
  return fit_board(map, layout_for(width_px, height_px).board);
}

}  // namespace eurosim::render
