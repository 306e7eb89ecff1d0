#pragma once
/// A layer of many thin primitives (the NavMesh overlay: hundreds of rectangle outlines) drawn once into an
/// offscreen texture and shown as one textured quad until it changes. A software rasteriser (Mesa's
/// llvmpipe, what CI and headless runs have) spends ~3 ms a frame on the overlay drawn directly; the quad
/// costs a fraction of that. Needs a current OpenGL 3.0 context; used between ImGui::NewFrame and Render.
#include <cstdint>
#include <functional>

#include "render/Theme.h"
#include "render/ViewTransform.h"

struct ImDrawList;

namespace eurosim::render {

class OverlayTexture {
 public:
  OverlayTexture() = default;
  OverlayTexture(const OverlayTexture&) = delete;
  OverlayTexture& operator=(const OverlayTexture&) = delete;
  ~OverlayTexture();

  /// Adds the layer to `target` over `viewport` (screen pixels). When `version` or the viewport differ from
  /// the last call, first redraws the texture: `paint` adds the layer's primitives (in screen pixels) to the
  /// draw list it is given. Falls back to painting into `target` directly when no texture can be made.
  /// With `backdrop`, the texture is painted over that colour and shown opaque, without blending (the
  /// cheaper path: use it when the layer covers its viewport, like the board over the table).
  void draw(ImDrawList& target, const Viewport& viewport, std::uint64_t version,
            const std::function<void(ImDrawList&)>& paint, const Rgba* backdrop = nullptr);

 private:
  bool ensure_size(int width_px, int height_px);

  unsigned framebuffer_ = 0;
  unsigned texture_ = 0;
  int width_px_ = 0;
  int height_px_ = 0;
  bool valid_ = false;
  std::uint64_t version_ = 0;
  Viewport viewport_{};
};

}  // namespace eurosim::render
