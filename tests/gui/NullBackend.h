#pragma once
// ImGui with no platform or renderer backend (the "null backend"), for the tests that drive widgets with
// synthetic mouse input: no display is needed, frames are built and discarded.
#include <imgui.h>

#include "core/world/Geometry.h"

namespace eurosim::render {

/// An ImGui context that is fed synthetic mouse input, one frame at a time.
class NullBackend {
 public:
  explicit NullBackend(int width_px = 1200, int height_px = 800) : context_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(width_px), static_cast<float>(height_px));
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0;
    int h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // NewFrame needs a built font atlas
  }
  NullBackend(const NullBackend&) = delete;
  NullBackend& operator=(const NullBackend&) = delete;
  ~NullBackend() { ImGui::DestroyContext(context_); }

  /// Runs one frame with the mouse at `mouse` and `extra` called between NewFrame and Render.
  template <typename F>
  void frame(Vec2 mouse, F&& extra, float wheel = 0.0f, bool right_down = false, bool left_down = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(mouse.x), static_cast<float>(mouse.y));
    io.MouseWheel = wheel;
    io.MouseDown[ImGuiMouseButton_Right] = right_down;
    io.MouseDown[ImGuiMouseButton_Left] = left_down;
    ImGui::NewFrame();
    extra();
    ImGui::Render();
  }

 private:
  ImGuiContext* context_;
};

}  // namespace eurosim::render
