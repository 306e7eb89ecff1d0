#pragma once
/// A headless RGBA8 raster with anti-aliased drawing primitives and PNG encoding (no GPU, no window).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/ChartModel.h"

namespace eurosim::plot {

class Font;

/// The chart model's colour: 8-bit straight (not premultiplied) RGBA; a = 255 is opaque.
using Color = chart::Colour;

constexpr Color kWhite{255, 255, 255, 255};
constexpr Color kBlack{0, 0, 0, 255};

/// Canvas coordinates: x to the right, y down, (0, 0) the top-left corner of the top-left pixel, so pixel
/// (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5). Units: px.
struct Point {
  float x = 0, y = 0;
};

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;  ///< (px)
  float right() const { return x + w; }
  float bottom() const { return y + h; }
  bool contains(float px, float py) const { return px >= x && px < right() && py >= y && py < bottom(); }
};

enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline, bottom };  ///< middle: the middle of a capital letter

struct TextStyle {
  float size_px = 12;  ///< em size (px)
  Color colour = kBlack;
  HAlign h = HAlign::left;
  VAlign v = VAlign::baseline;
  /// Rotated 90 degrees counter-clockwise (reads bottom to top, as a y-axis label); the alignments then
  /// apply along and across the rotated text.
  bool vertical = false;
};

class Canvas {
 public:
  /// [Limit: width, height >= 1; clamped]
  Canvas(int width, int height, Color background = kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  Color background() const { return background_; }
  /// The pixel at (x, y); transparent black outside the canvas.
  Color at(int x, int y) const;
  /// Row-major RGBA8, width * height * 4 bytes.
  const std::vector<std::uint8_t>& rgba() const { return pixels_; }

  /// Every primitive blends `colour` (with its alpha) over the pixels, weighted by each pixel's coverage;
  /// parts outside the canvas are clipped. Non-finite coordinates draw nothing.
  void fill_rect(Rect rect, Color colour);
  /// The outline drawn inside `rect` (crisp when the rectangle and width are whole pixels).
  void stroke_rect(Rect rect, Color colour, float width_px = 1);
  /// A segment with round caps, anti-aliased by the distance of each pixel centre to the segment.
  void line(Point a, Point b, Color colour, float width_px = 1);
  /// Dashes of `dash_px` separated by `gap_px`, starting with a dash at `a`.
  void dashed_line(Point a, Point b, Color colour, float width_px = 1, float dash_px = 6, float gap_px = 4);
  /// Connected segments, blended once (joins are not darkened by translucent colours).
  void polyline(const std::vector<Point>& points, Color colour, float width_px = 1);
  /// A polygon filled by the even-odd rule, anti-aliased (4 sub-scanlines, exact horizontal coverage).
  void fill_polygon(const std::vector<Point>& points, Color colour);

  /// Draws one line of `text` anchored at `anchor` and returns the box it may ink (nothing outside it).
  Rect text(const Font& font, Point anchor, std::string_view text, const TextStyle& style);
  /// The box `text` would return, without drawing.
  static Rect text_box(const Font& font, Point anchor, std::string_view text, const TextStyle& style);

  /// PNG bytes (RGB when every pixel is opaque, else RGBA); the same pixels always give the same bytes.
  std::string encode_png() const;

 private:
  struct Coverage;
  void blend(int x, int y, Color colour, float coverage);
  void composite(const Coverage& mask, Color colour);

  int width_ = 1;
  int height_ = 1;
  Color background_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace eurosim::plot
