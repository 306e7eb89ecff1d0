#include "plot/Charts.h"
#include "plot/Frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::plot {

namespace {

using namespace detail;

constexpr float kBarWidth = 14;  // colour bar (px)
constexpr float kBarGap = 18;    // between the cells and the colour bar (px)

TextStyle small(HAlign h, VAlign v, bool vertical = false) {
  TextStyle s;
  s.size_px = kSmallSize;
  s.colour = theme::kText;
  s.h = h;
  s.v = v;
  s.vertical = vertical;
  return s;
}

double value_at(const HeatMapFigure& f, std::size_t row, std::size_t column) {
  if (row >= f.values.size() || column >= f.values[row].size()) return std::numeric_limits<double>::quiet_NaN();
  return f.values[row][column];
}

/// The colour bar: the scale from -limit (bottom) to +limit (top), its ticks, the label and a NaN swatch.
void draw_colour_bar(Canvas& canvas, const Font& font, Rect bar, const chart::DivergingScale& scale,
                     const std::string& label, bool has_missing) {
  const double limit = scale.limit;
  for (int k = 0; k < static_cast<int>(bar.h); ++k) {
    const double t = 1 - (k + 0.5) / static_cast<double>(bar.h);
    canvas.fill_rect({bar.x, bar.y + static_cast<float>(k), bar.w, 1}, scale.colour((2 * t - 1) * limit));
  }
  canvas.stroke_rect({bar.x - 1, bar.y - 1, bar.w + 2, bar.h + 2}, theme::kAxis, 1);
  const Axis axis{-limit, limit, bar.bottom(), bar.y};
  float text_right = bar.right();
  for (const double v : scale.ticks()) {
    const float y = axis.to_px(v);
    canvas.fill_rect({bar.right(), std::floor(y), 4, 1}, theme::kAxis);
    const Rect box = canvas.text(font, {bar.right() + 7, y}, format_tick(v, scale.tick_decimals()),
                                 small(HAlign::left, VAlign::middle));
    text_right = std::max(text_right, box.right());
  }
  const std::string caption = (label.empty() ? std::string() : label + ": ") + "blue < 0 < red";
  canvas.text(font, {text_right + 6, bar.y + bar.h / 2}, caption, small(HAlign::centre, VAlign::top, true));
  if (has_missing) {
    canvas.fill_rect({bar.x, bar.bottom() + 10, bar.w, 10}, theme::kMissing);
    canvas.text(font, {bar.right() + 7, bar.bottom() + 15}, "NaN", small(HAlign::left, VAlign::middle));
  }
}

}  // namespace

Rendered render(const HeatMapFigure& f) {
  std::string error;
  const Font* font = figure_font(error);
  if (font == nullptr) return failure(error);
  std::size_t rows = std::max(f.row_names.size(), f.values.size()), columns = f.column_names.size();
  for (const auto& row : f.values) columns = std::max(columns, row.size());
  if (rows == 0 || columns == 0) return no_data(*font, f.title);

  // 1. The model's scale: symmetric around 0 at the largest finite |value| (1 for an all-zero matrix).
  std::vector<double> all;
  bool has_missing = false;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      all.push_back(value_at(f, r, c));
      has_missing = has_missing || std::isnan(all.back());
    }
  }
  const chart::DivergingScale scale = chart::DivergingScale::fitted(all);
  const double limit = scale.limit;

  // 2. Margins from measured text: row names on the left, column names on top (rotated when too wide).
  const float cw = static_cast<float>(std::max(4, f.cell_width)), ch = static_cast<float>(std::max(4, f.cell_height));
  const float row_w = widest(*font, f.row_names, kSmallSize);
  const float col_w = widest(*font, f.column_names, kSmallSize);
  const bool vertical = col_w > cw - 4;
  const float lh = std::ceil(font->ascent(kSmallSize) + font->descent(kSmallSize));
  const float col_band = f.column_names.empty() ? 4 : (vertical ? col_w + 10 : lh + 8);
  const Rect grid{std::round(14 + row_w + 6), std::round(title_band(f.title) + col_band),
                  cw * static_cast<float>(columns), ch * static_cast<float>(rows)};
  const Rect bar{grid.right() + kBarGap, grid.y, kBarWidth, std::max(grid.h, 120.0f)};
  const float legend_w = 7 + widest_tick(*font, nice_ticks(-limit, limit, 7), false) + 6 + lh + 12;
  const float width = std::max(bar.right() + legend_w, font->text_width(f.title, kTitleSize) + 24);
  const float height = std::max(grid.bottom(), bar.bottom() + (has_missing ? 24.0f : 0.0f)) + 14;

  // 3. Cells over a light grid colour, leaving 1 px lines between them.
  Rendered out;
  out.canvas.emplace(static_cast<int>(width), static_cast<int>(height), kWhite);
  Canvas& canvas = *out.canvas;
  draw_figure_title(canvas, *font, f.title);
  canvas.fill_rect({grid.x - 1, grid.y - 1, grid.w + 1, grid.h + 1}, theme::kGrid);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      const Rect cell{grid.x + cw * static_cast<float>(c), grid.y + ch * static_cast<float>(r), cw - 1, ch - 1};
      canvas.fill_rect(cell, scale.colour(value_at(f, r, c)));
    }
  }
  // 4. Names and the colour bar.
  for (std::size_t r = 0; r < f.row_names.size(); ++r) {
    canvas.text(*font, {grid.x - 6, grid.y + ch * (static_cast<float>(r) + 0.5f)}, f.row_names[r],
                small(HAlign::right, VAlign::middle));
  }
  for (std::size_t c = 0; c < f.column_names.size(); ++c) {
    const Point anchor{grid.x + cw * (static_cast<float>(c) + 0.5f), grid.y - 5};
    canvas.text(*font, anchor, f.column_names[c],
                vertical ? small(HAlign::left, VAlign::middle, true) : small(HAlign::centre, VAlign::bottom));
  }
  draw_colour_bar(canvas, *font, bar, scale, f.colour_label, has_missing);

  PanelGeometry g;
  g.plot = grid;
  g.x = {0, static_cast<double>(columns), grid.x, grid.right()};
  g.y = {0, static_cast<double>(rows), grid.y, grid.bottom()};
  out.panels.push_back(g);
  return out;
}

}  // namespace eurosim::plot
