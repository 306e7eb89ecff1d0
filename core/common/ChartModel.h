#pragma once
/// The chart model: what a figure shows, with no drawing dependency. Two back-ends draw it — plot/ onto its
/// Canvas for the PNG reports, render/ with ImGui draw lists in the workbench — and both take every tick
/// value, series colour, legend entry and heat-map colour from here, so a figure looks the same in both.
/// Non-finite numbers are skipped everywhere (a gap in a line, a box not drawn, a grey heat-map cell).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/Statistics.h"

namespace eurosim::chart {

/// 8-bit straight (not premultiplied) RGBA; a = 255 is opaque.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  constexpr Colour with_alpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};
constexpr bool operator==(Colour p, Colour q) { return p.r == q.r && p.g == q.g && p.b == q.b && p.a == q.a; }
constexpr bool operator!=(Colour p, Colour q) { return !(p == q); }

// --- Axes -----------------------------------------------------------------------------------------------

/// The span of the finite values added so far.
struct Range {
  double lo = 0, hi = 0;
  bool empty = true;
  void add(double v);
};

/// Evenly spaced round tick values covering a range; the axis runs from the first tick to the last.
struct Ticks {
  double lo = 0, hi = 1;      ///< the axis range: the first and last tick
  double step = 1;
  int decimals = 0;           ///< digits after the point that print every tick exactly
  std::vector<double> values;
};

/// The smallest 1/2/5 x 10^k step giving at most `max_ticks` ticks from a multiple of the step at or below
/// `lo` to one at or above `hi` (so 4 to 7 ticks for max_ticks = 7). An empty or single-valued range is
/// widened around its value first; a non-finite bound gives [0, 1]. [Limit: max_ticks >= 2]
Ticks nice_ticks(double lo, double hi, int max_ticks = 7);
/// nice_ticks over a Range, [0, 1] when it is empty.
Ticks nice_ticks(const Range& range, int max_ticks = 7);

/// `value` with `decimals` digits after the point, never "-0".
std::string format_tick(double value, int decimals);
/// The label of tick `value` on `ticks`: format_tick with the ticks' decimals.
std::string tick_label(double value, const Ticks& ticks);

/// An axis's title: "label (unit)", or the label alone when the unit is empty.
struct AxisTitle {
  std::string label;
  std::string unit;  ///< e.g. "points", "episodes"; "" for a pure number
  std::string text() const { return unit.empty() ? label : label + " (" + unit + ")"; }
};

// --- Series and legend ------------------------------------------------------------------------------------

/// Eight distinguishable hues (Tableau 10 without pink and grey: blue, orange, red, teal, green, yellow,
/// purple, brown); wraps around. Series i of a chart has palette(i) unless it says otherwise.
Colour palette(std::size_t index);

/// One line of a line chart: points (x[i], y[i]), optionally a band lo[i]..hi[i] under it.
struct Series {
  std::string label;             ///< its legend entry ("" for none)
  std::vector<double> x, y;
  std::vector<double> lo, hi;    ///< optional band (e.g. a quartile range), same size as x, or empty
  Colour colour = palette(0);
  double width = 1.5;            ///< line width [Units: px]
  bool has_band() const { return !lo.empty() && lo.size() == x.size() && hi.size() == x.size(); }
  std::size_t points() const { return x.size() < y.size() ? x.size() : y.size(); }
};

struct LegendEntry {
  std::string label;
  Colour colour;
  bool line = false;  ///< a line sample instead of a filled swatch
};
/// One line entry per labelled series, in order.
std::vector<LegendEntry> legend_entries(const std::vector<Series>& series);
/// A legend is drawn when it tells series apart: two or more entries.
inline bool wants_legend(const std::vector<LegendEntry>& entries) { return entries.size() >= 2; }

/// The axes of a line chart: x over the finite points, y over points, bands and the reference.
struct LineTicks {
  Ticks x, y;
};
LineTicks line_ticks(const std::vector<Series>& series, std::optional<double> reference = std::nullopt);

// --- Zoom, pan and decimation of line charts ------------------------------------------------------------

/// The visible x range of charts that share one x axis (the replay's stacked signal charts): a window
/// [x0, x1] inside the full span, kept inside it by every operation. Empty (the default) shows the full span.
struct XView {
  double x0 = 0, x1 = 0;  ///< the visible range when zoomed() [Units: the axis's]
  bool zoomed() const { return x1 > x0; }
  /// The visible range inside [lo, hi]: [lo, hi] itself when not zoomed.
  std::pair<double, double> visible(double lo, double hi) const;
  /// Shows [a, b] (in either order) clipped to [lo, hi]; the full span when that leaves nothing or all of it.
  void set(double a, double b, double lo, double hi);
  /// Zooms by `factor` around `at` (which stays where it is on screen): factor < 1 zooms in. The visible
  /// width stays at least (hi - lo) · kMinFraction. [Limit: factor > 0]
  void zoom(double at, double factor, double lo, double hi);
  /// Moves the visible range by `dx` (positive: later), stopping at the ends of [lo, hi].
  void pan(double dx, double lo, double hi);
  void reset() { x0 = x1 = 0; }
  static constexpr double kMinFraction = 1e-4;
};

/// Marks a break in a decimated polyline (a non-finite point, or where columns were skipped).
inline constexpr std::size_t kBreak = static_cast<std::size_t>(-1);

/// The points of a line worth drawing when [x_lo, x_hi] is `columns` pixel columns wide: the indices, in
/// order, of each column's lowest and highest point (one when they coincide; so at most 2 per column),
/// plus the last point before x_lo and the first after x_hi so the line reaches the edges. A non-finite
/// point becomes kBreak (a gap in the line). `x` must be sorted non-decreasing (receive times, episodes);
/// found by binary search, so a zoomed view costs only its visible points. For unsorted `x`, every finite
/// point in order (nothing is lost, only not thinned). [Limit: columns >= 1]
/// The pixel column decimate() puts x in: floor((x - x_lo) · columns / (x_hi - x_lo)), the last one for x_hi.
inline long decimation_column(double x, double x_lo, double x_hi, int columns) {
  const auto c = static_cast<long>((x - x_lo) * columns / (x_hi - x_lo));
  return c < columns ? c : columns - 1L;
}
std::vector<std::size_t> decimate(const std::vector<double>& x, const std::vector<double>& y, double x_lo, double x_hi,
                                  int columns);

/// The index of the point whose x is nearest `at` (x sorted: binary search; else a scan), or x.size() when
/// there is no finite one.
std::size_t nearest_point(const std::vector<double>& x, double at);

// --- Box plots ----------------------------------------------------------------------------------------------

/// One box of a box plot: the five numbers of a sample, its mean (a diamond; NaN for none) and its label.
struct BoxItem {
  std::string label;
  FiveNumberSummary stats;
  double mean = std::numeric_limits<double>::quiet_NaN();
};
/// A box is drawn when its median is finite.
bool drawable(const BoxItem& box);
/// The value axis of a box plot over every drawn box's numbers and mean, and the reference line. The axis
/// need not include 0.
Ticks box_ticks(const std::vector<BoxItem>& boxes, std::optional<double> reference = std::nullopt);

// --- Heat maps ----------------------------------------------------------------------------------------------

/// The heat map's colour scale, diverging and centred on 0 (weights change sign; the size of a weight is
/// its distance from white): ColorBrewer RdBu, blue at -limit, white at 0, red at +limit, through lighter
/// tints, clamped beyond; grey for NaN. Both back-ends colour cells and the colour bar with colour().
struct DivergingScale {
  static constexpr Colour kNegative{33, 102, 172, 255};       ///< at -limit
  static constexpr Colour kLightNegative{146, 197, 222, 255};  ///< at -limit / 2
  static constexpr Colour kZero{255, 255, 255, 255};          ///< at 0
  static constexpr Colour kLightPositive{244, 165, 130, 255};  ///< at +limit / 2
  static constexpr Colour kPositive{178, 24, 43, 255};        ///< at +limit
  static constexpr Colour kMissing{190, 190, 190, 255};       ///< NaN

  double limit = 1;  ///< [Limit: > 0]

  /// Symmetric about 0 at the largest finite |value| (limit 1 when there is none or all are 0).
  static DivergingScale fitted(const std::vector<double>& values);
  Colour colour(double value) const;
  /// The colour bar's ticks: nice_ticks(-limit, limit) inside [-limit, limit]; always holds 0.
  std::vector<double> ticks() const;
  /// The decimals that print those ticks exactly.
  int tick_decimals() const;
};

}  // namespace eurosim::chart
