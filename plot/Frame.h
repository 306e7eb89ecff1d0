#pragma once
/// Internal to the plot library: the pieces every figure shares (titles, the panel grid, axes, category
/// labels, reference lines, legends). Not part of the public API.
#include "plot/Axis.h"
#include "plot/Canvas.h"
#include "plot/Charts.h"
#include "plot/Font.h"

#include <string>
#include <vector>

namespace eurosim::plot::detail {

constexpr float kTitleSize = 16;       // figure title (px)
constexpr float kPanelTitleSize = 13;  // panel title (px)
constexpr float kSmallSize = 11;       // subtitles, ticks, legends (px)
constexpr float kLabelSize = 12;       // axis labels (px)

/// The figure font, or a Rendered holding the error.
const Font* figure_font(std::string& error);
Rendered failure(std::string error);
/// A small canvas with the title (if any) and "no data".
Rendered no_data(const Font& font, const std::string& title);

/// Height of the band holding the figure title (a small margin when there is none).
float title_band(const std::string& title);
void draw_figure_title(Canvas& canvas, const Font& font, const std::string& title);

/// The grid of panel cells: `columns` clamped to [1, count].
struct Grid {
  int columns = 1, rows = 1;
  float cell_w = 0, cell_h = 0, top = 0, left = 0;
  Grid(std::size_t count, int columns_wanted, float cell_width, float cell_height, float top_px);
  Rect cell(std::size_t index) const;
  float width() const { return left * 2 + cell_w * static_cast<float>(columns); }
  float height(float bottom_margin) const { return top + cell_h * static_cast<float>(rows) + bottom_margin; }
};

/// Panel title and optional grey subtitle at the top of `cell`; returns the height they take.
float header_height(const std::string& subtitle);
void draw_panel_header(Canvas& canvas, const Font& font, Rect cell, const std::string& title,
                       const std::string& subtitle);

/// Tick text, as a percentage when `percent` (0.25 -> "25%").
std::string tick_text(double value, const Ticks& ticks, bool percent);
float widest_tick(const Font& font, const Ticks& ticks, bool percent);
float widest(const Font& font, const std::vector<std::string>& texts, float size_px);

/// Light horizontal grid lines, the frame, y tick labels and the rotated y label at `label_x`.
void draw_y_axis(Canvas& canvas, const Font& font, const PanelGeometry& g, const Ticks& ticks, bool percent,
                 const std::string& label, float label_x);
/// Vertical grid lines, x tick labels under the plot and the x label under them.
void draw_x_axis(Canvas& canvas, const Font& font, const PanelGeometry& g, const Ticks& ticks,
                 const std::string& label);
void draw_frame(Canvas& canvas, Rect plot);

/// A dashed horizontal line at `value`; its label above or below an end of it, where it hides least data.
/// Call after drawing the data.
void draw_reference(Canvas& canvas, const Font& font, const PanelGeometry& g, double value,
                    const std::string& label);

/// How category labels under an x axis fit their slots: on one line, wrapped to two, or rotated.
struct CategoryLabels {
  enum class Mode { horizontal, wrapped, vertical } mode = Mode::horizontal;
  std::vector<std::vector<std::string>> lines;  // per label
  float band = 0;                               // height below the plot (px)
};
CategoryLabels plan_category_labels(const Font& font, const std::vector<std::string>& labels, float slot_px);
void draw_category_labels(Canvas& canvas, const Font& font, const CategoryLabels& plan, const PanelGeometry& g);

using chart::LegendEntry;  // the chart model's: a label, a colour, a line sample or a swatch
Point legend_size(const Font& font, const std::vector<LegendEntry>& entries);
void draw_legend(Canvas& canvas, const Font& font, Point top_left, const std::vector<LegendEntry>& entries);

}  // namespace eurosim::plot::detail
