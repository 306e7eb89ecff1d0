#include "render/BoardView.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/Layout.h"
#include "render/PolygonFill.h"
#include "render/Theme.h"

namespace eurosim::render {
namespace {

constexpr double kWheelZoomStep = 1.15;   // scale factor per wheel notch
constexpr double kMinZoom = 0.25;         // relative to the fitted view
constexpr double kMaxZoom = 50.0;
constexpr double kPickTolerancePx = 4.0;  // how far outside a small footprint the cursor still hits it
constexpr float kBadgePadPx = 3.0f;        // a label's badge beyond its text, left and right

ImVec2 im(Vec2 p) { return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y)); }

ImU32 im_colour(Rgba c) { return packed_abgr(c); }

std::vector<ImVec2> im_points(const Polygon& poly) {
  std::vector<ImVec2> out;
  out.reserve(poly.points.size());
  for (const Vec2& p : poly.points) out.push_back(im(p));
  return out;
}

std::string format_mm(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.0f, %.0f) mm", p.x, p.y);
  return buf;
}

std::optional<HoverTarget> pick_robot(const std::string& name, const char* kind, Team team, const Pose& pose,
                                      double radius_mm, Vec2 p, double tolerance) {
  const Disc disc{pose.position_mm, radius_mm};
  if (signed_distance(disc, p) > tolerance) return std::nullopt;
  char heading[48];
  std::snprintf(heading, sizeof heading, "heading %.0f deg", pose.theta_rad * 180.0 / M_PI);
  return HoverTarget{name, std::string(kind) + ", " + to_string(team) + "\nat " + format_mm(pose.position_mm) +
                               ", " + heading + "\nradius " + std::to_string(static_cast<int>(radius_mm)) + " mm",
                     disc};
}

std::optional<HoverTarget> pick_element(const Element& e, Vec2 p, double tolerance) {
  if (!e.held_by.empty()) return std::nullopt;  // held elements are not on the table
  const Shape shape = footprint(e);
  if (signed_distance(shape, p) > tolerance) return std::nullopt;
  std::string details = std::string("type: ") + to_string(e.type) + "\nteam: " + to_string(e.team) +
                        "\nat " + format_mm(e.position_mm);
  if (e.popcorn > 0) details += "\npopcorn: " + std::to_string(e.popcorn);
  return HoverTarget{e.name, details, shape};
}

}  // namespace

// ---- DrawListSink ----------------------------------------------------------------------------------------------

DrawListSink::DrawListSink(ImDrawList& list, const ViewTransform& view, const Viewport& clip, const Theme& theme)
    : list_(list), theme_(theme), view_(view), clip_(clip) {}

void DrawListSink::polygon(const Polygon& poly, DrawRole role, Team team, bool filled) {
  Polygon screen;
  screen.points.reserve(poly.points.size());
  for (const Vec2& p : poly.points) screen.points.push_back(view_.to_screen(p));
  if (screen.points.size() < 3 || !visible(screen)) return;
  if (filled && role == DrawRole::Table && table_cleared_) return;
  const ImU32 colour = im_colour(theme_.colour_for(role, team));
  const float width = theme_.line_width_px(role);
  if (!filled) {
    stroke(screen, colour, width);
  } else if (role == DrawRole::ForbiddenZone) {
    hatch(poly, colour, width);
    stroke(screen, colour, width);  // the zone's edge as clear as its interior
  } else {
    // A zone is a union of touching shapes: anti-aliased edges would leave a lighter seam where two meet.
    fill(screen, colour, role != DrawRole::Zone);
  }
}

void DrawListSink::circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) {
  const Vec2 c = view_.to_screen(centre);
  const double r = std::max(radius * view_.scale_px_per_unit(), 1.0);  // keep tiny elements visible
  const Polygon box{{{c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}}};
  if (!visible(box)) return;
  const ImU32 colour = im_colour(theme_.colour_for(role, team));
  if (filled) {
    list_.AddCircleFilled(im(c), static_cast<float>(r), colour);
  } else {
    list_.AddCircle(im(c), static_cast<float>(r), colour, 0, theme_.line_width_px(role));
  }
}

void DrawListSink::segment(Vec2 a, Vec2 b, DrawRole role, Team team) {
  const Vec2 sa = view_.to_screen(a);
  const Vec2 sb = view_.to_screen(b);
  if (!visible(Polygon{{sa, sb, sa}})) return;
  list_.AddLine(im(sa), im(sb), im_colour(theme_.colour_for(role, team)), theme_.line_width_px(role));
}

void DrawListSink::text(Vec2 at, const std::string& s, DrawRole role) {
  const Vec2 c = view_.to_screen(at);
  const ImVec2 size = ImGui::CalcTextSize(s.data(), s.data() + s.size());
  const ImVec2 corner(static_cast<float>(c.x) - size.x / 2.0f, static_cast<float>(c.y) - size.y / 2.0f);
  if (!visible(Polygon{{{corner.x, corner.y}, {corner.x + size.x, corner.y + size.y}, {corner.x, corner.y}}})) return;
  const ImU32 label = im_colour(theme_.colour_for(DrawRole::Label, Team::Common));
  if (role != DrawRole::Label) {
    // A badge in the role's colour with the label's colour on it: readable on the field's light colours,
    // where thin orange digits are not.
    const float pad = kBadgePadPx;
    list_.AddRectFilled(ImVec2(corner.x - pad, corner.y), ImVec2(corner.x + size.x + pad, corner.y + size.y),
                        im_colour(theme_.colour_for(role, Team::Common)), size.y / 2.0f);
  }
  list_.AddText(corner, label, s.data(), s.data() + s.size());
}

void DrawListSink::fill(const Polygon& screen_poly, std::uint32_t colour, bool antialiased) {
  std::vector<Vec2> pts = screen_poly.points;
  // ImGui's anti-aliased fill expects clockwise vertices on screen (positive area with y down).
  if (signed_area(pts) < 0.0) std::reverse(pts.begin(), pts.end());
  const std::vector<ImVec2> im_pts = im_points(Polygon{pts});
  const bool convex = is_convex(pts);
  // Anti-aliasing each triangle of a concave polygon would leave faint seams along its inner edges.
  const ImDrawListFlags saved = list_.Flags;
  if (!antialiased || !convex) list_.Flags &= ~ImDrawListFlags_AntiAliasedFill;
  if (convex) {
    list_.AddConvexPolyFilled(im_pts.data(), static_cast<int>(im_pts.size()), colour);
  } else {
    for (const Triangle& t : triangulate(pts)) {
      const ImVec2 tri[3] = {im_pts[t[0]], im_pts[t[1]], im_pts[t[2]]};
      list_.AddConvexPolyFilled(tri, 3, colour);
    }
  }
  list_.Flags = saved;
}

void DrawListSink::stroke(const Polygon& screen_poly, std::uint32_t colour, float width_px) {
  const std::vector<ImVec2> pts = im_points(screen_poly);
  list_.AddPolyline(pts.data(), static_cast<int>(pts.size()), colour, ImDrawFlags_Closed, width_px);
}

void DrawListSink::hatch(const Polygon& field_poly, std::uint32_t colour, float width_px) {
  // Hatched in map units so that the lines stay attached to the zone while the view pans.
  const double spacing = theme_.hatch_spacing_px / view_.scale_px_per_unit();
  for (const auto& [a, b] : hatch_segments(field_poly.points, spacing)) {
    list_.AddLine(im(view_.to_screen(a)), im(view_.to_screen(b)), colour, width_px);
  }
}

bool DrawListSink::visible(const Polygon& screen_poly) const {
  double x0 = screen_poly.points[0].x, x1 = x0, y0 = screen_poly.points[0].y, y1 = y0;
  for (const Vec2& p : screen_poly.points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return x1 >= clip_.x_px && y1 >= clip_.y_px && x0 <= clip_.x_px + clip_.width_px &&
         y0 <= clip_.y_px + clip_.height_px;
}

// ---- Picking ---------------------------------------------------------------------------------------------------

std::optional<HoverTarget> pick(const Map& map, Vec2 field_point, double tolerance) {
  // Topmost first: the reverse of draw_map's painter's order (opponent, robots, elements).
  if (map.opponent) {
    const OpponentSpec& o = *map.opponent;
    if (auto hit = pick_robot(o.name, "opponent", o.team, o.start, o.radius_mm, field_point, tolerance)) return hit;
  }
  for (auto it = map.robots.rbegin(); it != map.robots.rend(); ++it) {
    if (auto hit = pick_robot(it->name, "robot", it->team, it->start, it->radius_mm, field_point, tolerance)) {
      return hit;
    }
  }
  for (auto it = map.elements.rbegin(); it != map.elements.rend(); ++it) {
    if (auto hit = pick_element(*it, field_point, tolerance)) return hit;
  }
  return std::nullopt;
}

// ---- BoardView -------------------------------------------------------------------------------------------------

void BoardView::frame(const Map& map, const Viewport& viewport, bool accept_input) {
  frame(map, viewport, accept_input, {}, true);
}

void BoardView::frame(const Map& map, const Viewport& viewport, bool accept_input, const Painter& paint, bool hover_map) {
  update_fit(map, viewport);
  if (accept_input) {
    handle_input(viewport);
  } else {
    panning_ = false;
    cursor_field_.reset();
    mouse_field_.reset();
    left_ = {};
  }
  std::optional<HoverTarget> hover;
  if (hover_map && cursor_field_ && !panning_ && !left_.down) {
    hover = pick(map, *cursor_field_, kPickTolerancePx / view_.scale_px_per_unit());
  }
  draw(map, viewport, hover, paint);
  if (hover) {
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(hover->title.c_str());
    ImGui::Separator();
    ImGui::TextUnformatted(hover->details.c_str());
    ImGui::EndTooltip();
  }
}

void BoardView::update_fit(const Map& map, const Viewport& viewport) {
  const bool resized = viewport != fitted_to_;
  const ViewTransform fitted = fit_board(map, viewport);
  if (!has_view_ || fit_requested_ || (resized && !user_moved_)) {
    view_ = fitted;
    has_view_ = true;
    user_moved_ = false;
    fit_requested_ = false;
  }
  fitted_to_ = viewport;
  fit_scale_ = fitted.scale_px_per_unit();
}

void BoardView::handle_input(const Viewport& viewport) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse{io.MousePos.x, io.MousePos.y};
  const bool over = !io.WantCaptureMouse && ImGui::IsMousePosValid() && viewport.contains(mouse);
  cursor_field_ = over ? std::optional<Vec2>(view_.to_field(mouse)) : std::nullopt;
  mouse_field_ = ImGui::IsMousePosValid() ? std::optional<Vec2>(view_.to_field(mouse)) : std::nullopt;
  const bool was_down = left_.down;
  left_.pressed = over && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  left_.down = (was_down || left_.pressed) && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  left_.released = was_down && !left_.down;
  if (over && io.MouseWheel != 0.0f) {
    const double scale = view_.scale_px_per_unit();
    const double wanted = scale * std::pow(kWheelZoomStep, static_cast<double>(io.MouseWheel));
    const double clamped = std::clamp(wanted, fit_scale_ * kMinZoom, fit_scale_ * kMaxZoom);
    view_.zoom_about(mouse, clamped / scale);
    user_moved_ = true;
  }
  const bool pan_button_down = ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle);
  if (over && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle))) {
    panning_ = true;
  }
  panning_ = panning_ && pan_button_down;
  if (panning_ && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    view_.pan({io.MouseDelta.x, io.MouseDelta.y});
    user_moved_ = true;
  }
}

void BoardView::draw(const Map& map, const Viewport& viewport, const std::optional<HoverTarget>& hover,
                     const Painter& paint) const {
  ImDrawList& list = *ImGui::GetBackgroundDrawList();
  const ImVec2 lo = im({viewport.x_px, viewport.y_px});
  const ImVec2 hi = im({viewport.x_px + viewport.width_px, viewport.y_px + viewport.height_px});
  list.PushClipRect(lo, hi, true);
  // The frame is cleared to the table's colour (Theme::frame_clear): a field map's table needs no fill, only the
  // board around it gets the background. Every full-size layer costs a software rasteriser (llvmpipe, CI)
  // about 2 ms per frame.
  DrawListSink sink(list, view_, viewport, *theme_);
  if (map.kind == MapKind::Field) {
    const Vec2 a = view_.to_screen({0.0, 0.0});
    const Vec2 b = view_.to_screen({map.field.width_mm, map.field.height_mm});
    const ImVec2 t0 = im({std::clamp(std::min(a.x, b.x), static_cast<double>(lo.x), static_cast<double>(hi.x)),
                          std::clamp(std::min(a.y, b.y), static_cast<double>(lo.y), static_cast<double>(hi.y))});
    const ImVec2 t1 = im({std::clamp(std::max(a.x, b.x), static_cast<double>(lo.x), static_cast<double>(hi.x)),
                          std::clamp(std::max(a.y, b.y), static_cast<double>(lo.y), static_cast<double>(hi.y))});
    const ImU32 bg = im_colour(theme_->background);
    list.AddRectFilled(lo, ImVec2(hi.x, t0.y), bg);    // above the table
    list.AddRectFilled(ImVec2(lo.x, t1.y), hi, bg);    // below
    list.AddRectFilled(ImVec2(lo.x, t0.y), ImVec2(t0.x, t1.y), bg);  // left
    list.AddRectFilled(ImVec2(t1.x, t0.y), ImVec2(hi.x, t1.y), bg);  // right
    sink.set_table_cleared(true);
  } else {
    list.AddRectFilled(lo, hi, im_colour(theme_->background));
  }
  if (paint) {
    paint(sink);
  } else {
    draw_map(map, sink);
  }
  if (hover) {
    Polygon screen = outline(hover->outline);
    for (Vec2& p : screen.points) p = view_.to_screen(p);
    const std::vector<ImVec2> pts = im_points(screen);
    list.AddPolyline(pts.data(), static_cast<int>(pts.size()), im_colour(theme_->hover), ImDrawFlags_Closed, theme_->hover_line_px);
  }
  list.PopClipRect();
}

}  // namespace eurosim::render
