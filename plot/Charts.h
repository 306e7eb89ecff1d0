#pragma once
/// Report figures drawn headlessly into a Canvas: box plots, heat maps, line charts, stacked and plain bar
/// charts. Inputs carry already computed statistics; the library computes nothing but axis ranges. Every
/// size is in pixels. Non-finite numbers are skipped; empty input gives a small "no data" canvas. The same
/// input always gives the same pixels.
#include "plot/Axis.h"
#include "plot/Canvas.h"

#include <optional>
#include <string>
#include <vector>

namespace eurosim::plot {

/// The colours every figure uses.
namespace theme {
constexpr Color kText{34, 34, 34, 255};
constexpr Color kMutedText{100, 100, 100, 255};
constexpr Color kAxis{120, 120, 120, 255};
constexpr Color kGrid{232, 232, 232, 255};
constexpr Color kMedian{20, 20, 20, 255};     ///< box plot median line
constexpr Color kReference{200, 40, 40, 255};  ///< dashed reference line (an optimum, a target)
constexpr Color kMissing = chart::DivergingScale::kMissing;    ///< heat map cell holding NaN
constexpr Color kNegative = chart::DivergingScale::kNegative;  ///< heat map: the most negative value (blue)
constexpr Color kPositive = chart::DivergingScale::kPositive;  ///< heat map: the most positive value (red)
}  // namespace theme

/// The chart model's series hues (blue, orange, red, teal, green, yellow, purple, brown); wraps around.
using chart::palette;

struct BoxPanel {
  std::string title;
  std::vector<chart::BoxItem> boxes;
  std::optional<double> reference;  ///< a dashed horizontal line, e.g. the optimum
  std::string reference_label;      ///< e.g. "optimum 370.5"
};

/// Whiskers min-max, box q1-q3, a median line, a diamond at the mean, n in each panel's subtitle. The y
/// axis covers the data and the reference, and need not include 0.
struct BoxPlotFigure {
  std::string title;
  std::string y_label;
  std::vector<BoxPanel> panels;
  int columns = 3;          ///< panels per row
  int panel_width = 360;    ///< (px) one panel with its axes and titles
  int panel_height = 300;   ///< (px) grows when the box labels must be drawn vertically
};

/// Colour cells on the model's diverging scale (chart::DivergingScale::fitted: symmetric around 0 at the
/// largest |value|), with its colour bar and ticks.
struct HeatMapFigure {
  std::string title;
  std::vector<std::string> row_names;
  std::vector<std::string> column_names;
  std::vector<std::vector<double>> values;  ///< [row][column]; a missing entry or NaN is drawn grey
  std::string colour_label;                 ///< beside the colour bar, e.g. "weight"
  int cell_width = 28;                      ///< (px)
  int cell_height = 22;                     ///< (px)
};

/// A line with an optional band: the chart model's series.
using LineSeries = chart::Series;

struct LinePanel {
  std::string title;
  std::vector<LineSeries> series;
  std::optional<double> reference;
  std::string reference_label;
};

/// Lines with translucent bands under them; a legend in the emptiest corner of each panel.
struct LineFigure {
  std::string title, x_label, y_label;
  std::vector<LinePanel> panels;
  int columns = 2;
  int panel_width = 420;
  int panel_height = 280;
  bool legend = true;
};

struct StackedBarPanel {
  std::string title;
  std::vector<std::string> bars;
  std::vector<std::string> segments;
  std::vector<std::vector<double>> shares;  ///< [bar][segment], each row sums to about 1
};

/// Shares stacked bottom to top in segment order on a 0-100 % axis; a segment legend right of each panel.
struct StackedBarFigure {
  std::string title;
  std::vector<StackedBarPanel> panels;
  int columns = 2;
  int panel_width = 420;   ///< (px) without the legend, which widens the panel
  int panel_height = 300;
};

/// One bar per value from 0, with optional whiskers.
struct BarFigure {
  std::string title, y_label;
  std::vector<std::string> bars;
  std::vector<double> values;
  std::vector<double> whisker_lo, whisker_hi;  ///< optional: the y values of the whisker ends, or empty
  std::optional<double> reference;
  std::string reference_label;
  int bar_slot_width = 72;  ///< (px) per bar
  int panel_height = 300;
};

/// A drawn figure, or why it could not be drawn (only a missing font today).
struct Rendered {
  std::optional<Canvas> canvas;
  std::string error;
  /// One entry per drawn panel, in input order (a heat map has one: its cell grid).
  std::vector<PanelGeometry> panels;
  bool ok() const { return canvas.has_value(); }
};

Rendered render(const BoxPlotFigure& figure);
Rendered render(const HeatMapFigure& figure);
Rendered render(const LineFigure& figure);
Rendered render(const StackedBarFigure& figure);
Rendered render(const BarFigure& figure);

/// Writes `canvas` as PNG to `path` atomically (a temporary file in the same folder, flushed, renamed);
/// empty on success, else a message naming the file and the reason.
std::string write_png(const std::string& path, const Canvas& canvas);

}  // namespace eurosim::plot
