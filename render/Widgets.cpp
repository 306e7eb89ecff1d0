#include "render/Widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace eurosim::render {

std::string num(double value, int decimals, int width) {
  if (!std::isfinite(value)) return std::string(static_cast<std::size_t>(std::max(width - 1, 0)), ' ') + "-";
  char text[64];
  std::snprintf(text, sizeof text, "%*.*f", width, decimals, value);
  return text;
}

void value_bar(double value, double scale, Rgba colour, float height, bool centred) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = std::max(ImGui::GetContentRegionAvail().x, 20.0f);
  const float h = height > 0.0f ? height : ImGui::GetTextLineHeight();
  ImGui::Dummy(ImVec2(w, h));
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  if (!centred) {
    const float len = std::max(3.0f, static_cast<float>(std::clamp(value / scale, 0.0, 1.0)) * w);
    dl.AddRectFilled(ImVec2(std::floor(at.x), std::floor(at.y + 2)), ImVec2(std::floor(at.x + len), std::floor(at.y + h - 2)),
                     packed_abgr(colour));
    return;
  }
  const float mid = at.x + w / 2.0f;
  const float len = std::isfinite(value) && scale > 0.0 ? static_cast<float>(std::clamp(value / scale, -1.0, 1.0)) * (w / 2.0f) : 0.0f;
  // At least 3 px, so that every rated row shows a bar.
  const float x0 = len >= 0.0f ? mid : mid + std::min(len, -3.0f);
  const float x1 = len >= 0.0f ? mid + std::max(len, 3.0f) : mid;
  dl.AddRectFilled(ImVec2(x0, at.y + 2), ImVec2(x1, at.y + h - 2), packed_abgr(colour));
}

}  // namespace eurosim::render
