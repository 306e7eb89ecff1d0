// Line-chart decimation of a 100,000-point signal (a recorded sensor at 100 Hz for 1,000 s) for a 400 px
// wide plot, beside the baseline in the same run: every point mapped to the plot's pixels, what the line
// chart drew before decimation. Reported as time per frame; the ratio is what decimation saves.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/common/ChartModel.h"

namespace {

using namespace eurosim;

constexpr int kColumns = 400;

struct Line {
  std::vector<double> x, y;
};

const Line& signal() {
  static const Line line = [] {
    Line l;
    for (int i = 0; i < 100000; ++i) {
      l.x.push_back(0.01 * i);
      l.y.push_back(500.0 + 400.0 * std::sin(0.0007 * i) + (i % 613 == 0 ? 900.0 : 0.0));
    }
    return l;
  }();
  return line;
}

/// Every point as pixel coordinates (the baseline).
void BM_ChartAllPoints(benchmark::State& state) {
  const Line& l = signal();
  std::vector<float> px;
  for (auto _ : state) {
    px.clear();
    for (std::size_t i = 0; i < l.x.size(); ++i) {
      px.push_back(static_cast<float>(l.x[i] / 1000.0 * kColumns));
      px.push_back(static_cast<float>(l.y[i] / 1400.0 * 100.0));
    }
    benchmark::DoNotOptimize(px.data());
  }
  state.counters["points"] = static_cast<double>(l.x.size());
}
BENCHMARK(BM_ChartAllPoints)->Unit(benchmark::kMicrosecond);

/// The decimated points of the whole span, then of a 10 s zoom, mapped to pixels.
void BM_ChartDecimated(benchmark::State& state) {
  const Line& l = signal();
  const double x1 = state.range(0) == 0 ? 1000.0 : 510.0;
  const double x0 = state.range(0) == 0 ? 0.0 : 500.0;
  std::vector<float> px;
  std::size_t kept = 0;
  for (auto _ : state) {
    const std::vector<std::size_t> idx = chart::decimate(l.x, l.y, x0, x1, kColumns);
    px.clear();
    for (const std::size_t i : idx) {
      if (i == chart::kBreak) continue;
      px.push_back(static_cast<float>((l.x[i] - x0) / (x1 - x0) * kColumns));
      px.push_back(static_cast<float>(l.y[i] / 1400.0 * 100.0));
    }
    kept = idx.size();
    benchmark::DoNotOptimize(px.data());
  }
  state.counters["points"] = static_cast<double>(kept);
}
BENCHMARK(BM_ChartDecimated)->Arg(0)->Arg(1)->ArgName("zoomed")->Unit(benchmark::kMicrosecond);

}  // namespace
