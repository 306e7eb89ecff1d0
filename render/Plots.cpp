#include "render/Plots.h"

#include <imgui.h>
#include <imgui_internal.h>  // SetItemUsingMouseWheel: the wheel zooms a chart with a view

#include <algorithm>
#include <cmath>

namespace eurosim::render {
namespace {

using namespace chart_theme;

constexpr float kGap = 4.0f;           // between labels and what they label (px)
constexpr float kLegendSample = 14.0f;  // a legend entry's line sample (px)

ImU32 col(Rgba c) { return packed_abgr(c); }
ImU32 col(chart::Colour c) { return packed_abgr(to_rgba(c)); }

/// Reserves a full-width × height item at the cursor and returns its top-left corner.
ImVec2 reserve(const char* id, float height_px, bool& hovered) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
  ImGui::InvisibleButton(id, ImVec2(width, height_px));
  hovered = ImGui::IsItemHovered();
  return at;
}

/// The plot rectangle of a chart in whole pixels, with its two axes' ticks: x0, y0 the first pixel inside,
/// x1, y1 one past the last.
struct Plot {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  chart::Ticks x, y;  // x unused by category axes
  float px(double v) const { return x0 + static_cast<float>((v - x.lo) / (x.hi - x.lo)) * (x1 - x0); }
  float py(double v) const { return y1 - static_cast<float>((v - y.lo) / (y.hi - y.lo)) * (y1 - y0); }
};

float widest_tick(const chart::Ticks& t) {
  float w = 0;
  for (const double v : t.values) w = std::max(w, ImGui::CalcTextSize(chart::tick_label(v, t).c_str()).x);
  return w;
}

/// Background, grid lines at the inner ticks, the frame just outside the plot.
void draw_frame(ImDrawList& dl, const Plot& p, bool x_grid) {
  dl.AddRectFilled(ImVec2(p.x0, p.y0), ImVec2(p.x1, p.y1), col(kPlotBackground));
  for (const double v : p.y.values) {
    const float y = std::floor(p.py(v));
    if (y > p.y0 && y < p.y1 - 1) dl.AddRectFilled(ImVec2(p.x0, y), ImVec2(p.x1, y + 1), col(kGrid));
  }
  for (const double v : x_grid ? p.x.values : std::vector<double>{}) {
    const float x = std::floor(p.px(v));
    if (x > p.x0 && x < p.x1 - 1) dl.AddRectFilled(ImVec2(x, p.y0), ImVec2(x + 1, p.y1), col(kGrid));
  }
  dl.AddRect(ImVec2(p.x0 - 1, p.y0 - 1), ImVec2(p.x1 + 1, p.y1 + 1), col(kAxis));
}

/// Tick marks left of the frame at the model's y ticks, right-aligned labels beside them.
void draw_y_ticks(ImDrawList& dl, const Plot& p) {
  const float h = ImGui::GetTextLineHeight();
  for (const double v : p.y.values) {
    const float y = std::clamp(std::floor(p.py(v)), p.y0 - 1, p.y1);
    dl.AddRectFilled(ImVec2(p.x0 - 1 - kTickLength, y), ImVec2(p.x0 - 1, y + 1), col(kAxis));
    const std::string label = chart::tick_label(v, p.y);
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    dl.AddText(ImVec2(p.x0 - 1 - kTickLength - kGap - w, y - h / 2), col(kAxis), label.c_str());
  }
}

/// Tick marks under the frame at the model's x ticks, centred labels under them.
void draw_x_ticks(ImDrawList& dl, const Plot& p) {
  for (const double v : p.x.values) {
    const float x = std::clamp(std::floor(p.px(v)), p.x0 - 1, p.x1);
    dl.AddRectFilled(ImVec2(x, p.y1 + 1), ImVec2(x + 1, p.y1 + 1 + kTickLength), col(kAxis));
    const std::string label = chart::tick_label(v, p.x);
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    dl.AddText(ImVec2(x - w / 2, p.y1 + 2 + kTickLength), col(kAxis), label.c_str());
  }
}

/// Where each legend entry goes when the entries flow left to right in rows of at most `width`; returns
/// the rows' total height.
float legend_layout(const std::vector<chart::LegendEntry>& entries, float width, std::vector<ImVec2>& at) {
  const float h = ImGui::GetTextLineHeight() + 2;
  float x = 0, y = 0;
  for (const chart::LegendEntry& e : entries) {
    const float w = kLegendSample + kGap + ImGui::CalcTextSize(e.label.c_str()).x + 3 * kGap;
    if (x > 0 && x + w > width) x = 0, y += h;
    at.push_back(ImVec2(x, y));
    x += w;
  }
  return entries.empty() ? 0 : y + h;
}

void draw_legend(ImDrawList& dl, ImVec2 origin, const std::vector<chart::LegendEntry>& entries,
                 const std::vector<ImVec2>& at) {
  const float h = ImGui::GetTextLineHeight();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ImVec2 p(origin.x + at[i].x, origin.y + at[i].y);
    const float cy = std::floor(p.y + h / 2);
    if (entries[i].line) {
      dl.AddRectFilled(ImVec2(p.x, cy - 1), ImVec2(p.x + kLegendSample, cy + 1), col(entries[i].colour));
    } else {
      dl.AddRectFilled(ImVec2(p.x + 2, cy - 4), ImVec2(p.x + kLegendSample - 2, cy + 4), col(entries[i].colour));
    }
    dl.AddText(ImVec2(p.x + kLegendSample + kGap, p.y), col(kAxis), entries[i].label.c_str());
  }
}

void dashed_line(ImDrawList& dl, ImVec2 a, float x_end, Rgba colour) {
  for (float x = a.x; x < x_end; x += 10.0f) {
    dl.AddLine(ImVec2(x, a.y), ImVec2(std::min(x + 6.0f, x_end), a.y), col(colour), 1.5f);
  }
}

/// The x axis a line chart draws: the full axis, or the view's part of it with the ticks inside it.
chart::Ticks visible_x_ticks(const chart::Ticks& full, const chart::XView* view) {
  if (view == nullptr || !view->zoomed()) return full;
  const auto [v0, v1] = view->visible(full.lo, full.hi);
  chart::Ticks t = chart::nice_ticks(v0, v1);
  t.values.erase(std::remove_if(t.values.begin(), t.values.end(), [&](double v) { return v < v0 || v > v1; }), t.values.end());
  t.lo = v0;
  t.hi = v1;
  return t;
}

/// The y range of the decimated points inside [x.lo, x.hi] (each column's extremes: the visible range exactly).
chart::Range visible_y(const std::vector<chart::Series>& series, const std::vector<std::vector<std::size_t>>& kept,
                       const chart::Ticks& x) {
  chart::Range r;
  for (std::size_t k = 0; k < series.size(); ++k) {
    for (const std::size_t i : kept[k]) {
      if (i != chart::kBreak && series[k].x[i] >= x.lo && series[k].x[i] <= x.hi) r.add(series[k].y[i]);
    }
  }
  return r;
}

/// The mouse over a chart with a view: wheel zooms around the pointer, drag pans, double-click resets.
void steer_view(chart::XView& view, const chart::Ticks& full, const Plot& p, bool hovered) {
  const ImGuiIO& io = ImGui::GetIO();
  const double per_px = (p.x.hi - p.x.lo) / static_cast<double>(p.x1 - p.x0);
  if (hovered && io.MouseWheel != 0.0f) {
    const double at = p.x.lo + (io.MousePos.x - p.x0) * per_px;
    view.zoom(at, std::pow(0.8, static_cast<double>(io.MouseWheel)), full.lo, full.hi);
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    view.pan(-static_cast<double>(io.MouseDelta.x) * per_px, full.lo, full.hi);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) view.reset();
}

}  // namespace

void line_chart(const char* id, const std::vector<chart::Series>& series, float height_px, const chart::AxisTitle& x,
                const chart::AxisTitle& y, std::optional<std::pair<double, double>> x_span, std::optional<double> cursor_x,
                chart::XView* view) {
  bool hovered = false;
  const ImVec2 at = reserve(id, height_px, hovered);
  if (view != nullptr) ImGui::SetItemUsingMouseWheel();  // the wheel zooms the chart, not scrolls the panel
  const float w = ImGui::GetItemRectSize().x;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const float fh = ImGui::GetTextLineHeight();
  const bool any = std::any_of(series.begin(), series.end(), [](const chart::Series& s) { return s.points() >= 2; });
  if (!any) {
    dl.AddText(ImVec2(at.x + 6, at.y + 6), col(kAxis), "no data yet");
    return;
  }
  // 1. The model's axes and legend; margins from the measured tick labels. The x axis is the view's part
  //    of the full one; y spans the decimated points in view (each column's extremes: exactly the visible
  //    range), widened by bands. line_ticks reads every point, so only when the data decide the x axis or
  //    bands widen y.
  const bool span = x_span && x_span->second > x_span->first;
  const bool bands = std::any_of(series.begin(), series.end(), [](const chart::Series& s) { return s.has_band(); });
  const chart::LineTicks ticks = span && !bands ? chart::LineTicks{} : chart::line_ticks(series);
  const std::vector<chart::LegendEntry> entries = chart::legend_entries(series);
  std::vector<ImVec2> legend_at;
  const float legend_h = chart::wants_legend(entries) ? legend_layout(entries, w - 8, legend_at) : 0.0f;
  const std::string y_title = y.text();
  dl.AddText(at, col(kAxis), y_title.c_str());
  const chart::Ticks full_x = span ? chart::nice_ticks(x_span->first, x_span->second) : ticks.x;
  Plot p;
  p.x = visible_x_ticks(full_x, view);
  std::vector<std::vector<std::size_t>> kept;  // at most 2 points per pixel of the item's width
  for (const chart::Series& s : series) kept.push_back(chart::decimate(s.x, s.y, p.x.lo, p.x.hi, std::max(1, static_cast<int>(w))));
  const chart::Range in_view = visible_y(series, kept, p.x);
  p.y = (bands && !(view != nullptr && view->zoomed())) || in_view.empty ? ticks.y : chart::nice_ticks(in_view);
  p.x0 = std::round(at.x + widest_tick(p.y) + kGap + kTickLength + 2);
  p.x1 = std::round(at.x + w - std::max(8.0f, widest_tick(p.x) / 2 + 2));
  p.y0 = std::round(at.y + fh + 2 + legend_h + kGap);
  p.y1 = std::round(at.y + height_px - 2 * fh - kTickLength - 6);
  if (p.x1 - p.x0 < 20 || p.y1 - p.y0 < 20) return;
  if (legend_h > 0) draw_legend(dl, ImVec2(at.x + 8, at.y + fh + 2), entries, legend_at);
  // 2. Frame and ticks, the decimated lines clipped to the plot, the x title under the tick labels.
  draw_frame(dl, p, true);
  draw_y_ticks(dl, p);
  draw_x_ticks(dl, p);
  const std::string x_title = x.text();
  dl.AddText(ImVec2(p.x0 + (p.x1 - p.x0 - ImGui::CalcTextSize(x_title.c_str()).x) / 2, p.y1 + kTickLength + fh + 4),
             col(kAxis), x_title.c_str());
  dl.PushClipRect(ImVec2(p.x0, p.y0), ImVec2(p.x1, p.y1), true);
  std::vector<ImVec2> pts;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const chart::Series& s = series[k];
    // A line denser than one point per pixel column is drawn as one bar per column, from its lowest to its
    // highest point (and to where the line came from): what the zigzag between the column extremes would
    // cover, with half the quads and no anti-aliased fringes for the software rasteriser.
    if (static_cast<float>(kept[k].size()) > p.x1 - p.x0) {
      const float half = static_cast<float>(s.width) / 2;
      bool open = false;  // a column is being gathered
      float column = 0, lo = 0, hi = 0, last = 0;
      const auto bar = [&] {
        if (open) dl.AddRectFilled(ImVec2(column, lo - half), ImVec2(column + 2 * half, hi + half), col(s.colour));
      };
      for (const std::size_t i : kept[k]) {
        if (i == chart::kBreak) {
          bar();
          open = false;
          continue;
        }
        const float x = std::floor(p.px(s.x[i]));
        const float y = p.py(s.y[i]);
        if (open && x == column) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        } else {
          const bool joined = open;
          bar();
          column = x;
          lo = joined ? std::min(last, y) : y;
          hi = joined ? std::max(last, y) : y;
          open = true;
        }
        last = y;
      }
      bar();
      continue;
    }
    const auto flush = [&] {
      if (pts.size() >= 2) dl.AddPolyline(pts.data(), static_cast<int>(pts.size()), col(s.colour), 0, static_cast<float>(s.width));
      pts.clear();
    };
    for (const std::size_t i : kept[k]) {
      if (i == chart::kBreak) flush();
      else pts.push_back(ImVec2(p.px(s.x[i]), p.py(s.y[i])));
    }
    flush();
  }
  if (cursor_x && std::isfinite(*cursor_x)) {
    const float cx = std::round(p.px(*cursor_x));
    dl.AddLine(ImVec2(cx, p.y0), ImVec2(cx, p.y1), col(kAxis), 1.5f);
  }
  dl.PopClipRect();
  if (view != nullptr) steer_view(*view, full_x, p, hovered);
  if (!hovered) return;
  // 3. The tooltip: every series' point nearest the cursor's x.
  const double mx = p.x.lo + (ImGui::GetIO().MousePos.x - p.x0) / (p.x1 - p.x0) * (p.x.hi - p.x.lo);
  ImGui::BeginTooltip();
  ImGui::Text("%s %.*f", x.label.c_str(), std::max(0, p.x.decimals), mx);
  for (const chart::Series& s : series) {
    const std::size_t best = chart::nearest_point(s.x, mx);
    if (best < s.points() && !s.label.empty()) ImGui::Text("%s: %.2f", s.label.c_str(), s.y[best]);
  }
  if (view != nullptr) ImGui::TextDisabled("wheel: zoom, drag: pan, double-click: whole span");
  ImGui::EndTooltip();
}

std::vector<chart::Series> learning_curves(const std::vector<workbench::RunView>& runs, double episodes_per_point) {
  std::vector<chart::Series> out;
  for (const workbench::RunView& r : runs) {
    if (r.curve.empty()) continue;
    chart::Series raw, average;
    for (std::size_t i = 0; i < r.curve.size(); ++i) raw.x.push_back(static_cast<double>(i + 1) * episodes_per_point);
    average.x = raw.x;
    raw.y = r.curve;
    average.y = r.curve_average;
    average.label = "run " + std::to_string(r.run);
    average.colour = chart::palette(static_cast<std::size_t>(r.run));
    average.width = 2.0;
    raw.colour = average.colour.with_alpha(110);
    raw.width = 1.0;
    out.push_back(std::move(raw));
    out.push_back(std::move(average));
  }
  return out;
}

void heat_map(const char* id, const std::vector<std::string>& row_names, const std::vector<std::string>& column_names,
              const std::vector<double>& values, float cell_height_px, const std::string& colour_label) {
  const std::size_t rows = row_names.size();
  const std::size_t cols = column_names.size();
  if (rows == 0 || cols == 0 || values.size() != rows * cols) {
    ImGui::TextDisabled("no weights yet");
    return;
  }
  // 1. The model's scale and the layout: names left and above, the colour bar right, the caption under it.
  const chart::DivergingScale scale = chart::DivergingScale::fitted(values);
  const std::vector<double> bar_ticks = scale.ticks();
  float label_w = 0, tick_w = 0;
  for (const std::string& r : row_names) label_w = std::max(label_w, ImGui::CalcTextSize(r.c_str()).x);
  for (const double v : bar_ticks) tick_w = std::max(tick_w, ImGui::CalcTextSize(chart::format_tick(v, scale.tick_decimals()).c_str()).x);
  const float fh = ImGui::GetTextLineHeight();
  const float grid_h = cell_height_px * static_cast<float>(rows);
  const float bar_h = std::max(grid_h, 6 * fh);
  bool hovered = false;
  const ImVec2 at = reserve(id, fh + 2 + bar_h + fh + 6, hovered);
  const float w = ImGui::GetItemRectSize().x;
  const float bar_area = 12 + 12 + kTickLength + kGap + tick_w + 4;
  const float gx = std::round(at.x + label_w + kGap + 2), gy = std::round(at.y + fh + 2);
  const float cell_w = std::clamp(std::floor((w - (gx - at.x) - bar_area) / static_cast<float>(cols)), 4.0f, 40.0f);
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  // 2. Row names, every column name that fits, the cells.
  float next_free = gx;
  for (std::size_t c = 0; c < cols; ++c) {
    const float tw = ImGui::CalcTextSize(column_names[c].c_str()).x;
    const float x = gx + cell_w * (static_cast<float>(c) + 0.5f) - tw / 2;
    if (x < next_free) continue;
    dl.AddText(ImVec2(x, at.y), col(kAxis), column_names[c].c_str());
    next_free = x + tw + kGap;
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const float y = gy + static_cast<float>(r) * cell_height_px;
    dl.AddText(ImVec2(at.x, y + (cell_height_px - fh) / 2), col(kAxis), row_names[r].c_str());
    for (std::size_t c = 0; c < cols; ++c) {
      const float x = gx + static_cast<float>(c) * cell_w;
      dl.AddRectFilled(ImVec2(x, y), ImVec2(x + cell_w - 1, y + cell_height_px - 1), col(scale.colour(values[r * cols + c])));
    }
  }
  // 3. The colour bar: -limit at the bottom, +limit at the top, one pixel row per colour, the model's ticks.
  const float bx = gx + cell_w * static_cast<float>(cols) + 12, bw = 12;
  for (int k = 0; k < static_cast<int>(bar_h); ++k) {
    const double t = 1 - (k + 0.5) / static_cast<double>(bar_h);
    dl.AddRectFilled(ImVec2(bx, gy + static_cast<float>(k)), ImVec2(bx + bw, gy + static_cast<float>(k) + 1),
                     col(scale.colour((2 * t - 1) * scale.limit)));
  }
  dl.AddRect(ImVec2(bx - 1, gy - 1), ImVec2(bx + bw + 1, gy + bar_h + 1), col(kAxis));
  for (const double v : bar_ticks) {
    const float y = std::clamp(std::floor(gy + bar_h - static_cast<float>((v + scale.limit) / (2 * scale.limit)) * bar_h), gy - 1, gy + bar_h);
    dl.AddRectFilled(ImVec2(bx + bw + 1, y), ImVec2(bx + bw + 1 + kTickLength, y + 1), col(kAxis));
    dl.AddText(ImVec2(bx + bw + 1 + kTickLength + kGap, y - fh / 2), col(kAxis), chart::format_tick(v, scale.tick_decimals()).c_str());
  }
  const std::string caption = (colour_label.empty() ? std::string() : colour_label + ": ") + "blue < 0 < red";
  dl.AddText(ImVec2(gx, gy + bar_h + 4), col(kAxis), caption.c_str());
  if (!hovered) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const auto c = static_cast<long>(std::floor((m.x - gx) / cell_w));
  const auto r = static_cast<long>(std::floor((m.y - gy) / cell_height_px));
  if (c >= 0 && r >= 0 && static_cast<std::size_t>(c) < cols && static_cast<std::size_t>(r) < rows) {
    ImGui::SetTooltip("%s, %s: %.4f", row_names[static_cast<std::size_t>(r)].c_str(),
                      column_names[static_cast<std::size_t>(c)].c_str(),
                      values[static_cast<std::size_t>(r) * cols + static_cast<std::size_t>(c)]);
  }
}

void box_plot(const char* id, const std::vector<chart::BoxItem>& boxes, float height_px, const chart::AxisTitle& y,
              std::optional<double> reference, const std::string& reference_label) {
  if (std::none_of(boxes.begin(), boxes.end(), [](const chart::BoxItem& b) { return chart::drawable(b); })) {
    ImGui::TextDisabled("nothing evaluated yet");
    return;
  }
  bool hovered = false;
  const ImVec2 at = reserve(id, height_px, hovered);
  const float w = ImGui::GetItemRectSize().x;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const float fh = ImGui::GetTextLineHeight();
  // 1. The model's value axis; the categories share the width.
  Plot p;
  p.y = chart::box_ticks(boxes, reference);
  p.x0 = std::round(at.x + widest_tick(p.y) + kGap + kTickLength + 2);
  p.x1 = std::round(at.x + w - 8);
  p.y0 = std::round(at.y + fh + kGap + 2);
  p.y1 = std::round(at.y + height_px - fh - kGap - 2);
  if (p.x1 - p.x0 < 20 || p.y1 - p.y0 < 20) return;
  const std::string y_title = y.text();
  dl.AddText(at, col(kAxis), y_title.c_str());
  draw_frame(dl, p, false);
  draw_y_ticks(dl, p);
  // 2. The boxes in the model's colours, their labels under the plot.
  const float slot = (p.x1 - p.x0) / static_cast<float>(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const chart::BoxItem& b = boxes[i];
    const float cx = std::floor(p.x0 + slot * (static_cast<float>(i) + 0.5f)) + 0.5f;
    const float tw = ImGui::CalcTextSize(b.label.c_str()).x;
    dl.AddText(ImVec2(cx - std::min(tw, slot) / 2, p.y1 + kGap), col(kAxis), b.label.c_str(),
               b.label.c_str() + b.label.size());
    if (!chart::drawable(b)) continue;
    const float half = std::min(28.0f, slot * 0.28f);
    const Rgba colour = to_rgba(chart::palette(i));
    dl.AddLine(ImVec2(cx, p.py(b.stats.min)), ImVec2(cx, p.py(b.stats.max)), col(kAxis), 1.0f);
    for (const double v : {b.stats.min, b.stats.max}) {
      dl.AddLine(ImVec2(cx - half / 2, p.py(v)), ImVec2(cx + half / 2, p.py(v)), col(kAxis), 1.0f);
    }
    dl.AddRectFilled(ImVec2(cx - half, p.py(b.stats.q3)), ImVec2(cx + half, p.py(b.stats.q1)), col(mix(colour, kPlotBackground, 0.55)));
    dl.AddRect(ImVec2(cx - half, p.py(b.stats.q3)), ImVec2(cx + half, p.py(b.stats.q1)), col(colour), 0.0f, 0, 1.5f);
    dl.AddLine(ImVec2(cx - half, p.py(b.stats.median)), ImVec2(cx + half, p.py(b.stats.median)), col(kWhite), 2.0f);
    if (std::isfinite(b.mean)) {
      const float my = p.py(b.mean), r = 4.0f;
      dl.AddQuadFilled(ImVec2(cx, my - r), ImVec2(cx + r, my), ImVec2(cx, my + r), ImVec2(cx - r, my), col(kWhite));
    }
    if (hovered && std::abs(ImGui::GetIO().MousePos.x - cx) < slot / 2) {
      ImGui::SetTooltip("%s\nmax %.2f\nq3 %.2f\nmedian %.2f\nq1 %.2f\nmin %.2f\nn %d", b.label.c_str(), b.stats.max,
                        b.stats.q3, b.stats.median, b.stats.q1, b.stats.min, b.stats.count);
    }
  }
  // 3. The reference line over the boxes, its label above its right end.
  if (reference && std::isfinite(*reference)) {
    const float ry = p.py(*reference);
    dashed_line(dl, ImVec2(p.x0, ry), p.x1, kReference);
    const float tw = ImGui::CalcTextSize(reference_label.c_str()).x;
    dl.AddText(ImVec2(p.x1 - tw - 2, std::max(p.y0, ry - fh - 1)), col(kReference), reference_label.c_str());
  }
}

}  // namespace eurosim::render
