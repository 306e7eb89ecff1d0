#pragma once
/// The ImGui back-end of the chart model (core/common/ChartModel.h), drawn with the draw list inside the
/// current window: line charts (learning curves), heat maps (weights of features × runs, the thesis's figure
/// 5.1) and box plots (figure 5.2). Ticks, series colours, legend entries and the heat map's colour scale are
/// the model's, as in plot/'s PNGs; only the background differs (dark here, white there). Each chart reserves
/// its area as one ImGui item and shows values under the cursor as a tooltip.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/ChartModel.h"
#include "render/Theme.h"
#include "workbench/TrainingJob.h"

namespace eurosim::render {

/// The colours of the charts' frame on the window's dark background (the test pixel checks use them).
namespace chart_theme {
inline constexpr Rgba kPlotBackground{30, 32, 38};  ///< inside the axes
inline constexpr Rgba kAxis{150, 154, 164};         ///< frame, tick marks, tick labels, axis titles
inline constexpr Rgba kGrid{48, 51, 60};            ///< grid lines at the ticks, inside the plot
inline constexpr Rgba kReference{235, 120, 20};     ///< the reference line (the optimum)
inline constexpr int kTickLength = 4;               ///< tick marks outside the plot [Units: px]
}  // namespace chart_theme

/// The model's colour as the renderer's.
constexpr Rgba to_rgba(chart::Colour c) { return {c.r, c.g, c.b, c.a}; }

/// A line chart of `series` with x and y axes from chart::line_ticks, tick labels, the axis titles and,
/// for two or more labelled series, a legend row above the plot. `height_px` is the whole item.
/// With `x_span` the x axis covers [first, second] whatever the data (stacked charts that share one time
/// axis); with `cursor_x` a vertical line marks that x (the replay's cursor).
/// With `view` the chart shows view's part of that axis, with y fitted to the points in it, and the mouse
/// changes it: the wheel zooms around the pointer, a drag pans, a double-click shows the full span again
/// (charts given the same view move together). Without it the chart does not react to the mouse but for
/// its tooltip. Each line is drawn decimated (chart::decimate: each pixel column's lowest and highest
/// point, only the visible ones), so 100,000-point lines cost about as much as the plot is wide.
void line_chart(const char* id, const std::vector<chart::Series>& series, float height_px, const chart::AxisTitle& x,
                const chart::AxisTitle& y, std::optional<std::pair<double, double>> x_span = std::nullopt,
                std::optional<double> cursor_x = std::nullopt, chart::XView* view = nullptr);

/// The training job's learning curves as model series: per run its raw curve (thin, translucent, no legend
/// entry) and its moving average (bold, labelled "run N"), both in chart::palette(run); x is the episodes
/// done at the end of each bucket, (i + 1) · episodes_per_point.
std::vector<chart::Series> learning_curves(const std::vector<workbench::RunView>& runs, double episodes_per_point);

/// A heat map of `values` (rows × columns, row-major) on chart::DivergingScale::fitted(values): row names on
/// the left, column names above, a colour bar with the scale's ticks on the right, titled `colour_label`.
void heat_map(const char* id, const std::vector<std::string>& row_names, const std::vector<std::string>& column_names,
              const std::vector<double>& values, float cell_height_px, const std::string& colour_label);

/// Box plots side by side on a value axis from chart::box_ticks (whiskers min–max, box q1–q3, median line,
/// a diamond at a finite mean), box i in chart::palette(i), labels under the boxes, and an optional dashed
/// reference line with its label.
void box_plot(const char* id, const std::vector<chart::BoxItem>& boxes, float height_px, const chart::AxisTitle& y,
              std::optional<double> reference = std::nullopt, const std::string& reference_label = "");

}  // namespace eurosim::render
