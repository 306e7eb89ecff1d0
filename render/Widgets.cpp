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

bool drag_left_edge(const char* id, const Viewport& panel, double& width_px) {
  // Debian's ImGui 1.86 has no docking: the handle is a borderless window of its own, so that it gets the
  // mouse before the board and the panel beneath it (the panel never comes to the front: a window created
  // after it without NoBringToFrontOnFocus stays above it).
  ImGui::SetNextWindowPos(im(panel.x_px - kEdgeHandleHalfPx, panel.y_px));
  ImGui::SetNextWindowSize(im(2.0 * kEdgeHandleHalfPx, panel.height_px));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  bool dragging = false;
  if (ImGui::Begin(id, nullptr, flags)) {
    ImGui::InvisibleButton("edge", im(2.0 * kEdgeHandleHalfPx, panel.height_px));
    // The width at the press, so that the width follows the mouse even after the caller clamped it.
    ImGuiStorage& storage = *ImGui::GetStateStorage();
    const ImGuiID start = ImGui::GetID("width at press");
    if (ImGui::IsItemActivated()) storage.SetFloat(start, static_cast<float>(width_px));
    dragging = ImGui::IsItemActive();
    if (dragging) {
      width_px = static_cast<double>(storage.GetFloat(start, static_cast<float>(width_px))) -
                 static_cast<double>(ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f).x);
    }
    if (dragging || ImGui::IsItemHovered()) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
      const float x = static_cast<float>(panel.x_px);
      ImGui::GetForegroundDrawList()->AddLine(im(x, panel.y_px), im(x, panel.y_px + panel.height_px),
                                              ImGui::GetColorU32(ImGuiCol_SeparatorActive), 2.0f);
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
  return dragging;
}

}  // namespace eurosim::render
