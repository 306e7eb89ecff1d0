#pragma once
/// The board: the map drawn through the core's DrawSink onto an ImGui draw list, with zoom, pan, fit and
/// hover tooltips. Mouse input is taken only when ImGui does not want it (no window under the cursor).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "render/ViewTransform.h"
#include "core/world/DrawSink.h"

struct ImDrawList;

namespace eurosim::render {

struct Theme;

/// Draws DrawSink primitives on an ImDrawList through a view transform. Filled convex polygons go straight to
/// the rasteriser, concave ones are triangulated first, forbidden zones are hatched; primitives wholly
/// outside `clip` are skipped.
class DrawListSink final : public DrawSink {
 public:
  /// `theme` must outlive the sink.
  DrawListSink(ImDrawList& list, const ViewTransform& view, const Viewport& clip, const Theme& theme);
  /// Skips filling the table (DrawRole::Table): the frame was cleared to its colour (see BoardView::draw).
  void set_table_cleared(bool cleared) { table_cleared_ = cleared; }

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
  const Theme& theme_;
  ViewTransform view_;
  Viewport clip_;
  bool table_cleared_ = false;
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
  /// Draws in the colours of `theme`, which must outlive the view.
  explicit BoardView(const Theme& theme) : theme_(&theme) {}

  /// Draws the board into `viewport` (screen pixels) on ImGui's background draw list and, when
  /// `accept_input`, handles wheel zoom about the cursor, right/middle-drag pan and hover tooltips.
  /// Call once per frame between ImGui::NewFrame() and ImGui::Render().
  void frame(const Map& map, const Viewport& viewport, bool accept_input);
  /// Same, with `paint` describing the board instead of draw_map (a match in progress); hover tooltips
  /// still come from `map`'s elements only when `hover_map` is set.
  using Painter = std::function<void(DrawSink&)>;
  void frame(const Map& map, const Viewport& viewport, bool accept_input, const Painter& paint, bool hover_map);

  /// The left button over the board during the last frame (for selecting and dragging in the editor).
  struct LeftButton {
    bool pressed = false;   ///< went down this frame over the board
    bool down = false;      ///< held (a drag continues even off the board)
    bool released = false;  ///< went up this frame
  };
  const LeftButton& left() const { return left_; }
  /// Field position of the mouse during the last frame, even off the board (for drags); none without a mouse.
  std::optional<Vec2> mouse_field() const { return mouse_field_; }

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
  void draw(const Map& map, const Viewport& viewport, const std::optional<HoverTarget>& hover, const Painter& paint) const;

  const Theme* theme_;
  ViewTransform view_;
  Viewport fitted_to_{};
  double fit_scale_ = 1.0;
  bool has_view_ = false;
  bool user_moved_ = false;   ///< zoomed or panned since the last fit: keep the view on window resize
  bool fit_requested_ = false;
  bool panning_ = false;
  std::optional<Vec2> cursor_field_;
  std::optional<Vec2> mouse_field_;
  LeftButton left_;
};

}  // namespace eurosim::render
