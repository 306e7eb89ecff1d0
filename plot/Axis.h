#pragma once
/// Axis ranges, "nice" ticks (1, 2 or 5 x 10^k) and the data-to-pixel mapping of a plot.
#include "plot/Canvas.h"

#include <string>
#include <vector>

namespace eurosim::plot {

/// The span of the finite values added so far.
struct Range {
  double lo = 0, hi = 0;
  bool empty = true;
  void add(double v);
};

/// Evenly spaced round tick values covering a range.
struct Ticks {
  double lo = 0, hi = 1;      ///< the axis range: the first and last tick
  double step = 1;
  int decimals = 0;           ///< digits after the point that print every tick exactly
  std::vector<double> values;
};

/// The smallest 1/2/5 x 10^k step giving at most `max_ticks` ticks from a multiple of the step at or below
/// `lo` to one at or above `hi` (so 4 to 7 ticks for max_ticks = 7). An empty or single-valued range is
/// widened around its value first. [Limit: max_ticks >= 2]
Ticks nice_ticks(double lo, double hi, int max_ticks = 7);

/// `value` with `decimals` digits after the point, never "-0".
std::string format_tick(double value, int decimals);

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
