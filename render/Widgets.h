#pragma once
/// Small pieces the workbench window's panels share (internal to render/): ImGui conversions, the text and
/// bar colours, value bars, and the one number formatter of the window, which never prints nan or inf.
#include <imgui.h>

#include <string>

#include "render/Theme.h"
#include "render/ViewTransform.h"

namespace eurosim::render {

inline ImVec2 im(double x, double y) { return ImVec2(static_cast<float>(x), static_cast<float>(y)); }
inline ImVec4 im4(Rgba c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }

inline constexpr Rgba kErrorText{255, 110, 100};
inline constexpr Rgba kWarningText{240, 200, 90};
inline constexpr Rgba kOkText{120, 220, 120};
/// Fill of the Q-value bars in the plan stepper; the screenshot tests count its rows by this colour.
inline constexpr Rgba kQBar{86, 156, 214};
inline constexpr Rgba kChosenBar{235, 160, 40};

/// `value` with `decimals` decimals, right-aligned in `width` characters (printf's "%*.*f"), or "-" (also
/// right-aligned) when it is nan or infinite: every number the window prints goes through here.
std::string num(double value, int decimals = 2, int width = 0);

/// A horizontal bar in the current table cell: `value` of `scale`, `colour`. Centred bars grow both ways
/// from the middle (signed values); others grow from the left edge.
void value_bar(double value, double scale, Rgba colour, float height = 0.0f, bool centred = true);

/// Half the width of the handle on a panel's left edge. [Units: px]
inline constexpr double kEdgeHandleHalfPx = 3.0;

/// A handle over the left edge of `panel` (a window of its own, above the board and the panel): dragging it
/// with the left button moves the edge, so `width_px` grows by as much as the mouse moves left since the
/// press (the caller clamps it). Shows a resize cursor and a line while hovered or dragged; true while
/// dragged. [Units: px]
bool drag_left_edge(const char* id, const Viewport& panel, double& width_px);

}  // namespace eurosim::render
