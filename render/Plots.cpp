#include "render/Plots.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::render {
namespace {

constexpr Rgba kPlotBackground{30, 32, 38};
constexpr Rgba kPlotAxis{120, 124, 134};
constexpr Rgba kNegative{40, 90, 200};
constexpr Rgba kPositive{200, 50, 40};
constexpr Rgba kPlotBox{30, 110, 230};        // box plots' boxes
constexpr Rgba kPlotReference{235, 120, 20};  // the reference line (the optimum)
constexpr float kLabelWidthPx = 190.0f;

ImU32 col(Rgba c) { return packed_abgr(c); }

/// Reserves a width × height item at the cursor and returns its top-left corner.
ImVec2 reserve(const char* id, float height_px, bool& hovered) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
  ImGui::InvisibleButton(id, ImVec2(width, height_px));
  hovered = ImGui::IsItemHovered();
  return at;
}

}  // namespace

Rgba diverging_colour(double v, double limit) {
  const double t = std::clamp(v / limit, -1.0, 1.0);
  return t < 0.0 ? mix(kWhite, kNegative, -t) : mix(kWhite, kPositive, t);
}

void line_chart(const char* id, const std::vector<LineSeries>& series, float height_px, const char* x_label,
                double x_scale, double y_min, double y_max) {
  bool hovered = false;
  const ImVec2 at = reserve(id, height_px, hovered);
  const float w = ImGui::GetItemRectSize().x;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  dl.AddRectFilled(at, ImVec2(at.x + w, at.y + height_px), col(kPlotBackground));
  std::size_t n = 0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const LineSeries& s : series) {
    n = std::max(n, s.values.size());
    for (double v : s.values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (y_min < y_max) {
    lo = y_min;
    hi = y_max;
  }
  if (n < 2 || !(lo <= hi)) {
    dl.AddText(ImVec2(at.x + 6, at.y + 6), col(kPlotAxis), "no data yet");
    return;
  }
  if (hi - lo < 1e-9) hi = lo + 1.0;
  const float pad = 4.0f;
  const auto px = [&](double i) { return at.x + pad + static_cast<float>(i / static_cast<double>(n - 1)) * (w - 2 * pad); };
  const auto py = [&](double v) {
    return at.y + height_px - pad - static_cast<float>((v - lo) / (hi - lo)) * (height_px - 2 * pad);
  };
  for (const LineSeries& s : series) {
    std::vector<ImVec2> pts;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (std::isfinite(s.values[i])) pts.push_back(ImVec2(px(static_cast<double>(i)), py(s.values[i])));
    }
    if (pts.size() >= 2) dl.AddPolyline(pts.data(), static_cast<int>(pts.size()), col(s.colour), 0, s.width_px);
  }
  char range[96];
  std::snprintf(range, sizeof range, "%.1f .. %.1f", lo, hi);
  dl.AddText(ImVec2(at.x + 6, at.y + 4), col(kPlotAxis), range);
  if (hovered) {
    const double mx = (ImGui::GetIO().MousePos.x - at.x - pad) / (w - 2 * pad);
    const auto i = static_cast<std::size_t>(std::clamp(std::lround(mx * static_cast<double>(n - 1)), 0L, static_cast<long>(n - 1)));
    ImGui::BeginTooltip();
    ImGui::Text("%s %.0f", x_label, static_cast<double>(i) * x_scale);
    for (const LineSeries& s : series) {
      if (i < s.values.size()) ImGui::Text("%s: %.2f", s.name.c_str(), s.values[i]);
    }
    ImGui::EndTooltip();
  }
}

void heat_map(const char* id, const std::vector<std::string>& row_names, const std::vector<std::string>& column_names,
              const std::vector<double>& values, float cell_height_px) {
  const std::size_t rows = row_names.size();
  const std::size_t cols = column_names.size();
  if (rows == 0 || cols == 0 || values.size() != rows * cols) {
    ImGui::TextDisabled("no weights yet");
    return;
  }
  double limit = 1e-9;
  for (double v : values) {
    if (std::isfinite(v)) limit = std::max(limit, std::abs(v));
  }
  bool hovered = false;
  const float height = cell_height_px * static_cast<float>(rows) + 16.0f;
  const ImVec2 at = reserve(id, height, hovered);
  const float w = ImGui::GetItemRectSize().x;
  const float cell_w = std::max(4.0f, (w - kLabelWidthPx) / static_cast<float>(cols));
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  for (std::size_t r = 0; r < rows; ++r) {
    const float y = at.y + static_cast<float>(r) * cell_height_px;
    dl.AddText(ImVec2(at.x, y), col(kPlotAxis), row_names[r].c_str());
    for (std::size_t c = 0; c < cols; ++c) {
      const float x = at.x + kLabelWidthPx + static_cast<float>(c) * cell_w;
      dl.AddRectFilled(ImVec2(x, y), ImVec2(x + cell_w - 1, y + cell_height_px - 1),
                       col(diverging_colour(values[r * cols + c], limit)));
    }
  }
  char scale[64];
  std::snprintf(scale, sizeof scale, "blue -%.3g .. white 0 .. red +%.3g", limit, limit);
  dl.AddText(ImVec2(at.x + kLabelWidthPx, at.y + cell_height_px * static_cast<float>(rows) + 2), col(kPlotAxis), scale);
  if (hovered) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const auto c = static_cast<long>((m.x - at.x - kLabelWidthPx) / cell_w);
    const auto r = static_cast<long>((m.y - at.y) / cell_height_px);
    if (c >= 0 && r >= 0 && static_cast<std::size_t>(c) < cols && static_cast<std::size_t>(r) < rows) {
      ImGui::SetTooltip("%s, %s: %.4f", row_names[static_cast<std::size_t>(r)].c_str(),
                        column_names[static_cast<std::size_t>(c)].c_str(),
                        values[static_cast<std::size_t>(r) * cols + static_cast<std::size_t>(c)]);
    }
  }
}

void box_plot(const char* id, const std::vector<Box>& boxes, float height_px, const char* y_label, double reference,
              bool show_reference) {
  if (boxes.empty()) {
    ImGui::TextDisabled("nothing evaluated yet");
    return;
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Box& b : boxes) {
    lo = std::min(lo, b.min);
    hi = std::max(hi, b.max);
  }
  if (show_reference) {
    lo = std::min(lo, reference);
    hi = std::max(hi, reference);
  }
  if (hi - lo < 1e-9) {
    lo -= 1.0;
    hi += 1.0;
  }
  bool hovered = false;
  const ImVec2 at = reserve(id, height_px, hovered);
  const float w = ImGui::GetItemRectSize().x;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  dl.AddRectFilled(at, ImVec2(at.x + w, at.y + height_px), col(kPlotBackground));
  const float label_h = 16.0f;
  const float top = at.y + 18.0f;
  const float bottom = at.y + height_px - label_h;
  const auto py = [&](double v) { return bottom - static_cast<float>((v - lo) / (hi - lo)) * (bottom - top); };
  const float slot = w / static_cast<float>(boxes.size());
  char text[96];
  std::snprintf(text, sizeof text, "%s %.1f .. %.1f", y_label, lo, hi);
  dl.AddText(ImVec2(at.x + 4, at.y + 2), col(kPlotAxis), text);
  if (show_reference) dl.AddLine(ImVec2(at.x, py(reference)), ImVec2(at.x + w, py(reference)), col(kPlotReference), 1.5f);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    const float cx = at.x + slot * (static_cast<float>(i) + 0.5f);
    const float half = std::min(30.0f, slot * 0.3f);
    dl.AddLine(ImVec2(cx, py(b.min)), ImVec2(cx, py(b.max)), col(kPlotAxis), 1.0f);
    dl.AddRectFilled(ImVec2(cx - half, py(b.q3)), ImVec2(cx + half, py(b.q1)), col(kPlotBox));
    dl.AddLine(ImVec2(cx - half, py(b.median)), ImVec2(cx + half, py(b.median)), col(kWhite), 2.0f);
    dl.AddText(ImVec2(cx - half, bottom + 1), col(kPlotAxis), b.name.c_str());
    if (hovered && std::abs(ImGui::GetIO().MousePos.x - cx) < slot / 2) {
      ImGui::SetTooltip("%s\nmax %.2f\nq3 %.2f\nmedian %.2f\nq1 %.2f\nmin %.2f", b.name.c_str(), b.max, b.q3, b.median,
                        b.q1, b.min);
    }
  }
}

}  // namespace eurosim::render
