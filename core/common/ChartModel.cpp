#include "core/common/ChartModel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace eurosim::chart {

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

Ticks nice_ticks(const Range& range, int max_ticks) {
  return range.empty ? nice_ticks(0, 1, max_ticks) : nice_ticks(range.lo, range.hi, max_ticks);
}

std::string format_tick(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 12), value);
  std::string s = buffer;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string tick_label(double value, const Ticks& ticks) { return format_tick(value, ticks.decimals); }

Colour palette(std::size_t index) {
  static constexpr std::array<Colour, 8> kHues{{{78, 121, 167, 255}, {242, 142, 43, 255}, {225, 87, 89, 255},
                                                 {118, 183, 178, 255}, {89, 161, 79, 255}, {237, 201, 72, 255},
                                                 {176, 122, 161, 255}, {156, 117, 95, 255}}};
  return kHues[index % kHues.size()];
}

std::vector<LegendEntry> legend_entries(const std::vector<Series>& series) {
  std::vector<LegendEntry> out;
  for (const Series& s : series) {
    if (!s.label.empty()) out.push_back({s.label, s.colour, true});
  }
  return out;
}

LineTicks line_ticks(const std::vector<Series>& series, std::optional<double> reference) {
  Range x, y;
  const auto finite_at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() && std::isfinite(v[i]); };
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.points(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x.add(s.x[i]);
      y.add(s.y[i]);
      if (s.has_band() && finite_at(s.lo, i) && finite_at(s.hi, i)) y.add(s.lo[i]), y.add(s.hi[i]);
    }
  }
  if (reference) y.add(*reference);
  return {nice_ticks(x), nice_ticks(y)};
}

bool drawable(const BoxItem& box) { return std::isfinite(box.stats.median); }

Ticks box_ticks(const std::vector<BoxItem>& boxes, std::optional<double> reference) {
  Range range;
  for (const BoxItem& b : boxes) {
    if (!drawable(b)) continue;
    for (const double v : {b.stats.min, b.stats.q1, b.stats.median, b.stats.q3, b.stats.max, b.mean}) range.add(v);
  }
  if (reference) range.add(*reference);
  return nice_ticks(range);
}

namespace {
Colour lerp(Colour p, Colour q, double t) {
  const auto mix = [t](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * t));
  };
  return {mix(p.r, q.r), mix(p.g, q.g), mix(p.b, q.b), 255};
}
}  // namespace

DivergingScale DivergingScale::fitted(const std::vector<double>& values) {
  double limit = 0;
  for (const double v : values) {
    if (std::isfinite(v)) limit = std::max(limit, std::abs(v));
  }
  return {limit > 0 ? limit : 1.0};
}

Colour DivergingScale::colour(double value) const {
  if (std::isnan(value)) return kMissing;
  const double t = std::clamp(limit > 0 ? value / limit : 0.0, -1.0, 1.0);
  const double m = std::abs(t);
  const Colour light = t < 0 ? kLightNegative : kLightPositive, end = t < 0 ? kNegative : kPositive;
  return m <= 0.5 ? lerp(kZero, light, m * 2) : lerp(light, end, (m - 0.5) * 2);
}

std::vector<double> DivergingScale::ticks() const {
  std::vector<double> out;
  for (const double v : nice_ticks(-limit, limit, 7).values) {
    if (std::abs(v) <= limit * (1 + 1e-9)) out.push_back(v);
  }
  return out;
}

int DivergingScale::tick_decimals() const { return nice_ticks(-limit, limit, 7).decimals; }

// ---- Zoom, pan and decimation ----------------------------------------------------------------------------

std::pair<double, double> XView::visible(double lo, double hi) const {
  if (!zoomed()) return {lo, hi};
  const double a = std::max(x0, lo), b = std::min(x1, hi);
  return b > a ? std::make_pair(a, b) : std::make_pair(lo, hi);
}

void XView::set(double a, double b, double lo, double hi) {
  if (a > b) std::swap(a, b);
  a = std::max(a, lo);
  b = std::min(b, hi);
  if (!(b > a) || (a <= lo && b >= hi)) return reset();
  x0 = a;
  x1 = b;
}

void XView::zoom(double at, double factor, double lo, double hi) {
  const auto [v0, v1] = visible(lo, hi);
  if (!(hi > lo) || !(factor > 0) || !std::isfinite(at)) return;
  const double width = std::max((v1 - v0) * factor, (hi - lo) * kMinFraction);
  if (width >= hi - lo) return reset();
  // `at` keeps its place: the same fraction of the new width lies left of it.
  const double left = std::clamp((at - v0) / (v1 - v0), 0.0, 1.0) * width;
  double a = at - left;
  a = std::clamp(a, lo, hi - width);
  x0 = a;
  x1 = a + width;
}

void XView::pan(double dx, double lo, double hi) {
  if (!zoomed() || !std::isfinite(dx)) return;
  const auto [v0, v1] = visible(lo, hi);
  const double shift = std::clamp(dx, lo - v0, hi - v1);
  x0 = v0 + shift;
  x1 = v1 + shift;
}

namespace {

/// Finite and non-decreasing: the binary searches below hold.
bool sorted_finite(const std::vector<double>& x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || (i > 0 && x[i] < x[i - 1])) return false;
  }
  return true;
}

void push_break(std::vector<std::size_t>& out) {
  if (!out.empty() && out.back() != kBreak) out.push_back(kBreak);
}

}  // namespace

std::vector<std::size_t> decimate(const std::vector<double>& x, const std::vector<double>& y, double x_lo, double x_hi,
                                  int columns) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<std::size_t> out;
  const auto finite = [&](std::size_t i) { return std::isfinite(x[i]) && std::isfinite(y[i]); };
  if (!sorted_finite(x, n) || !(x_hi > x_lo) || !std::isfinite(x_hi - x_lo) || columns < 1) {
    for (std::size_t i = 0; i < n; ++i) {
      if (finite(i)) out.push_back(i);
      else push_break(out);
    }
    return out;
  }
  // 1. The visible points [first, last) by binary search, and one neighbour outside on each side.
  const auto begin = x.begin(), end = x.begin() + static_cast<std::ptrdiff_t>(n);
  const auto first = static_cast<std::size_t>(std::lower_bound(begin, end, x_lo) - begin);
  const auto last = static_cast<std::size_t>(std::upper_bound(begin, end, x_hi) - begin);
  out.reserve(2 * static_cast<std::size_t>(columns) + 4);
  if (first > 0 && finite(first - 1)) out.push_back(first - 1);
  // 2. Per column, its lowest and highest point in index order; a non-finite y breaks the line.
  long column = -1;
  std::size_t lo_i = 0, hi_i = 0;
  const auto flush = [&] {
    if (column < 0) return;
    out.push_back(std::min(lo_i, hi_i));
    if (lo_i != hi_i) out.push_back(std::max(lo_i, hi_i));
    column = -1;
  };
  for (std::size_t i = first; i < last; ++i) {
    if (!std::isfinite(y[i])) {
      flush();
      push_break(out);
      continue;
    }
    const long c = decimation_column(x[i], x_lo, x_hi, columns);
    if (c != column) {
      flush();
      column = c;
      lo_i = hi_i = i;
    } else if (y[i] < y[lo_i]) {
      lo_i = i;
    } else if (y[i] > y[hi_i]) {
      hi_i = i;
    }
  }
  flush();
  if (last < n && finite(last)) out.push_back(last);
  return out;
}

std::size_t nearest_point(const std::vector<double>& x, double at) {
  std::size_t best = x.size();
  if (!std::isfinite(at)) return best;
  if (sorted_finite(x, x.size())) {
    const auto i = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), at) - x.begin());
    if (i < x.size()) best = i;
    if (i > 0 && (best == x.size() || at - x[i - 1] <= x[i] - at)) best = i - 1;
    return best;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i]) && (best == x.size() || std::abs(x[i] - at) < std::abs(x[best] - at))) best = i;
  }
  return best;
}

}  // namespace eurosim::chart
