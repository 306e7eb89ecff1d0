#include "plot/Charts.h"
#include "plot/Frame.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace eurosim::plot {

namespace {

using namespace detail;

constexpr std::uint8_t kBandAlpha = 56;

bool has_band(const LineSeries& s) { return s.has_band(); }
std::size_t point_count(const LineSeries& s) { return s.points(); }

/// Runs of consecutive indices whose values are all finite, as pixel points (a NaN breaks the line).
template <typename Valid, typename At>
std::vector<std::vector<Point>> runs(std::size_t n, Valid valid, At at) {
  std::vector<std::vector<Point>> out(1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid(i)) {
      if (!out.back().empty()) out.emplace_back();
      continue;
    }
    out.back().push_back(at(i));
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

void draw_series(Canvas& canvas, const PanelGeometry& g, const LineSeries& s) {
  const std::size_t n = point_count(s);
  if (has_band(s)) {
    // Upper edge forward, lower edge back: one polygon per finite run.
    std::vector<std::size_t> run;
    const auto flush = [&] {
      std::vector<Point> polygon;
      for (const std::size_t i : run) polygon.push_back({g.x.to_px(s.x[i]), g.y.to_px(s.hi[i])});
      for (auto it = run.rbegin(); it != run.rend(); ++it) polygon.push_back({g.x.to_px(s.x[*it]), g.y.to_px(s.lo[*it])});
      canvas.fill_polygon(polygon, s.colour.with_alpha(kBandAlpha));
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.lo[i]) && std::isfinite(s.hi[i])) run.push_back(i);
      else flush();
    }
    flush();
  }
  const auto valid = [&](std::size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); };
  const auto at = [&](std::size_t i) { return Point{g.x.to_px(s.x[i]), g.y.to_px(s.y[i])}; };
  const float width = std::isfinite(s.width) && s.width > 0 ? static_cast<float>(s.width) : 1.5f;
  for (const auto& run : runs(n, valid, at)) canvas.polyline(run, s.colour, width);
}

/// The corner of the plot where the legend hides the fewest samples of the lines.
Point legend_corner(const PanelGeometry& g, const LinePanel& panel, Point size) {
  const float m = 6;
  const std::array<Point, 4> corners{{{g.plot.right() - m - size.x, g.plot.y + m},
                                      {g.plot.x + m, g.plot.y + m},
                                      {g.plot.right() - m - size.x, g.plot.bottom() - m - size.y},
                                      {g.plot.x + m, g.plot.bottom() - m - size.y}}};
  std::array<int, 4> hidden{};
  for (const LineSeries& s : panel.series) {
    for (std::size_t i = 0; i + 1 < point_count(s); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.x[i + 1]) || !std::isfinite(s.y[i + 1])) continue;
      for (int k = 0; k <= 8; ++k) {
        const double t = k / 8.0;
        const float px = g.x.to_px(s.x[i] + (s.x[i + 1] - s.x[i]) * t), py = g.y.to_px(s.y[i] + (s.y[i + 1] - s.y[i]) * t);
        for (std::size_t c = 0; c < corners.size(); ++c) {
          hidden[c] += Rect{corners[c].x, corners[c].y, size.x, size.y}.contains(px, py) ? 1 : 0;
        }
      }
    }
  }
  return corners[static_cast<std::size_t>(std::min_element(hidden.begin(), hidden.end()) - hidden.begin())];
}

}  // namespace

Rendered render(const LineFigure& figure) {
  std::string error;
  const Font* font = figure_font(error);
  if (font == nullptr) return failure(error);
  const bool any = std::any_of(figure.panels.begin(), figure.panels.end(), [](const LinePanel& p) {
    return std::any_of(p.series.begin(), p.series.end(), [](const LineSeries& s) {
      for (std::size_t i = 0; i < point_count(s); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
      }
      return false;
    });
  });
  if (!any) return no_data(*font, figure.title);

  // 1. Shared margins from the widest tick labels, so that every panel's plot has the same size.
  std::vector<chart::LineTicks> ticks;
  float y_tick_w = 0, x_tick_w = 0;
  for (const LinePanel& panel : figure.panels) {
    ticks.push_back(chart::line_ticks(panel.series, panel.reference));
    y_tick_w = std::max(y_tick_w, widest_tick(*font, ticks.back().y, false));
    x_tick_w = std::max(x_tick_w, widest_tick(*font, ticks.back().x, false));
  }
  const float lh = std::ceil(font->ascent(kSmallSize) + font->descent(kSmallSize));
  const float left = (figure.y_label.empty() ? 6.0f : 24.0f) + y_tick_w + 10;
  const float right = std::max(14.0f, x_tick_w / 2 + 6);
  const float bottom = lh + 12 + (figure.x_label.empty() ? 0 : lh + 8);
  const Grid grid(figure.panels.size(), figure.columns, static_cast<float>(figure.panel_width),
                  static_cast<float>(figure.panel_height), title_band(figure.title));
  Rendered out;
  out.canvas.emplace(static_cast<int>(grid.width()), static_cast<int>(grid.height(8)), kWhite);
  Canvas& canvas = *out.canvas;
  draw_figure_title(canvas, *font, figure.title);

  // 2. Each panel: grid and ticks, bands and lines, reference, frame, legend.
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const LinePanel& panel = figure.panels[i];
    const Rect cell = grid.cell(i);
    const float top = header_height("");
    PanelGeometry g;
    g.plot = {std::round(cell.x + left), std::round(cell.y + top), std::round(std::max(40.0f, cell.w - left - right)),
              std::round(std::max(40.0f, cell.h - top - bottom))};
    g.x = {ticks[i].x.lo, ticks[i].x.hi, g.plot.x, g.plot.right()};
    g.y = {ticks[i].y.lo, ticks[i].y.hi, g.plot.bottom(), g.plot.y};
    draw_panel_header(canvas, *font, cell, panel.title, "");
    draw_y_axis(canvas, *font, g, ticks[i].y, false, figure.y_label, cell.x + 4);
    draw_x_axis(canvas, *font, g, ticks[i].x, figure.x_label);
    for (const LineSeries& s : panel.series) draw_series(canvas, g, s);
    if (panel.reference) draw_reference(canvas, *font, g, *panel.reference, panel.reference_label);
    draw_frame(canvas, g.plot);
    const std::vector<LegendEntry> entries = chart::legend_entries(panel.series);
    if (figure.legend && chart::wants_legend(entries)) {
      const Point size = legend_size(*font, entries);
      draw_legend(canvas, *font, legend_corner(g, panel, size), entries);
    }
    out.panels.push_back(g);
  }
  return out;
}

}  // namespace eurosim::plot
