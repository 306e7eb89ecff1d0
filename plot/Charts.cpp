#include "plot/Charts.h"

#include "core/common/AtomicFile.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace eurosim::plot {

Color palette(std::size_t index) {
  // The hues of the Tableau 10 scheme, in its order, without its pink and grey.
  static constexpr std::array<Color, 8> kHues{{{78, 121, 167, 255}, {242, 142, 43, 255}, {225, 87, 89, 255},
                                                {118, 183, 178, 255}, {89, 161, 79, 255}, {237, 201, 72, 255},
                                                {176, 122, 161, 255}, {156, 117, 95, 255}}};
  return kHues[index % kHues.size()];
}

namespace {
Color lerp(Color p, Color q, double t) {
  const auto mix = [t](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * t));
  };
  return {mix(p.r, q.r), mix(p.g, q.g), mix(p.b, q.b), 255};
}
}  // namespace

Color diverging_colour(double value, double limit) {
  if (std::isnan(value)) return theme::kMissing;
  constexpr Color kLightBlue{146, 197, 222, 255}, kLightRed{244, 165, 130, 255};
  const double t = std::clamp(limit > 0 ? value / limit : 0.0, -1.0, 1.0);
  const double m = std::abs(t);
  const Color light = t < 0 ? kLightBlue : kLightRed, end = t < 0 ? theme::kNegative : theme::kPositive;
  return m <= 0.5 ? lerp(kWhite, light, m * 2) : lerp(light, end, (m - 0.5) * 2);
}

std::string write_png(const std::string& path, const Canvas& canvas) {
  const std::string png = canvas.encode_png();
  if (png.empty()) return path + ": cannot encode the PNG";
  const WriteResult result = write_file_atomically(path, png);
  return result.ok ? std::string() : result.error;
}

}  // namespace eurosim::plot
