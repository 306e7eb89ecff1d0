#include "plot/Charts.h"
#include "plot/Frame.h"

#include <algorithm>
#include <cmath>

namespace eurosim::plot {

namespace {

using namespace detail;

constexpr Color kWhisker{90, 90, 90, 255};
constexpr float kRightMargin = 14;

using chart::BoxItem;
using chart::drawable;

std::string box_subtitle(const BoxPanel& panel) {
  int lo = 0, hi = 0;
  bool any = false;
  for (const BoxItem& b : panel.boxes) {
    if (b.stats.count <= 0) continue;
    lo = any ? std::min(lo, b.stats.count) : b.stats.count;
    hi = any ? std::max(hi, b.stats.count) : b.stats.count;
    any = true;
  }
  std::string n;
  if (any) n = "n = " + std::to_string(lo) + (hi != lo ? "\u2013" + std::to_string(hi) : "") + " per box   ";
  return n + "\u25C7 mean";
}

void draw_box(Canvas& canvas, const PanelGeometry& g, const BoxItem& b, std::size_t index, float slot) {
  const float cx = g.x.to_px(static_cast<double>(index) + 0.5);
  const float half = std::min(slot * 0.55f, 56.0f) / 2;
  const auto y = [&](double v) { return g.y.to_px(v); };
  const auto whisker = [&](double from, double to) {
    if (!std::isfinite(from) || !std::isfinite(to)) return;
    canvas.line({cx, y(from)}, {cx, y(to)}, kWhisker, 1.2f);
    canvas.line({cx - half / 2, y(to)}, {cx + half / 2, y(to)}, kWhisker, 1.2f);
  };
  whisker(std::isfinite(b.stats.q1) ? b.stats.q1 : b.stats.median, b.stats.min);
  whisker(std::isfinite(b.stats.q3) ? b.stats.q3 : b.stats.median, b.stats.max);
  const Color colour = palette(index);
  if (std::isfinite(b.stats.q1) && std::isfinite(b.stats.q3)) {
    const float top = std::min(y(b.stats.q1), y(b.stats.q3)), bottom = std::max(y(b.stats.q1), y(b.stats.q3));
    canvas.fill_rect({cx - half, top, 2 * half, bottom - top}, colour.with_alpha(80));
    canvas.polyline({{cx - half, top}, {cx + half, top}, {cx + half, bottom}, {cx - half, bottom}, {cx - half, top}},
                    colour, 1.5f);
  }
  canvas.line({cx - half, y(b.stats.median)}, {cx + half, y(b.stats.median)}, theme::kMedian, 2);
  if (std::isfinite(b.mean)) {
    const float my = y(b.mean), r = 4.5f;
    const std::vector<Point> diamond{{cx, my - r}, {cx + r, my}, {cx, my + r}, {cx - r, my}, {cx, my - r}};
    canvas.fill_polygon(diamond, kWhite);
    canvas.polyline(diamond, theme::kMedian, 1.2f);
  }
}

}  // namespace

Rendered render(const BoxPlotFigure& figure) {
  std::string error;
  const Font* font = figure_font(error);
  if (font == nullptr) return failure(error);
  const bool any = std::any_of(figure.panels.begin(), figure.panels.end(), [](const BoxPanel& p) {
    return std::any_of(p.boxes.begin(), p.boxes.end(), drawable);
  });
  if (!any) return no_data(*font, figure.title);

  // 1. Axes and label layouts first: the widest tick label sets the left margin of every panel, the deepest
  //    box labels the bottom margin, so that all panels share one plot size.
  std::vector<Ticks> ticks;
  float tick_w = 0;
  for (const BoxPanel& panel : figure.panels) {
    ticks.push_back(chart::box_ticks(panel.boxes, panel.reference));
    tick_w = std::max(tick_w, widest_tick(*font, ticks.back(), false));
  }
  const float left = (figure.y_label.empty() ? 6.0f : 24.0f) + tick_w + 10;
  const float plot_w = std::max(40.0f, static_cast<float>(figure.panel_width) - left - kRightMargin);
  std::vector<CategoryLabels> labels;
  float band = 0;
  for (const BoxPanel& panel : figure.panels) {
    std::vector<std::string> names;
    for (const BoxItem& b : panel.boxes) names.push_back(b.label);
    labels.push_back(plan_category_labels(*font, names, plot_w / static_cast<float>(std::max<std::size_t>(1, names.size()))));
    band = std::max(band, labels.back().band);
  }

  // 2. The canvas: panel cells in a grid under the title.
  const float cell_h = static_cast<float>(figure.panel_height) + std::max(0.0f, band - 30);
  const Grid grid(figure.panels.size(), figure.columns, static_cast<float>(figure.panel_width), cell_h,
                  title_band(figure.title));
  Rendered out;
  out.canvas.emplace(static_cast<int>(grid.width()), static_cast<int>(grid.height(8)), kWhite);
  Canvas& canvas = *out.canvas;
  draw_figure_title(canvas, *font, figure.title);

  // 3. Each panel: header, axis, boxes, reference line, frame, labels.
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const BoxPanel& panel = figure.panels[i];
    const Rect cell = grid.cell(i);
    const std::string subtitle = box_subtitle(panel);
    const float top = header_height(subtitle);
    PanelGeometry g;
    g.plot = {std::round(cell.x + left), std::round(cell.y + top), std::round(plot_w),
              std::round(std::max(40.0f, cell.h - top - band - 6))};
    g.y = {ticks[i].lo, ticks[i].hi, g.plot.bottom(), g.plot.y};
    g.x = {0, static_cast<double>(std::max<std::size_t>(1, panel.boxes.size())), g.plot.x, g.plot.right()};
    draw_panel_header(canvas, *font, cell, panel.title, subtitle);
    draw_y_axis(canvas, *font, g, ticks[i], false, figure.y_label, cell.x + 4);
    const float slot = g.plot.w / static_cast<float>(std::max<std::size_t>(1, panel.boxes.size()));
    for (std::size_t k = 0; k < panel.boxes.size(); ++k) {
      if (drawable(panel.boxes[k])) draw_box(canvas, g, panel.boxes[k], k, slot);
    }
    if (panel.reference) draw_reference(canvas, *font, g, *panel.reference, panel.reference_label);
    draw_frame(canvas, g.plot);
    draw_category_labels(canvas, *font, labels[i], g);
    out.panels.push_back(g);
  }
  return out;
}

}  // namespace eurosim::plot
