#pragma once
/// The data-to-pixel mapping of a plot; its ticks come from the chart model.
#include "plot/Canvas.h"
#include "core/common/ChartModel.h"

#include <string>
#include <vector>

namespace eurosim::plot {

// Ranges, ticks and their labels are the chart model's (core/common/ChartModel.h), shared with the
// workbench's charts.
using chart::format_tick;
using chart::nice_ticks;
using chart::Range;
using chart::Ticks;

/// A linear map from data values [lo, hi] to pixels [px_lo, px_hi] (px_lo > px_hi for a y axis).
struct Axis {
  double lo = 0, hi = 1;
  float px_lo = 0, px_hi = 1;
  float to_px(double value) const;
};

/// Where a panel's data went: its plot rectangle and both axis mappings. For category axes (box plots,
/// bars, heat map columns and rows) category i spans [i, i+1] in data units, so its centre is
/// `to_px(i + 0.5)`; heat map rows run top to bottom.
struct PanelGeometry {
  Rect plot;
  Axis x, y;
};

}  // namespace eurosim::plot
