#pragma once
/// Where the workbench window puts its parts. Pure and deterministic: the GUI places its windows from this,
/// and tests use it to compute where a field point lands in a screenshot.
#include <algorithm>

#include "render/ViewTransform.h"
#include "core/world/DrawSink.h"
#include "core/world/Map.h"

namespace eurosim::render {

/// Height reserved for the main menu bar: ImGui's default 13 px font plus twice the default vertical frame
/// padding of 3 px (what ImGui::GetFrameHeight() gives with the default style). [Units: px]
inline constexpr double kMenuBarHeightPx = 19.0;
/// Width of the map panel on the right of the board. [Units: px]
inline constexpr double kSidePanelWidthPx = 420.0;
/// Free space kept around the table when the board is fitted. [Units: px]
inline constexpr double kBoardMarginPx = 16.0;

struct GuiLayout {
  Viewport menu_bar;    ///< full width, at the top
  Viewport board;       ///< everything left of the side panel and below the menu bar
  Viewport side_panel;  ///< full height below the menu bar, at the right edge
};

/// The layout of a window of `width_px` × `height_px`. Narrow windows shrink the side panel to a third of
/// the width so the board never disappears.
inline GuiLayout layout_for(double width_px, double height_px) {
  const double panel_w = std::min(kSidePanelWidthPx, width_px / 3.0);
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
