#pragma once
/// The board: the map drawn through the core's DrawSink onto an ImGui draw list, with zoom, pan, fit and
/// hover tooltips. Mouse input is taken only when ImGui does not want it (no window under the cursor).
#include <cstdint>
#include <optional>
#include <string>

#include "ViewTransform.h"
#include "world/DrawSink.h"

struct ImDrawList;

namespace eurosim::render {

/// Draws DrawSink primitives on an ImDrawList through a view transform. Filled convex polygons go straight to
/// the rasteriser, concave ones are triangulated first, forbidden zones are hatched; primitives wholly
/// outside `clip` are skipped.
class DrawListSink final : public DrawSink {
 public:
  DrawListSink(ImDrawList& list, const ViewTransform& view, const Viewport& clip);

  void polygon(const Polygon& poly, DrawRole role, Team team, bool filled) override;
  void circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) override;
  void segment(Vec2 a, Vec2 b, DrawRole role, Team team) override;
  void text(Vec2 at, const std::string& s, DrawRole role) override;

 private:
  void fill(const Polygon& screen_poly, std::uint32_t colour, bool antialiased);
  void stroke(const Polygon& screen_poly, std::uint32_t colour, float width_px);
  void hatch(const Polygon& field_poly, std::uint32_t colour, float width_px);
  bool visible(const Polygon& screen_poly) const;

  ImDrawList& list_;
  ViewTransform view_;
  Viewport clip_;
};

/// What lies under the cursor: an element or a robot, with the lines its tooltip shows.
struct HoverTarget {
  std::string title;    ///< the element's or robot's id
  std::string details;  ///< type, team, position (one fact per line)
  Shape outline;        ///< footprint to highlight, in map units
};

/// The element or robot under `field_point` (topmost first), accepting points up to `tolerance` map units
/// outside a footprint so small elements stay easy to hit. [Limit: tolerance >= 0]
std::optional<HoverTarget> pick(const Map& map, Vec2 field_point, double tolerance);

/// The board widget. Owns only view state (transform, drag, hover), never game state.
class BoardView {
 public:
  /// Draws the board into `viewport` (screen pixels) on ImGui's background draw list and, when
  /// `accept_input`, handles wheel zoom about the cursor, right/middle-drag pan and hover tooltips.
  /// Call once per frame between ImGui::NewFrame() and ImGui::Render().
  void frame(const Map& map, const Viewport& viewport, bool accept_input);

  /// Shows the whole map again on the next frame.
  void request_fit() { fit_requested_ = true; }

  const ViewTransform& view() const { return view_; }
  /// Field position under the mouse during the last frame, when it was over the board.
  std::optional<Vec2> cursor_field() const { return cursor_field_; }
  /// Current scale relative to the fitted view (1 = fitted).
  double zoom() const { return view_.scale_px_per_unit() / fit_scale_; }

 private:
  void update_fit(const Map& map, const Viewport& viewport);
  void handle_input(const Viewport& viewport);
  void draw(const Map& map, const Viewport& viewport, const std::optional<HoverTarget>& hover) const;

  ViewTransform view_;
  Viewport fitted_to_{};
  double fit_scale_ = 1.0;
  bool has_view_ = false;
  bool user_moved_ = false;   ///< zoomed or panned since the last fit: keep the view on window resize
  bool fit_requested_ = false;
  bool panning_ = false;
  std::optional<Vec2> cursor_field_;
};

}  // namespace eurosim::render
