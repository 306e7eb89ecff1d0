#include "plot/Axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace eurosim::plot {

void Range::add(double v) {
  if (!std::isfinite(v)) return;
  if (empty) {
    lo = hi = v;
    empty = false;
  } else {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

Ticks nice_ticks(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
    const double pad = std::abs(lo) > 0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  max_ticks = std::max(2, max_ticks);
  Ticks t;
  // Start one decade below the span divided by the tick budget and walk up 1, 2, 5, 10, 20, ...
  double decade = std::pow(10.0, std::floor(std::log10((hi - lo) / max_ticks)) - 1);
  for (int i = 0;; ++i) {
    const double step = decade * (i % 3 == 0 ? 1 : i % 3 == 1 ? 2 : 5);
    if (i % 3 == 2) decade *= 10;
    const double first = std::floor(lo / step + 1e-9), last = std::ceil(hi / step - 1e-9);
    if (last - first + 1 > max_ticks) continue;
    t.step = step;
    t.lo = first * step;
    t.hi = last * step;
    for (double k = first; k <= last; ++k) t.values.push_back(k * step);
    break;
  }
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

std::string format_tick(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 12), value);
  std::string s = buffer;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

float Axis::to_px(double value) const {
  const double span = hi - lo;
  const double t = span != 0 ? (value - lo) / span : 0.5;
  return static_cast<float>(px_lo + t * (static_cast<double>(px_hi) - px_lo));
}

}  // namespace eurosim::plot
