#include "plot/Canvas.h"

#include "plot/Font.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>

namespace eurosim::plot {
namespace {

/// A computed coordinate as a pixel index: clamped far outside any canvas before the conversion, so that it
/// is defined for every input (NaN gives 0).
int pixel(double v) { return std::isnan(v) ? 0 : static_cast<int>(std::clamp(v, -1e7, 1e7)); }

}  // namespace

/// Per-pixel coverage (0..1) over a clipped box of the canvas; shapes merge by maximum so that a polyline
/// or a dash pattern is blended once.
struct Canvas::Coverage {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<float> values;

  Coverage(const Canvas& canvas, float min_x, float min_y, float max_x, float max_y) {
    x0 = std::max(0, pixel(std::floor(min_x)));
    y0 = std::max(0, pixel(std::floor(min_y)));
    const int x1 = std::min(canvas.width_, pixel(std::ceil(max_x)) + 1);
    const int y1 = std::min(canvas.height_, pixel(std::ceil(max_y)) + 1);
    w = std::max(0, x1 - x0);
    h = std::max(0, y1 - y0);
    values.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f);
  }
  float& at(int x, int y) { return values[static_cast<std::size_t>((y - y0) * w + (x - x0))]; }

  void add_segment(Point a, Point b, float width_px) {
    const float half = width_px / 2 + 0.5f;
    const float peak = std::min(width_px, 1.0f);  // hairlines get fainter rather than thicker
    const int xa = std::max(x0, pixel(std::floor(std::min(a.x, b.x) - half)));
    const int xb = std::min(x0 + w - 1, pixel(std::ceil(std::max(a.x, b.x) + half)));
    const int ya = std::max(y0, pixel(std::floor(std::min(a.y, b.y) - half)));
    const int yb = std::min(y0 + h - 1, pixel(std::ceil(std::max(a.y, b.y) + half)));
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float length2 = dx * dx + dy * dy;
    for (int y = ya; y <= yb; ++y) {
      for (int x = xa; x <= xb; ++x) {
        const float px = static_cast<float>(x) + 0.5f - a.x, py = static_cast<float>(y) + 0.5f - a.y;
        const float t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0f, 1.0f) : 0.0f;
        const float distance = std::hypot(px - t * dx, py - t * dy);
        const float c = std::clamp(half - distance, 0.0f, 1.0f) * peak;
        if (c > 0) at(x, y) = std::max(at(x, y), c);
      }
    }
  }
};

namespace {

bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f))); }

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

/// Where a rasterised line of text lands: mask pixel (u, v) goes to canvas pixel (ox + u, oy + v), or to
/// (ox + v, oy - 1 - u) for vertical text.
struct Placement {
  TextMask mask;
  int ox = 0, oy = 0;
};

Placement place(const Font& font, Point anchor, std::string_view text, const TextStyle& style) {
  Placement p{font.rasterise(text, style.size_px), 0, 0};
  const float width = font.text_width(text, style.size_px);
  float ax = p.mask.pen_x;
  if (style.h == HAlign::centre) ax += width / 2;
  if (style.h == HAlign::right) ax += width;
  float ay = p.mask.baseline;
  if (style.v == VAlign::top) ay -= font.ascent(style.size_px);
  if (style.v == VAlign::middle) ay -= font.cap_height(style.size_px) / 2;
  if (style.v == VAlign::bottom) ay += font.descent(style.size_px);
  // Whole-pixel origins keep glyphs as crisp as the rasteriser made them.
  if (style.vertical) {
    p.ox = pixel(std::round(anchor.x - ay));
    p.oy = pixel(std::round(anchor.y + ax));
  } else {
    p.ox = pixel(std::round(anchor.x - ax));
    p.oy = pixel(std::round(anchor.y - ay));
  }
  return p;
}

Rect box_of(const Placement& p, bool vertical) {
  const auto w = static_cast<float>(p.mask.width), h = static_cast<float>(p.mask.height);
  const auto ox = static_cast<float>(p.ox), oy = static_cast<float>(p.oy);
  return vertical ? Rect{ox, oy - w, h, w} : Rect{ox, oy, w, h};
}

}  // namespace

Canvas::Canvas(int width, int height, Color background)
    : width_(std::max(1, width)), height_(std::max(1, height)), background_(background) {
  pixels_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  for (std::size_t i = 0; i < pixels_.size(); i += 4) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
    pixels_[i + 3] = background.a;
  }
}

Color Canvas::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {0, 0, 0, 0};
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4;
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2], pixels_[i + 3]};
}

void Canvas::blend(int x, int y, Color colour, float coverage) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const float alpha = static_cast<float>(colour.a) / 255.0f * std::clamp(coverage, 0.0f, 1.0f);
  if (alpha <= 0) return;
  std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4];
  // Straight-alpha "over": out_a = a + d_a (1 - a), out_rgb = (c a + d d_a (1 - a)) / out_a.
  const float dst_a = static_cast<float>(p[3]) / 255.0f;
  const float out_a = alpha + dst_a * (1 - alpha);
  const auto mix = [&](std::uint8_t src, std::uint8_t dst) {
    return to_byte((static_cast<float>(src) * alpha + static_cast<float>(dst) * dst_a * (1 - alpha)) / out_a);
  };
  p[0] = mix(colour.r, p[0]);
  p[1] = mix(colour.g, p[1]);
  p[2] = mix(colour.b, p[2]);
  p[3] = to_byte(out_a * 255.0f);
}

void Canvas::composite(const Coverage& mask, Color colour) {
  for (int y = 0; y < mask.h; ++y) {
    for (int x = 0; x < mask.w; ++x) {
      const float c = mask.values[static_cast<std::size_t>(y * mask.w + x)];
      if (c > 0) blend(mask.x0 + x, mask.y0 + y, colour, c);
    }
  }
}

void Canvas::fill_rect(Rect r, Color colour) {
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.w) || !std::isfinite(r.h)) return;
  if (r.w <= 0 || r.h <= 0) return;
  const int xa = std::max(0, pixel(std::floor(r.x)));
  const int xb = std::min(width_ - 1, pixel(std::ceil(r.right())) - 1);
  const int ya = std::max(0, pixel(std::floor(r.y)));
  const int yb = std::min(height_ - 1, pixel(std::ceil(r.bottom())) - 1);
  for (int y = ya; y <= yb; ++y) {
    const auto fy = static_cast<float>(y);
    const float cy = std::min(r.bottom(), fy + 1) - std::max(r.y, fy);
    for (int x = xa; x <= xb; ++x) {
      const auto fx = static_cast<float>(x);
      const float cx = std::min(r.right(), fx + 1) - std::max(r.x, fx);
      blend(x, y, colour, cx * cy);
    }
  }
}

void Canvas::stroke_rect(Rect r, Color colour, float width_px) {
  const float t = std::min({width_px, r.w / 2, r.h / 2});
  if (!(t > 0)) return;
  fill_rect({r.x, r.y, r.w, t}, colour);
  fill_rect({r.x, r.bottom() - t, r.w, t}, colour);
  fill_rect({r.x, r.y + t, t, r.h - 2 * t}, colour);
  fill_rect({r.right() - t, r.y + t, t, r.h - 2 * t}, colour);
}

void Canvas::line(Point a, Point b, Color colour, float width_px) { polyline({a, b}, colour, width_px); }

void Canvas::dashed_line(Point a, Point b, Color colour, float width_px, float dash_px, float gap_px) {
  if (!finite(a) || !finite(b) || !(width_px > 0) || !(dash_px > 0) || !(gap_px >= 0)) return;
  const float pad = width_px / 2 + 1;
  Coverage mask(*this, std::min(a.x, b.x) - pad, std::min(a.y, b.y) - pad, std::max(a.x, b.x) + pad,
                std::max(a.y, b.y) + pad);
  const float length = std::hypot(b.x - a.x, b.y - a.y);
  if (length <= 0) return;
  const float ux = (b.x - a.x) / length, uy = (b.y - a.y) / length;
  for (float s = 0; s < length; s += dash_px + gap_px) {
    const float e = std::min(length, s + dash_px);
    mask.add_segment({a.x + ux * s, a.y + uy * s}, {a.x + ux * e, a.y + uy * e}, width_px);
  }
  composite(mask, colour);
}

void Canvas::polyline(const std::vector<Point>& points, Color colour, float width_px) {
  if (points.empty() || !(width_px > 0) || !std::all_of(points.begin(), points.end(), finite)) return;
  float min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
  for (const Point& p : points) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const float pad = width_px / 2 + 1;
  Coverage mask(*this, min_x - pad, min_y - pad, max_x + pad, max_y + pad);
  if (points.size() == 1) mask.add_segment(points[0], points[0], width_px);
  for (std::size_t i = 1; i < points.size(); ++i) mask.add_segment(points[i - 1], points[i], width_px);
  composite(mask, colour);
}

void Canvas::fill_polygon(const std::vector<Point>& points, Color colour) {
  if (points.size() < 3 || !std::all_of(points.begin(), points.end(), finite)) return;
  float min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
  for (const Point& p : points) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  Coverage mask(*this, min_x, min_y, max_x, max_y);
  constexpr int kSub = 4;
  std::vector<float> crossings;
  for (int y = mask.y0; y < mask.y0 + mask.h; ++y) {
    for (int s = 0; s < kSub; ++s) {
      // 1. Where the sub-scanline crosses the edges (half-open in y, so shared vertices count once).
      const float sy = static_cast<float>(y) + (static_cast<float>(s) + 0.5f) / kSub;
      crossings.clear();
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Point p = points[i], q = points[(i + 1) % points.size()];
        if ((p.y <= sy && q.y > sy) || (q.y <= sy && p.y > sy)) {
          crossings.push_back(p.x + (sy - p.y) / (q.y - p.y) * (q.x - p.x));
        }
      }
      std::sort(crossings.begin(), crossings.end());
      // 2. Even-odd spans, each adding its exact horizontal overlap with every pixel it touches.
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        const float xa = std::max(crossings[k], static_cast<float>(mask.x0));
        const float xb = std::min(crossings[k + 1], static_cast<float>(mask.x0 + mask.w));
        for (int x = pixel(std::floor(xa)); static_cast<float>(x) < xb; ++x) {
          const auto fx = static_cast<float>(x);
          const float overlap = std::min(xb, fx + 1) - std::max(xa, fx);
          if (overlap > 0 && x >= mask.x0 && x < mask.x0 + mask.w) mask.at(x, y) += overlap / kSub;
        }
      }
    }
  }
  for (float& v : mask.values) v = std::min(v, 1.0f);
  composite(mask, colour);
}

Rect Canvas::text_box(const Font& font, Point anchor, std::string_view text, const TextStyle& style) {
  return box_of(place(font, anchor, text, style), style.vertical);
}

Rect Canvas::text(const Font& font, Point anchor, std::string_view text, const TextStyle& style) {
  if (!finite(anchor)) return {};
  const Placement p = place(font, anchor, text, style);
  for (int v = 0; v < p.mask.height; ++v) {
    for (int u = 0; u < p.mask.width; ++u) {
      const std::uint8_t c = p.mask.coverage[static_cast<std::size_t>(v * p.mask.width + u)];
      if (c == 0) continue;
      const float coverage = static_cast<float>(c) / 255.0f;
      if (style.vertical) blend(p.ox + v, p.oy - 1 - u, style.colour, coverage);
      else blend(p.ox + u, p.oy + v, style.colour, coverage);
    }
  }
  return box_of(p, style.vertical);
}

std::string Canvas::encode_png() const {
  const bool opaque = std::all_of(pixels_.begin(), pixels_.end(), [&, i = std::size_t{0}](std::uint8_t v) mutable {
    return (i++ % 4 != 3) || v == 255;
  });
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* data = pixels_.data();
  int channels = 4;
  if (opaque) {
    rgb.reserve(pixels_.size() / 4 * 3);
    for (std::size_t i = 0; i < pixels_.size(); i += 4) rgb.insert(rgb.end(), &pixels_[i], &pixels_[i] + 3);
    data = rgb.data();
    channels = 3;
  }
  std::string png;
  stbi_write_png_to_func(append_bytes, &png, width_, height_, channels, data, width_ * channels);
  return png;
}

}  // namespace eurosim::plot
