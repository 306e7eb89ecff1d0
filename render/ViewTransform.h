#pragma once
/// The mapping between map coordinates (mm on the field, cells on grid maps) and screen pixels. Pure math, no
/// SDL or ImGui, so tests can compute where a field point lands in a screenshot.
///
/// Screen pixels grow right and down, like the field's x and y (y = 0 is the back border, at the top of the
/// board), so the mapping is a uniform scale plus an offset with no flip:
///   screen = offset_px + scale_px_per_unit · field
#include <algorithm>

#include "core/world/Geometry.h"

namespace eurosim::render {

/// A rectangle of screen pixels: top-left corner and size. [Units: px] [Limit: width, height >= 0]
struct Viewport {
  double x_px = 0.0;
  double y_px = 0.0;
  double width_px = 0.0;
  double height_px = 0.0;

  bool contains(Vec2 p) const {
    return p.x >= x_px && p.y >= y_px && p.x < x_px + width_px && p.y < y_px + height_px;
  }
  Vec2 centre() const { return {x_px + width_px / 2.0, y_px + height_px / 2.0}; }
};

inline bool operator==(const Viewport& a, const Viewport& b) {
  return a.x_px == b.x_px && a.y_px == b.y_px && a.width_px == b.width_px && a.height_px == b.height_px;
}
inline bool operator!=(const Viewport& a, const Viewport& b) { return !(a == b); }

class ViewTransform {
 public:
  /// Identity: one pixel per unit, origin at the window's top-left corner.
  ViewTransform() = default;
  ViewTransform(double scale_px_per_unit, Vec2 offset_px) : scale_(scale_px_per_unit), offset_(offset_px) {}

  /// The largest uniform scale that shows all of `extent` inside `viewport` shrunk by `margin_px` on every
  /// side, centred in the viewport. [Limit: extent non-empty; viewport larger than 2 · margin_px, else the
  /// scale is clamped to a tiny positive value]
  static ViewTransform fit(const Rect& extent, const Viewport& viewport, double margin_px) {
    const double w = extent.max.x - extent.min.x;
    const double h = extent.max.y - extent.min.y;
    const double avail_w = std::max(viewport.width_px - 2.0 * margin_px, 1.0);
    const double avail_h = std::max(viewport.height_px - 2.0 * margin_px, 1.0);
    const double scale = std::max(std::min(avail_w / w, avail_h / h), 1e-9);
    const Vec2 c = viewport.centre();
    const Vec2 mid{(extent.min.x + extent.max.x) / 2.0, (extent.min.y + extent.max.y) / 2.0};
    return ViewTransform(scale, {c.x - mid.x * scale, c.y - mid.y * scale});
  }

  Vec2 to_screen(Vec2 field) const { return {offset_.x + field.x * scale_, offset_.y + field.y * scale_}; }
  Vec2 to_field(Vec2 screen) const { return {(screen.x - offset_.x) / scale_, (screen.y - offset_.y) / scale_}; }

  /// Multiplies the scale by `factor` [Limit: > 0], keeping the field point under `screen_px` where it is.
  void zoom_about(Vec2 screen_px, double factor) {
    const Vec2 anchor = to_field(screen_px);
    scale_ *= factor;
    offset_ = {screen_px.x - anchor.x * scale_, screen_px.y - anchor.y * scale_};
  }

  /// Moves the picture by `delta_px` on screen.
  void pan(Vec2 delta_px) { offset_ = {offset_.x + delta_px.x, offset_.y + delta_px.y}; }

  /// Screen pixels per map unit (px/mm on the field, px/cell on grids).
  double scale_px_per_unit() const { return scale_; }
  /// Screen position of the map origin. [Units: px]
  Vec2 offset_px() const { return offset_; }

 private:
  double scale_ = 1.0;
  Vec2 offset_;
};

}  // namespace eurosim::render
