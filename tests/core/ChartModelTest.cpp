// The chart model both back-ends draw (plot/ for PNGs, render/ in the window): nice ticks for hand-checked
// ranges, the diverging colour scale's end points and zero, the axes of line charts and box plots, legends.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

}  // namespace
}  // namespace eurosim::chart
