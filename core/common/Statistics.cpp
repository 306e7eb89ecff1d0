#include "core/common/Statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eurosim {

double mean_of(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += v[i];
  return sum / static_cast<double>(to - from);
}

std::vector<double> moving_average(const std::vector<double>& v, int window) {
  assert(window >= 1);
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(mean_of(v, i + 1 - std::min(i + 1, static_cast<std::size_t>(window)), i + 1));
  }
  return out;
}

FiveNumberSummary five_number_summary(std::vector<double> values) {
  FiveNumberSummary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double p) {
    const double pos = p * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  s.min = values.front();
  s.q1 = quantile(0.25);
  s.median = quantile(0.5);
  s.q3 = quantile(0.75);
  s.max = values.back();
  s.count = static_cast<int>(values.size());
  return s;
}

}  // namespace eurosim
