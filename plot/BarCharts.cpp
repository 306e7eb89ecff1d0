#include "plot/Charts.h"
#include "plot/Frame.h"

#include <algorithm>
#include <cmath>

namespace eurosim::plot {

namespace {

using namespace detail;

constexpr Color kWhisker{60, 60, 60, 255};

double share_at(const StackedBarPanel& p, std::size_t bar, std::size_t segment) {
  if (bar >= p.shares.size() || segment >= p.shares[bar].size()) return 0;
  const double v = p.shares[bar][segment];
  return std::isfinite(v) && v > 0 ? v : 0;
}

TextStyle centred(Color colour) {
  TextStyle s;
  s.size_px = kSmallSize - 1;
  s.colour = colour;
  s.h = HAlign::centre;
  s.v = VAlign::middle;
  return s;
}

/// Dark text on light segments, white on dark ones.
Color label_colour(Color fill) {
  return 0.299 * fill.r + 0.587 * fill.g + 0.114 * fill.b > 150 ? theme::kText : kWhite;
}

void draw_stack(Canvas& canvas, const Font& font, const PanelGeometry& g, const StackedBarPanel& p, std::size_t bar,
                float half) {
  const float cx = g.x.to_px(static_cast<double>(bar) + 0.5);
  double base = 0;
  for (std::size_t s = 0; s < p.segments.size(); ++s) {
    const double share = share_at(p, bar, s);
    if (share <= 0) continue;
    const float top = g.y.to_px(base + share), bottom = g.y.to_px(base);
    const Color colour = palette(s);
    canvas.fill_rect({cx - half, top, 2 * half, bottom - top}, colour);
    if (base > 0) canvas.fill_rect({cx - half, std::round(bottom) - 0.5f, 2 * half, 1}, kWhite);
    if (bottom - top >= 14 && font.text_width("100%", kSmallSize - 1) < 2 * half - 2) {
      canvas.text(font, {cx, (top + bottom) / 2}, format_tick(share * 100, 0) + "%", centred(label_colour(colour)));
    }
    base += share;
  }
}

}  // namespace

Rendered render(const StackedBarFigure& figure) {
  std::string error;
  const Font* font = figure_font(error);
  if (font == nullptr) return failure(error);
  const bool any = std::any_of(figure.panels.begin(), figure.panels.end(), [](const StackedBarPanel& p) {
    return !p.bars.empty() && !p.segments.empty();
  });
  if (!any) return no_data(*font, figure.title);

  // 1. One 0-100 % axis (wider if a row sums past 1), one legend width and one label band for all panels.
  double top_share = 1;
  float legend_w = 0;
  for (const StackedBarPanel& p : figure.panels) {
    for (std::size_t b = 0; b < p.bars.size(); ++b) {
      double sum = 0;
      for (std::size_t s = 0; s < p.segments.size(); ++s) sum += share_at(p, b, s);
      top_share = std::max(top_share, sum);
    }
    std::vector<LegendEntry> entries;
    for (std::size_t s = 0; s < p.segments.size(); ++s) entries.push_back({p.segments[s], palette(s)});
    legend_w = std::max(legend_w, legend_size(*font, entries).x);
  }
  const Ticks ticks = nice_ticks(0, top_share, 7);
  const float left = 6 + widest_tick(*font, ticks, true) + 10;
  const float plot_w = std::max(40.0f, static_cast<float>(figure.panel_width) - left - 10);
  std::vector<CategoryLabels> labels;
  float band = 0;
  for (const StackedBarPanel& p : figure.panels) {
    labels.push_back(plan_category_labels(*font, p.bars, plot_w / static_cast<float>(std::max<std::size_t>(1, p.bars.size()))));
    band = std::max(band, labels.back().band);
  }
  const float cell_h = static_cast<float>(figure.panel_height) + std::max(0.0f, band - 30);
  const Grid grid(figure.panels.size(), figure.columns, static_cast<float>(figure.panel_width) + legend_w + 12, cell_h,
                  title_band(figure.title));
  Rendered out;
  out.canvas.emplace(static_cast<int>(grid.width()), static_cast<int>(grid.height(8)), kWhite);
  Canvas& canvas = *out.canvas;
  draw_figure_title(canvas, *font, figure.title);

  // 2. Each panel: axis, stacks, frame, labels, legend (top segment first, as stacked).
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const StackedBarPanel& p = figure.panels[i];
    const Rect cell = grid.cell(i);
    const float top = header_height("");
    PanelGeometry g;
    g.plot = {std::round(cell.x + left), std::round(cell.y + top), std::round(plot_w),
              std::round(std::max(40.0f, cell.h - top - band - 6))};
    g.x = {0, static_cast<double>(std::max<std::size_t>(1, p.bars.size())), g.plot.x, g.plot.right()};
    g.y = {ticks.lo, ticks.hi, g.plot.bottom(), g.plot.y};
    draw_panel_header(canvas, *font, {cell.x, cell.y, left + plot_w + 10, cell.h}, p.title, "");
    draw_y_axis(canvas, *font, g, ticks, true, "", 0);
    const float slot = g.plot.w / static_cast<float>(std::max<std::size_t>(1, p.bars.size()));
    for (std::size_t b = 0; b < p.bars.size(); ++b) draw_stack(canvas, *font, g, p, b, std::min(slot * 0.65f, 72.0f) / 2);
    draw_frame(canvas, g.plot);
    draw_category_labels(canvas, *font, labels[i], g);
    std::vector<LegendEntry> entries;
    for (std::size_t s = p.segments.size(); s-- > 0;) entries.push_back({p.segments[s], palette(s)});
    if (!entries.empty()) draw_legend(canvas, *font, {g.plot.right() + 12, g.plot.y}, entries);
    out.panels.push_back(g);
  }
  return out;
}

Rendered render(const BarFigure& figure) {
  std::string error;
  const Font* font = figure_font(error);
  if (font == nullptr) return failure(error);
  const std::size_t n = std::min(figure.bars.size(), figure.values.size());
  const auto whiskers = [&](std::size_t i) {
    return figure.whisker_lo.size() == figure.values.size() && figure.whisker_hi.size() == figure.values.size() &&
           std::isfinite(figure.whisker_lo[i]) && std::isfinite(figure.whisker_hi[i]);
  };
  Range range;
  range.add(0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(figure.values[i])) continue;
    any = true;
    range.add(figure.values[i]);
    if (whiskers(i)) range.add(figure.whisker_lo[i]), range.add(figure.whisker_hi[i]);
  }
  if (!any) return no_data(*font, figure.title);
  if (figure.reference) range.add(*figure.reference);

  // 1. Layout: the slots set the width, the labels the bottom band.
  const Ticks ticks = nice_ticks(range.lo, range.hi);
  const float left = (figure.y_label.empty() ? 6.0f : 24.0f) + widest_tick(*font, ticks, false) + 10;
  const float slot = static_cast<float>(std::max(16, figure.bar_slot_width));
  const float plot_w = slot * static_cast<float>(n);
  const CategoryLabels labels =
      plan_category_labels(*font, std::vector<std::string>(figure.bars.begin(), figure.bars.begin() + static_cast<std::ptrdiff_t>(n)), slot);
  const float top = title_band(figure.title) + 8;
  const float width = std::max(left + plot_w + 16, font->text_width(figure.title, kTitleSize) + 24);
  const float height = top + static_cast<float>(figure.panel_height) + std::max(0.0f, labels.band - 30);
  Rendered out;
  out.canvas.emplace(static_cast<int>(width), static_cast<int>(height), kWhite);
  Canvas& canvas = *out.canvas;
  draw_figure_title(canvas, *font, figure.title);
  PanelGeometry g;
  g.plot = {std::round(left), std::round(top), plot_w, std::round(std::max(40.0f, height - top - labels.band - 6))};
  g.x = {0, static_cast<double>(n), g.plot.x, g.plot.right()};
  g.y = {ticks.lo, ticks.hi, g.plot.bottom(), g.plot.y};

  // 2. Axis, bars from 0, whiskers, reference, frame, labels.
  draw_y_axis(canvas, *font, g, ticks, false, figure.y_label, 4);
  const float half = std::min(slot * 0.6f, 64.0f) / 2;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(figure.values[i])) continue;
    const float cx = g.x.to_px(static_cast<double>(i) + 0.5);
    const float y0 = g.y.to_px(0), y1 = g.y.to_px(figure.values[i]);
    canvas.fill_rect({cx - half, std::min(y0, y1), 2 * half, std::abs(y1 - y0)}, palette(0));
    if (!whiskers(i)) continue;
    const float lo = g.y.to_px(figure.whisker_lo[i]), hi = g.y.to_px(figure.whisker_hi[i]);
    canvas.line({cx, lo}, {cx, hi}, kWhisker, 1.5f);
    canvas.line({cx - half / 3, lo}, {cx + half / 3, lo}, kWhisker, 1.5f);
    canvas.line({cx - half / 3, hi}, {cx + half / 3, hi}, kWhisker, 1.5f);
  }
  if (figure.reference) draw_reference(canvas, *font, g, *figure.reference, figure.reference_label);
  draw_frame(canvas, g.plot);
  draw_category_labels(canvas, *font, labels, g);
  out.panels.push_back(g);
  return out;
}

}  // namespace eurosim::plot
