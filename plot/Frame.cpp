#include "plot/Frame.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace eurosim::plot::detail {

namespace {
constexpr float kTickGap = 5;  // between a tick label and the plot (px)

TextStyle style(float size, Color colour, HAlign h, VAlign v, bool vertical = false) {
  TextStyle s;
  s.size_px = size;
  s.colour = colour;
  s.h = h;
  s.v = v;
  s.vertical = vertical;
  return s;
}

float line_height(const Font& font, float size) { return std::ceil(font.ascent(size) + font.descent(size)); }
}  // namespace

const Font* figure_font(std::string& error) { return Font::shared(error); }

Rendered failure(std::string error) {
  Rendered r;
  r.error = std::move(error);
  return r;
}

Rendered no_data(const Font& font, const std::string& title) {
  const float top = title_band(title);
  Rendered r;
  r.canvas.emplace(320, static_cast<int>(top) + 90, kWhite);
  draw_figure_title(*r.canvas, font, title);
  r.canvas->text(font, {160, top + 40}, "no data", style(kPanelTitleSize, theme::kMutedText, HAlign::centre, VAlign::middle));
  return r;
}

float title_band(const std::string& title) { return title.empty() ? 8.0f : 36.0f; }

void draw_figure_title(Canvas& canvas, const Font& font, const std::string& title) {
  if (title.empty()) return;
  canvas.text(font, {static_cast<float>(canvas.width()) / 2, 10}, title,
              style(kTitleSize, theme::kText, HAlign::centre, VAlign::top));
}

Grid::Grid(std::size_t count, int columns_wanted, float cell_width, float cell_height, float top_px)
    : cell_w(cell_width), cell_h(cell_height), top(top_px), left(8) {
  const int n = static_cast<int>(std::max<std::size_t>(1, count));
  columns = std::clamp(columns_wanted, 1, n);
  rows = (n + columns - 1) / columns;
}

Rect Grid::cell(std::size_t index) const {
  const int i = static_cast<int>(index);
  return {left + cell_w * static_cast<float>(i % columns), top + cell_h * static_cast<float>(i / columns), cell_w, cell_h};
}

float header_height(const std::string& subtitle) { return subtitle.empty() ? 28.0f : 44.0f; }

void draw_panel_header(Canvas& canvas, const Font& font, Rect cell, const std::string& title,
                       const std::string& subtitle) {
  const float cx = cell.x + cell.w / 2;
  canvas.text(font, {cx, cell.y + 6}, title, style(kPanelTitleSize, theme::kText, HAlign::centre, VAlign::top));
  if (!subtitle.empty()) {
    canvas.text(font, {cx, cell.y + 24}, subtitle, style(kSmallSize, theme::kMutedText, HAlign::centre, VAlign::top));
  }
}

std::string tick_text(double value, const Ticks& ticks, bool percent) {
  if (!percent) return format_tick(value, ticks.decimals);
  return format_tick(value * 100, std::max(0, ticks.decimals - 2)) + "%";
}

float widest_tick(const Font& font, const Ticks& ticks, bool percent) {
  float w = 0;
  for (const double v : ticks.values) w = std::max(w, font.text_width(tick_text(v, ticks, percent), kSmallSize));
  return w;
}

float widest(const Font& font, const std::vector<std::string>& texts, float size_px) {
  float w = 0;
  for (const std::string& t : texts) w = std::max(w, font.text_width(t, size_px));
  return w;
}

void draw_frame(Canvas& canvas, Rect plot) {
  // Whole pixels so that the frame is crisp: it encloses the plot rectangle from outside.
  const Rect r{std::floor(plot.x) - 1, std::floor(plot.y) - 1, std::ceil(plot.w) + 2, std::ceil(plot.h) + 2};
  canvas.stroke_rect(r, theme::kAxis, 1);
}

void draw_y_axis(Canvas& canvas, const Font& font, const PanelGeometry& g, const Ticks& ticks, bool percent,
                 const std::string& label, float label_x) {
  for (const double v : ticks.values) {
    const float y = g.y.to_px(v);
    canvas.fill_rect({g.plot.x, std::floor(y), g.plot.w, 1}, theme::kGrid);
    canvas.fill_rect({g.plot.x - 4, std::floor(y), 4, 1}, theme::kAxis);
    canvas.text(font, {g.plot.x - kTickGap - 1, y}, tick_text(v, ticks, percent),
                style(kSmallSize, theme::kText, HAlign::right, VAlign::middle));
  }
  if (!label.empty()) {
    canvas.text(font, {label_x, g.plot.y + g.plot.h / 2}, label,
                style(kLabelSize, theme::kText, HAlign::centre, VAlign::top, true));
  }
}

void draw_x_axis(Canvas& canvas, const Font& font, const PanelGeometry& g, const Ticks& ticks,
                 const std::string& label) {
  for (const double v : ticks.values) {
    const float x = g.x.to_px(v);
    canvas.fill_rect({std::floor(x), g.plot.y, 1, g.plot.h}, theme::kGrid);
    canvas.fill_rect({std::floor(x), g.plot.bottom(), 1, 4}, theme::kAxis);
    canvas.text(font, {x, g.plot.bottom() + kTickGap}, tick_text(v, ticks, false),
                style(kSmallSize, theme::kText, HAlign::centre, VAlign::top));
  }
  if (!label.empty()) {
    canvas.text(font, {g.plot.x + g.plot.w / 2, g.plot.bottom() + kTickGap + line_height(font, kSmallSize) + 3},
                label, style(kLabelSize, theme::kText, HAlign::centre, VAlign::top));
  }
}

namespace {
/// Pixels in `box` already inked by data (neither background nor grid).
int ink_under(const Canvas& canvas, Rect box) {
  int count = 0;
  for (int y = static_cast<int>(box.y); y < static_cast<int>(box.bottom()); ++y) {
    for (int x = static_cast<int>(box.x); x < static_cast<int>(box.right()); ++x) {
      const Color c = canvas.at(x, y);
      count += (c != kWhite && c != theme::kGrid) ? 1 : 0;
    }
  }
  return count;
}
}  // namespace

void draw_reference(Canvas& canvas, const Font& font, const PanelGeometry& g, double value,
                    const std::string& label) {
  if (!std::isfinite(value)) return;
  const float y = g.y.to_px(value);
  canvas.dashed_line({g.plot.x, y}, {g.plot.right(), y}, theme::kReference, 1.5f, 7, 4);
  if (label.empty()) return;
  // The label goes above or below the line, at its right or left end: wherever it hides the least data
  // (first choice: above, at the right), and always inside the plot.
  struct Candidate {
    Point anchor;
    TextStyle style;
  };
  std::vector<Candidate> candidates;
  for (const bool above : {true, false}) {
    for (const bool right : {true, false}) {
      TextStyle s = style(kSmallSize - 1, theme::kReference, right ? HAlign::right : HAlign::left,
                          above ? VAlign::bottom : VAlign::top);
      candidates.push_back({{right ? g.plot.right() - 4 : g.plot.x + 4, above ? y - 2 : y + 3}, s});
    }
  }
  int best_ink = -1;
  Candidate best = candidates[0];
  for (const Candidate& c : candidates) {
    const Rect box = Canvas::text_box(font, c.anchor, label, c.style);
    if (box.y < g.plot.y || box.bottom() > g.plot.bottom()) continue;
    const int ink = ink_under(canvas, box);
    if (best_ink < 0 || ink < best_ink) best_ink = ink, best = c;
  }
  const Rect box = Canvas::text_box(font, best.anchor, label, best.style);
  canvas.fill_rect({box.x - 2, box.y, box.w + 4, box.h}, kWhite.with_alpha(210));
  canvas.text(font, best.anchor, label, best.style);
}

namespace {

/// `text` split in two at the break that makes the wider half narrowest: after a space (dropped), a hyphen,
/// slash or underscore, or between a lower-case and an upper-case letter.
std::vector<std::string> wrap_in_two(const Font& font, const std::string& text) {
  std::vector<std::string> best{text};
  float best_w = font.text_width(text, kSmallSize);
  for (std::size_t k = 1; k < text.size(); ++k) {
    const auto prev = static_cast<unsigned char>(text[k - 1]), next = static_cast<unsigned char>(text[k]);
    std::string first, second;
    if (prev == ' ') first = text.substr(0, k - 1), second = text.substr(k);
    else if (prev == '-' || prev == '/' || prev == '_' || (std::islower(prev) && std::isupper(next)))
      first = text.substr(0, k), second = text.substr(k);
    else continue;
    if (first.empty() || second.empty()) continue;
    const float w = std::max(font.text_width(first, kSmallSize), font.text_width(second, kSmallSize));
    if (w < best_w) best_w = w, best = {first, second};
  }
  return best;
}

}  // namespace

CategoryLabels plan_category_labels(const Font& font, const std::vector<std::string>& labels, float slot_px) {
  CategoryLabels plan;
  const float room = slot_px - 6;
  const float lh = line_height(font, kSmallSize);
  bool one_line = true, two_lines = true;
  for (const std::string& label : labels) {
    const bool fits = font.text_width(label, kSmallSize) <= room;
    plan.lines.push_back(fits ? std::vector<std::string>{label} : wrap_in_two(font, label));
    one_line = one_line && fits;
    two_lines = two_lines && widest(font, plan.lines.back(), kSmallSize) <= room;
  }
  if (one_line) {
    plan.mode = CategoryLabels::Mode::horizontal;
    plan.band = lh + 10;
  } else if (two_lines) {
    plan.mode = CategoryLabels::Mode::wrapped;
    plan.band = 2 * lh + 10;
  } else {
    plan.mode = CategoryLabels::Mode::vertical;
    for (std::size_t i = 0; i < labels.size(); ++i) plan.lines[i] = {labels[i]};
    plan.band = widest(font, labels, kSmallSize) + 12;
  }
  return plan;
}

void draw_category_labels(Canvas& canvas, const Font& font, const CategoryLabels& plan, const PanelGeometry& g) {
  const float lh = line_height(font, kSmallSize);
  for (std::size_t i = 0; i < plan.lines.size(); ++i) {
    const float x = g.x.to_px(static_cast<double>(i) + 0.5);
    const float y = g.plot.bottom() + kTickGap + 1;
    if (plan.mode == CategoryLabels::Mode::vertical) {
      canvas.text(font, {x, y}, plan.lines[i][0], style(kSmallSize, theme::kText, HAlign::right, VAlign::middle, true));
      continue;
    }
    for (std::size_t k = 0; k < plan.lines[i].size(); ++k) {
      canvas.text(font, {x, y + lh * static_cast<float>(k)}, plan.lines[i][k],
                  style(kSmallSize, theme::kText, HAlign::centre, VAlign::top));
    }
  }
}

namespace {
constexpr float kLegendPad = 6, kLegendRow = 16, kLegendSample = 18;
}  // namespace

Point legend_size(const Font& font, const std::vector<LegendEntry>& entries) {
  float w = 0;
  for (const LegendEntry& e : entries) w = std::max(w, font.text_width(e.label, kSmallSize));
  return {std::ceil(w + kLegendSample + 6 + 2 * kLegendPad),
          kLegendRow * static_cast<float>(entries.size()) + 2 * kLegendPad - 2};
}

void draw_legend(Canvas& canvas, const Font& font, Point top_left, const std::vector<LegendEntry>& entries) {
  const Point size = legend_size(font, entries);
  const Rect box{std::floor(top_left.x), std::floor(top_left.y), size.x, size.y};
  canvas.fill_rect(box, kWhite.with_alpha(225));
  canvas.stroke_rect(box, theme::kGrid, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const float cy = box.y + kLegendPad + kLegendRow * static_cast<float>(i) + kLegendRow / 2 - 1;
    const float x = box.x + kLegendPad;
    if (entries[i].line) canvas.line({x, cy}, {x + kLegendSample, cy}, entries[i].colour, 2.5f);
    else canvas.fill_rect({x + 3, cy - 5, kLegendSample - 6, 10}, entries[i].colour);
    canvas.text(font, {x + kLegendSample + 6, cy}, entries[i].label,
                style(kSmallSize, theme::kText, HAlign::left, VAlign::middle));
  }
}

}  // namespace eurosim::plot::detail
