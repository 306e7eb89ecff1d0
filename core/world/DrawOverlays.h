#pragma once
/// Beside DrawSink.h: how stacks show their height, and overlays kept on the table. Labels (DrawSink::text)
/// are drawn centred on their point.
#include <string>

#include "core/world/DrawSink.h"

namespace eurosim {

/// Ring spacing of a stack's height. [Units: mm]
inline constexpr double kStackRingStepMm = 8.0;

/// A stack of `height` levels (stands, a bulb on top) standing at `base`, drawn on top of its top element:
/// height - 1 rings (Border) around the stand, kStackRingStepMm apart, and the height as a number (Label)
/// on it. Nothing for height < 2. The rings of a stack of 4 stay clear of a stack in the next slot (120 mm).
void draw_stack_height(Vec2 base, int height, Team team, DrawSink& sink);

/// The part of the segment ab inside `r` (Liang-Barsky), in the direction a to b, an end inside kept
/// exactly; false when no part of it is inside (a segment along an edge counts as inside).
bool clip_segment(const Rect& r, Vec2& a, Vec2& b);

/// True for the roles TableClipSink keeps on the table: paths, route, trails, sensor rays and hits, NavMesh,
/// targets, previews.
bool is_overlay(DrawRole role);

/// Passes everything on to `inner`, with the overlays kept on `table`: their segments shortened to it, their
/// circles and labels whose centre is off it dropped. The field itself and the robots pass unchanged.
class TableClipSink final : public DrawSink {
 public:
  TableClipSink(DrawSink& inner, Rect table) : inner_(inner), table_(table) {}
  void polygon(const Polygon& poly, DrawRole role, Team team, bool filled) override;
  void circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) override;
  void segment(Vec2 a, Vec2 b, DrawRole role, Team team) override;
  void text(Vec2 at, const std::string& s, DrawRole role) override;

 private:
  DrawSink& inner_;
  Rect table_;
};

}  // namespace eurosim
