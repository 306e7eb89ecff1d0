#include "render/OverlayTexture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cmath>
#include <cstdint>

namespace eurosim::render {

OverlayTexture::~OverlayTexture() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
}

bool OverlayTexture::ensure_size(int width_px, int height_px) {
  if (framebuffer_ != 0 && width_px == width_px_ && height_px == height_px_) return true;
  if (framebuffer_ == 0) glGenFramebuffers(1, &framebuffer_);
  if (texture_ == 0) glGenTextures(1, &texture_);
  GLint last_texture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &last_texture);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // one texel per screen pixel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(last_texture));
  GLint last_fbo = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &last_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(last_fbo));
  width_px_ = width_px;
  height_px_ = height_px;
  return complete;
}

namespace {

/// Draw-list callback: the next primitives replace what is under them (an opaque picture needs no blending,
/// which a software rasteriser pays for per pixel).
void disable_blending(const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }

}  // namespace

void OverlayTexture::draw(ImDrawList& target, const Viewport& viewport, std::uint64_t version,
                          const std::function<void(ImDrawList&)>& paint, const Rgba* backdrop) {
  const int w = static_cast<int>(std::lround(viewport.width_px));
  const int h = static_cast<int>(std::lround(viewport.height_px));
  if (w <= 0 || h <= 0) return;
  const bool same_view = viewport.x_px == viewport_.x_px && viewport.y_px == viewport_.y_px &&
                         viewport.width_px == viewport_.width_px && viewport.height_px == viewport_.height_px;
  if (!valid_ || version != version_ || !same_view) {
    valid_ = ensure_size(w, h);
    if (!valid_) {  // no framebuffer: draw the layer the slow way
      paint(target);
      return;
    }
    // Build the layer's primitives in a draw list of our own and render it into the texture with ImGui's
    // renderer, the projection covering exactly the viewport.
    ImDrawList list(ImGui::GetDrawListSharedData());
    list._ResetForNewFrame();
    const ImVec2 lo(static_cast<float>(viewport.x_px), static_cast<float>(viewport.y_px));
    const ImVec2 hi(lo.x + static_cast<float>(w), lo.y + static_cast<float>(h));
    list.PushClipRect(lo, hi, false);
    list.PushTextureID(ImGui::GetIO().Fonts->TexID);
    paint(list);
    ImDrawList* lists[] = {&list};
    ImDrawData data;
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.TotalVtxCount = list.VtxBuffer.Size;
    data.TotalIdxCount = list.IdxBuffer.Size;
    data.DisplayPos = lo;
    data.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    data.FramebufferScale = ImVec2(1.0f, 1.0f);
    GLint last_fbo = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &last_fbo);
    GLfloat last_clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, last_clear);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, w, h);
    if (backdrop != nullptr) {
      glClearColor(backdrop->r / 255.0f, backdrop->g / 255.0f, backdrop->b / 255.0f, 1.0f);
    } else {
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(last_fbo));
    glClearColor(last_clear[0], last_clear[1], last_clear[2], last_clear[3]);
    version_ = version;
    viewport_ = viewport;
  }
  // GL textures start at the bottom row: flip v.
  const ImVec2 lo(static_cast<float>(viewport.x_px), static_cast<float>(viewport.y_px));
  const ImVec2 hi(lo.x + static_cast<float>(w), lo.y + static_cast<float>(h));
  if (backdrop != nullptr) target.AddCallback(disable_blending, nullptr);
  target.AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)), lo, hi, ImVec2(0, 1), ImVec2(1, 0));
  if (backdrop != nullptr) target.AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

}  // namespace eurosim::render
