// The chart model both back-ends draw (plot/ for PNGs, render/ in the window): nice ticks for hand-checked
// ranges, the diverging colour scale's end points and zero, the axes of line charts and box plots, legends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/common/ChartModel.h"

namespace eurosim::chart {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ChartModel, NiceTicksOfHandCheckedRanges) {
  // span / 7 sets the first decade; the first 1-2-5 step giving at most 7 ticks wins.
  EXPECT_EQ(nice_ticks(0.3, 9.7).values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(2, 200).values, (std::vector<double>{0, 50, 100, 150, 200}));  // a learning curve's episodes
  EXPECT_EQ(nice_ticks(301.5, 370.5).values, (std::vector<double>{300, 320, 340, 360, 380}));  // 0 not forced in
  const Ticks small = nice_ticks(-0.37, 0.82);
  EXPECT_EQ(small.values, (std::vector<double>{-0.5, 0, 0.5, 1}));
  EXPECT_EQ(small.decimals, 1);
  EXPECT_EQ(small.lo, -0.5);
  EXPECT_EQ(small.hi, 1);
  // A single value is widened by 10 % on each side: 4.5..5.5 in steps of 0.2.
  const Ticks single = nice_ticks(5, 5);
  ASSERT_EQ(single.values.size(), 7u);
  EXPECT_NEAR(single.values.front(), 4.4, 1e-12);
  EXPECT_NEAR(single.values.back(), 5.6, 1e-12);
  const Ticks empty = nice_ticks(Range{});  // [0, 1]
  EXPECT_EQ(empty.values.size(), 6u);
  EXPECT_EQ(empty.step, 0.2);
  EXPECT_EQ(nice_ticks(kNaN, 3).values, nice_ticks(0, 1).values);
}

TEST(ChartModel, TickLabelsPrintEveryTickExactlyAndNeverMinusZero) {
  const Ticks t = nice_ticks(-0.37, 0.82);
  EXPECT_EQ(tick_label(t.values[0], t), "-0.5");
  EXPECT_EQ(tick_label(t.values[1], t), "0.0");
  EXPECT_EQ(format_tick(-0.0001, 2), "0.00");
  EXPECT_EQ(tick_label(150, nice_ticks(2, 200)), "150");
  EXPECT_EQ((AxisTitle{"gap", "points"}.text()), "gap (points)");
  EXPECT_EQ((AxisTitle{"episodes", ""}.text()), "episodes");
}

TEST(ChartModel, TheDivergingScaleIsBlueWhiteRedAndCentredOnZero) {
  const DivergingScale s{2.5};
  EXPECT_EQ(s.colour(-2.5), DivergingScale::kNegative);
  EXPECT_EQ(s.colour(0), DivergingScale::kZero);
  EXPECT_EQ(s.colour(0), (Colour{255, 255, 255, 255}));
  EXPECT_EQ(s.colour(2.5), DivergingScale::kPositive);
  EXPECT_EQ(s.colour(-1.25), DivergingScale::kLightNegative);
  EXPECT_EQ(s.colour(1.25), DivergingScale::kLightPositive);
  EXPECT_EQ(s.colour(100), DivergingScale::kPositive);  // clamped
  EXPECT_EQ(s.colour(-100), DivergingScale::kNegative);
  EXPECT_EQ(s.colour(kNaN), DivergingScale::kMissing);
  // Halfway from white to the light tints at a quarter of the limit, on both sides.
  EXPECT_EQ(s.colour(0.625), (Colour{250, 210, 193, 255}));
  EXPECT_EQ(s.colour(-0.625), (Colour{201, 226, 239, 255}));
}

TEST(ChartModel, TheScaleFitsTheLargestMagnitudeAndTicksInsideIt) {
  EXPECT_EQ(DivergingScale::fitted({-2.7, 0.5, kNaN, 1.0}).limit, 2.7);
  EXPECT_EQ(DivergingScale::fitted({0, 0}).limit, 1);
  EXPECT_EQ(DivergingScale::fitted({}).limit, 1);
  const DivergingScale s{2.7};
  EXPECT_EQ(s.ticks(), (std::vector<double>{-2, -1, 0, 1, 2}));  // nice_ticks(-2.7, 2.7) is -3..3
  EXPECT_EQ(s.tick_decimals(), 0);
  const std::vector<double> small = DivergingScale{0.03}.ticks();  // -0.03..0.03 in steps of 0.01
  ASSERT_EQ(small.size(), 7u);
  EXPECT_NEAR(small.front(), -0.03, 1e-15);
  EXPECT_EQ(small[3], 0.0);
  EXPECT_EQ(DivergingScale{0.03}.tick_decimals(), 2);
}

TEST(ChartModel, BoxTicksCoverTheDrawnBoxesTheMeanAndTheReference) {
  std::vector<BoxItem> boxes{{"a", five_number_summary({1, 2, 3, 4, 5}), 3.0},
                             {"skipped", {0, 0, kNaN, 0, 100, 5}, kNaN}};
  EXPECT_FALSE(drawable(boxes[1]));
  EXPECT_EQ(box_ticks(boxes).values, (std::vector<double>{1, 2, 3, 4, 5}));  // 0 need not be in
  EXPECT_EQ(box_ticks(boxes, 0.0).values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  boxes[0].mean = 9.0;
  EXPECT_EQ(box_ticks(boxes).values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
}

TEST(ChartModel, LineTicksSpanPointsAndBandsAndSkipNonFiniteOnes) {
  Series s;
  s.x = {2, 4, 6, kNaN};
  s.y = {10, 20, 30, 1000};
  s.lo = {5, 15, 25, 0};
  s.hi = {15, 25, 38, 0};
  const LineTicks t = line_ticks({s});
  EXPECT_EQ(t.x.values, (std::vector<double>{2, 3, 4, 5, 6}));
  EXPECT_EQ(t.y.values, (std::vector<double>{0, 10, 20, 30, 40}));
  EXPECT_EQ(line_ticks({s}, 100.0).y.values, (std::vector<double>{0, 20, 40, 60, 80, 100}));
}

TEST(ChartModel, TheLegendListsLabelledSeriesAndIsDrawnForTwoOrMore) {
  Series raw, average, other;
  average.label = "run 0";
  average.colour = palette(0);
  other.label = "run 1";
  other.colour = palette(1);
  const std::vector<LegendEntry> one = legend_entries({raw, average});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].label, "run 0");
  EXPECT_TRUE(one[0].line);
  EXPECT_FALSE(wants_legend(one));
  const std::vector<LegendEntry> two = legend_entries({raw, average, other});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].colour, palette(1));
  EXPECT_TRUE(wants_legend(two));
  EXPECT_EQ(palette(8), palette(0));
  EXPECT_NE(palette(1), palette(0));
}

// A long, noisy line with sharp one-point peaks: what a recorded sensor looks like.
void noisy_line(std::size_t n, std::vector<double>& x, std::vector<double>& y) {
  std::uint32_t state = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    state = state * 1664525u + 1013904223u;
    const double noise = static_cast<double>(state >> 8) / static_cast<double>(1u << 24) - 0.5;
    x.push_back(static_cast<double>(i) * 0.01);
    y.push_back(std::sin(static_cast<double>(i) * 0.001) * 100.0 + noise * 10.0 + (i % 997 == 0 ? 500.0 : 0.0));
  }
}

TEST(ChartModel, DecimationKeepsEveryColumnsLowestAndHighestPointAndAtMostTwoPerColumn) {
  std::vector<double> x, y;
  noisy_line(100000, x, y);
  const double lo = 100.0, hi = 700.0;  // points 10,000 .. 70,000
  const int columns = 400;
  const std::vector<std::size_t> kept = decimate(x, y, lo, hi, columns);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_LE(kept.size(), 2u * columns + 2u);
  std::size_t first = 0, last = 0;  // the visible points by a scan: [first, last)
  while (x[first] < lo) ++first;
  for (last = first; x[last] <= hi;) ++last;
  EXPECT_EQ(kept.front(), first - 1) << "the last point before the view, so the line reaches its left edge";
  EXPECT_EQ(kept.back(), last) << "the first point after it";
  for (std::size_t k = 1; k < kept.size(); ++k) ASSERT_LT(kept[k - 1], kept[k]) << "in order, no break";
  // Brute force: every column's lowest and highest value is among the kept points of that column.
  std::vector<double> col_min(columns, 1e300), col_max(columns, -1e300), kept_min(columns, 1e300), kept_max(columns, -1e300);
  const auto column = [&](std::size_t i) { return static_cast<std::size_t>(decimation_column(x[i], lo, hi, columns)); };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < lo || x[i] > hi) continue;
    col_min[column(i)] = std::min(col_min[column(i)], y[i]);
    col_max[column(i)] = std::max(col_max[column(i)], y[i]);
  }
  for (std::size_t k = 1; k + 1 < kept.size(); ++k) {
    kept_min[column(kept[k])] = std::min(kept_min[column(kept[k])], y[kept[k]]);
    kept_max[column(kept[k])] = std::max(kept_max[column(kept[k])], y[kept[k]]);
  }
  int peaks = 0;
  for (int c = 0; c < columns; ++c) {
    EXPECT_EQ(kept_min[c], col_min[c]) << "column " << c;
    EXPECT_EQ(kept_max[c], col_max[c]) << "column " << c;
    peaks += col_max[c] > 300.0;
  }
  EXPECT_EQ(peaks, 60) << "every one-point peak in the view survives (i % 997 == 0 for i in 10,000..70,000)";
}

TEST(ChartModel, DecimationBreaksTheLineAtNonFinitePointsAndKeepsUnsortedLinesWhole) {
  std::vector<double> x, y;
  for (int i = 0; i < 1000; ++i) {
    x.push_back(i);
    y.push_back(i == 500 ? kNaN : i % 7);
  }
  const std::vector<std::size_t> kept = decimate(x, y, 0, 999, 10);
  const auto gap = std::find(kept.begin(), kept.end(), kBreak);
  ASSERT_NE(gap, kept.end());
  EXPECT_LT(*(gap - 1), 500u);
  EXPECT_GT(*(gap + 1), 500u);
  EXPECT_EQ(std::count(kept.begin(), kept.end(), kBreak), 1);
  EXPECT_LE(kept.size(), 2u * 10 + 2 + 1 + 2) << "a column cut by the gap keeps two points on each side";
  // A recorder whose clock stepped back: nothing is thinned, nothing lost.
  std::swap(x[10], x[20]);
  const std::vector<std::size_t> all = decimate(x, y, 0, 999, 10);
  EXPECT_EQ(all.size(), 1000u) << "999 finite points and one break";
  // A view past the data keeps only the last point before it.
  y[500] = 1;
  std::swap(x[10], x[20]);
  EXPECT_EQ(decimate(x, y, 2000, 3000, 10), std::vector<std::size_t>{999});
}

TEST(ChartModel, TheXViewZoomsAroundThePointerPansAndStaysInsideTheSpan) {
  XView v;
  EXPECT_EQ(v.visible(0, 100), std::make_pair(0.0, 100.0));
  v.zoom(25, 0.5, 0, 100);  // 25 stays at a quarter of the width
  EXPECT_DOUBLE_EQ(v.x0, 12.5);
  EXPECT_DOUBLE_EQ(v.x1, 62.5);
  v.pan(-50, 0, 100);  // stops at the start
  EXPECT_DOUBLE_EQ(v.x0, 0);
  EXPECT_DOUBLE_EQ(v.x1, 50);
  v.pan(80, 0, 100);
  EXPECT_DOUBLE_EQ(v.x0, 50);
  EXPECT_DOUBLE_EQ(v.x1, 100);
  for (int i = 0; i < 100; ++i) v.zoom(99, 0.5, 0, 100);
  EXPECT_NEAR(v.x1 - v.x0, 100 * XView::kMinFraction, 1e-9) << "no narrower than the minimum";
  EXPECT_TRUE(v.x0 >= 0 && v.x1 <= 100);
  v.zoom(50, 1e9, 0, 100);
  EXPECT_FALSE(v.zoomed()) << "zoomed out past the span: the full span";
  v.set(80, 30, 0, 100);
  EXPECT_EQ(v.visible(0, 100), std::make_pair(30.0, 80.0));
  EXPECT_EQ(v.visible(0, 50), std::make_pair(30.0, 50.0)) << "a shorter span clips the view";
  v.set(-10, 200, 0, 100);
  EXPECT_FALSE(v.zoomed());
  v.pan(10, 0, 100);
  EXPECT_FALSE(v.zoomed()) << "the full span does not pan";
}

TEST(ChartModel, TheNearestPointIsFoundInSortedAndUnsortedLines) {
  EXPECT_EQ(nearest_point({0, 1, 2, 3}, 2.4), 2u);
  EXPECT_EQ(nearest_point({0, 1, 2, 3}, 2.6), 3u);
  EXPECT_EQ(nearest_point({0, 1, 2, 3}, -5), 0u);
  EXPECT_EQ(nearest_point({0, 1, 2, 3}, 9), 3u);
  EXPECT_EQ(nearest_point({3, 0, 2, 1}, 0.9), 3u);
  EXPECT_EQ(nearest_point({}, 1), 0u);
  EXPECT_EQ(nearest_point({kNaN}, 1), 1u);
}

}  // namespace
}  // namespace eurosim::chart
