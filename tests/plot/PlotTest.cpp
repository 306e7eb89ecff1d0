#include "plot/Canvas.h"
#include "plot/Charts.h"
#include "plot/Font.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>

namespace eurosim::plot {
namespace {

constexpr Color kRed{220, 20, 20, 255};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Font& test_font() {
  std::string error;
  const Font* font = Font::shared(error);
  if (font == nullptr) {
    ADD_FAILURE() << error;
    std::abort();
  }
  return *font;
}

/// Sets an environment variable for one scope and restores the previous value (or its absence).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

float segment_distance(float px, float py, Point a, Point b) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float t = std::clamp(((px - a.x) * dx + (py - a.y) * dy) / (dx * dx + dy * dy), 0.0f, 1.0f);
  return std::hypot(px - a.x - t * dx, py - a.y - t * dy);
}

bool reddish(Color c) { return c.r > c.g + 60 && c.r > c.b + 60; }

BoxPlotFigure sample_box_figure() {
  BoxPlotFigure f;
  f.title = "Score per feature set";
  f.y_label = "score";
  const char* names[] = {"ActionStates", "SMSF-static", "Multiple 60k", "PerAction"};
  const char* maps[] = {"medium_1", "medium_2", "medium_3"};
  for (int p = 0; p < 3; ++p) {
    BoxPanel panel;
    panel.title = maps[p];
    panel.reference = 370.5 - 10 * p;
    panel.reference_label = "optimum " + std::to_string(370.5 - 10 * p).substr(0, 5);
    for (int b = 0; b < 4; ++b) {
      const double m = 300 + 15 * b - 5 * p;
      panel.boxes.push_back({names[b], {m - 60, m - 20, m, m + 15, m + 40, 30}, m - 8});
    }
    f.panels.push_back(panel);
  }
  return f;
}

HeatMapFigure sample_heat_map() {
  HeatMapFigure f;
  f.title = "Weights per action and feature";
  f.colour_label = "weight";
  const char* actions[] = {"PickBox", "DropBox", "MoveTo", "Wait", "PushCup"};
  const char* features[] = {"DistanceToBox1", "DistanceToBox2", "BoxesCarried", "TimeLeft"};
  for (int r = 0; r < 20; ++r) f.row_names.push_back(std::string(actions[r % 5]) + ": " + features[r / 5]);
  for (int c = 0; c < 10; ++c) f.column_names.push_back("map " + std::to_string(c + 1));
  for (int r = 0; r < 20; ++r) {
    std::vector<double> row;
    for (int c = 0; c < 10; ++c) row.push_back(std::sin(r * 0.7 + c * 0.45) * (1.0 + 0.1 * c) * 2.5);
    f.values.push_back(row);
  }
  f.values[3][4] = kNaN;
  return f;
}

LineFigure sample_line_figure() {
  LineFigure f;
  f.title = "Learning curves";
  f.x_label = "episode";
  f.y_label = "score";
  for (int p = 0; p < 2; ++p) {
    LinePanel panel;
    panel.title = p == 0 ? "medium_1" : "large_1";
    panel.reference = p == 0 ? 370.5 : 520;
    panel.reference_label = p == 0 ? "optimum 370.5" : "best known 520";
    for (int s = 0; s < 3; ++s) {
      LineSeries series;
      series.label = s == 0 ? "per-action" : s == 1 ? "shared" : "tuned";
      series.colour = palette(static_cast<std::size_t>(s));
      for (int i = 0; i <= 100; ++i) {
        const double x = i * 200.0;
        const double y = (p == 0 ? 350 : 480) * (1 - std::exp(-i / (12.0 + 8 * s))) - 10 * s;
        series.x.push_back(x);
        series.y.push_back(y);
        series.lo.push_back(y - 25 * std::exp(-i / 60.0) - 5);
        series.hi.push_back(y + 20 * std::exp(-i / 60.0) + 5);
      }
      panel.series.push_back(series);
    }
    f.panels.push_back(panel);
  }
  return f;
}

// --- Canvas primitives ------------------------------------------------------------------------------------

TEST(Canvas, FillRectCoversExactlyItsPixels) {
  Canvas c(20, 20);
  c.fill_rect({5, 5, 4, 3}, kRed);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) {
      const bool inside = x >= 5 && x < 9 && y >= 5 && y < 8;
      EXPECT_EQ(c.at(x, y), inside ? kRed : kWhite) << x << "," << y;
    }
  }
  EXPECT_EQ(c.at(-1, 0), (Color{0, 0, 0, 0}));
}

TEST(Canvas, FractionalRectAndAlphaBlendHalfway) {
  Canvas c(10, 10);
  c.fill_rect({2.5f, 2, 1, 1}, kBlack);  // half of pixels (2,2) and (3,2)
  EXPECT_NEAR(c.at(2, 2).r, 128, 1);
  EXPECT_NEAR(c.at(3, 2).r, 128, 1);
  c.fill_rect({5, 5, 1, 1}, kBlack.with_alpha(128));
  EXPECT_NEAR(c.at(5, 5).g, 127, 1);
  EXPECT_EQ(c.at(5, 5).a, 255);
}

TEST(Canvas, AntiAliasedLineCoversTheSegmentAndNothingFarFromIt) {
  Canvas c(64, 48);
  const Point a{10, 10}, b{50, 30};
  c.line(a, b, kBlack, 2);
  int partial = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const float d = segment_distance(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, a, b);
      const Color p = c.at(x, y);
      if (d <= 0.45f) {
        EXPECT_EQ(p, kBlack) << x << "," << y;
      }
      if (d >= 2.0f) {
        EXPECT_EQ(p, kWhite) << x << "," << y;
      }
      if (p != kBlack && p != kWhite) ++partial;
    }
  }
  EXPECT_GT(partial, 40);  // grey edge pixels: it is anti-aliased
}

TEST(Canvas, DashedLineHasGaps) {
  Canvas c(60, 10);
  c.dashed_line({0, 5}, {60, 5}, kBlack, 2, 6, 4);
  EXPECT_EQ(c.at(2, 4), kBlack);   // first dash: 0..6
  EXPECT_EQ(c.at(8, 4), kWhite);   // gap: 6..10
  EXPECT_EQ(c.at(12, 4), kBlack);  // second dash: 10..16
}

TEST(Canvas, PolygonFillsInsideOnlyAndBlendsTranslucently) {
  Canvas c(40, 40);
  c.fill_polygon({{5, 5}, {35, 5}, {35, 35}, {5, 35}}, kRed.with_alpha(128));
  const Color mid = c.at(20, 20);
  EXPECT_NEAR(mid.r, (220 + 255) / 2, 2);
  EXPECT_NEAR(mid.g, (20 + 255) / 2, 2);
  EXPECT_EQ(c.at(2, 20), kWhite);
  EXPECT_EQ(c.at(36, 36), kWhite);
  Canvas t(40, 40);
  t.fill_polygon({{20, 2}, {38, 38}, {2, 38}}, kBlack);
  EXPECT_EQ(t.at(20, 30), kBlack);
  EXPECT_EQ(t.at(4, 6), kWhite);
}

TEST(Canvas, PrimitivesIgnoreNonFiniteCoordinates) {
  Canvas c(10, 10);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  c.line({0, 0}, {inf, 3}, kBlack, 2);
  c.fill_rect({nan, 0, 3, 3}, kBlack);
  c.fill_polygon({{0, 0}, {nan, 5}, {5, 5}}, kBlack);
  c.polyline({{0, 0}, {5, 5}, {inf, inf}}, kBlack, 1);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) EXPECT_EQ(c.at(x, y), kWhite);
  }
}

// --- Text ---------------------------------------------------------------------------------------------------

struct Ink {
  int count = 0, outside = 0, min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

Ink ink_of(const Canvas& c, Rect box) {
  Ink ink;
  for (int y = 0; y < c.height(); ++y) {
    for (int x = 0; x < c.width(); ++x) {
      if (c.at(x, y) == kWhite) continue;
      ++ink.count;
      if (!box.contains(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f)) ++ink.outside;
      ink.min_x = std::min(ink.min_x, x), ink.max_x = std::max(ink.max_x, x);
      ink.min_y = std::min(ink.min_y, y), ink.max_y = std::max(ink.max_y, y);
    }
  }
  return ink;
}

TEST(Text, InksInsideItsMeasuredBoxOnly) {
  const Font& font = test_font();
  Canvas c(240, 80);
  TextStyle style;
  style.size_px = 16;
  const std::string text = "Hello, Plot 123 gj";
  const Rect box = c.text(font, {20, 40}, text, style);
  const Ink ink = ink_of(c, box);
  EXPECT_GT(ink.count, 100);
  EXPECT_EQ(ink.outside, 0);
  const float width = font.text_width(text, 16);
  EXPECT_GT(static_cast<float>(ink.max_x - ink.min_x), 0.85f * width);
  EXPECT_LE(static_cast<float>(ink.max_x - ink.min_x), width + 1);
  EXPECT_LT(ink.max_y, 40 + 5);           // descenders stay near the baseline
  EXPECT_GT(ink.min_y, 40 - 16);          // capitals stay under the ascent
  EXPECT_EQ(Canvas::text_box(font, {20, 40}, text, style).x, box.x);
}

TEST(Text, RotatedTextReadsUpwardsInsideItsBox) {
  const Font& font = test_font();
  Canvas c(80, 240);
  TextStyle style;
  style.size_px = 14;
  style.vertical = true;
  style.h = HAlign::centre;
  style.v = VAlign::middle;
  const std::string text = "score per episode";
  const Rect box = c.text(font, {40, 120}, text, style);
  const Ink ink = ink_of(c, box);
  EXPECT_GT(ink.count, 100);
  EXPECT_EQ(ink.outside, 0);
  EXPECT_GT(box.h, box.w * 3);  // tall and narrow
  EXPECT_NEAR((ink.min_y + ink.max_y) / 2.0, 120, 3);
  EXPECT_NEAR((ink.min_x + ink.max_x) / 2.0, 40, 3);
}

TEST(Text, AlignmentsPlaceTheBoxAroundTheAnchor) {
  const Font& font = test_font();
  TextStyle s;
  s.size_px = 12;
  s.h = HAlign::right;
  s.v = VAlign::top;
  const float w = font.text_width("42.5", 12);
  const Rect right = Canvas::text_box(font, {100, 50}, "42.5", s);
  EXPECT_NEAR(right.right(), 100 + 1, 1.5);  // 1 px border
  EXPECT_NEAR(right.y, 50 - 1, 1.5);
  s.h = HAlign::centre;
  const Rect centre = Canvas::text_box(font, {100, 50}, "42.5", s);
  EXPECT_NEAR(centre.x + centre.w / 2, 100, 1.5);
  EXPECT_NEAR(centre.w, w + 2, 1.5);
}

TEST(Text, Utf8DecodesAndInvalidBytesBecomeReplacementCharacters) {
  EXPECT_EQ(decode_utf8("a\xC3\xA9\xE2\x80\x93"), (std::vector<std::uint32_t>{'a', 0xE9, 0x2013}));
  EXPECT_EQ(decode_utf8("\xFF" "b"), (std::vector<std::uint32_t>{0xFFFD, 'b'}));
  EXPECT_EQ(decode_utf8("\xE2\x80"), (std::vector<std::uint32_t>{0xFFFD, 0xFFFD}));
}

// --- Axes ---------------------------------------------------------------------------------------------------

bool nice_step(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6;
}

TEST(Axis, NiceTicksAreRoundCoverTheDataAndNumberFourToSeven) {
  const Ticks t = nice_ticks(0.3, 9.7);
  EXPECT_EQ(t.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const Ticks scores = nice_ticks(301.5, 370.5);  // scores: 0 need not be included
  EXPECT_GE(scores.lo, 250);
  EXPECT_LE(scores.lo, 301.5);
  EXPECT_GE(scores.hi, 370.5);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-4, 6), unit(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const double scale = std::pow(10.0, exponent(rng));
    const double a = unit(rng) * scale, b = a + std::abs(unit(rng)) * scale;
    const Ticks k = nice_ticks(a, b);
    ASSERT_GE(k.values.size(), 4u) << a << " " << b;
    ASSERT_LE(k.values.size(), 7u) << a << " " << b;
    ASSERT_LE(k.lo, a);
    ASSERT_GE(k.hi, b);
    ASSERT_TRUE(nice_step(k.step)) << k.step;
  }
  EXPECT_EQ(nice_ticks(5, 5).values.size() >= 2, true);
  EXPECT_EQ(format_tick(-0.0001, 2), "0.00");
  EXPECT_EQ(format_tick(2.5, 1), "2.5");
}

// --- Figures ------------------------------------------------------------------------------------------------

TEST(BoxPlot, MedianAndReferenceLandOnTheAxisMapping) {
  BoxPlotFigure f;
  BoxPanel panel;
  panel.title = "medium_1";
  panel.reference = 370.5;
  panel.reference_label = "optimum 370.5";
  panel.boxes.push_back({"ActionStates", {200, 260, 300, 320, 350, 30}, 240});
  panel.boxes.push_back({"SMSF-static", {220, 280, 310, 340, 360, 30}, 330});
  panel.boxes.push_back({"Multiple 60k", {150, 200, 250, 270, 300, 30}, 210});
  f.panels.push_back(panel);
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.panels.size(), 1u);
  const PanelGeometry& g = r.panels[0];
  EXPECT_LE(g.y.lo, 150);
  EXPECT_GE(g.y.hi, 370.5);
  EXPECT_GT(g.y.lo, 0);  // a score axis need not include 0
  const Canvas& c = *r.canvas;
  for (std::size_t i = 0; i < panel.boxes.size(); ++i) {
    const float cx = g.x.to_px(static_cast<double>(i) + 0.5);
    const auto y = static_cast<int>(std::floor(g.y.to_px(panel.boxes[i].stats.median)));
    EXPECT_EQ(c.at(static_cast<int>(cx) - 10, y), theme::kMedian) << "box " << i;
    EXPECT_NE(c.at(static_cast<int>(cx) - 10, y - 4), theme::kMedian);
    EXPECT_NE(c.at(static_cast<int>(cx) - 10, y + 4), theme::kMedian);
  }
  const auto ref_y = static_cast<int>(std::floor(g.y.to_px(370.5)));
  int red = 0;
  for (int x = static_cast<int>(g.plot.x); x < static_cast<int>(g.plot.x + g.plot.w / 2); ++x) {
    red += reddish(c.at(x, ref_y)) ? 1 : 0;
    EXPECT_FALSE(reddish(c.at(x, ref_y + 4)));
  }
  EXPECT_GT(red, static_cast<int>(g.plot.w / 2 * 0.4));
  EXPECT_LT(red, static_cast<int>(g.plot.w / 2 * 0.9));  // dashed
}

TEST(BoxPlot, TickMarksSitAtTheChartModelsTicks) {
  // The PNG back-end takes its axis from the chart model, as the workbench's ImGui back-end does.
  const BoxPlotFigure f = sample_box_figure();
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok()) << r.error;
  const BoxPanel& panel = f.panels[0];
  const chart::Ticks ticks = chart::box_ticks(panel.boxes, panel.reference);
  const PanelGeometry& g = r.panels[0];
  EXPECT_EQ(g.y.lo, ticks.lo);
  EXPECT_EQ(g.y.hi, ticks.hi);
  ASSERT_GE(ticks.values.size(), 4u);
  const int x = static_cast<int>(g.plot.x) - 3;  // in the 4 px tick marks left of the frame
  for (const double v : ticks.values) {
    const int y = static_cast<int>(std::floor(g.y.to_px(v)));
    EXPECT_EQ(r.canvas->at(x, y), theme::kAxis) << "tick " << v;
    EXPECT_EQ(r.canvas->at(x, y + 3), kWhite) << "between ticks, under " << v;
  }
}

TEST(HeatMap, CellsFollowTheDivergingScale) {
  HeatMapFigure f;
  f.row_names = {"PickBox: DistanceToBox1", "b"};
  f.column_names = {"x", "y", "z"};
  f.values = {{2.0, -2.0, 0.0}, {kNaN, 1.0, -0.5}};
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok()) << r.error;
  const PanelGeometry& g = r.panels[0];
  const auto cell = [&](int row, int column) {
    return r.canvas->at(static_cast<int>(g.x.to_px(column + 0.5)), static_cast<int>(g.y.to_px(row + 0.5)));
  };
  EXPECT_EQ(cell(0, 0), theme::kPositive);
  EXPECT_EQ(cell(0, 1), theme::kNegative);
  EXPECT_EQ(cell(0, 2), kWhite);
  EXPECT_EQ(cell(1, 0), theme::kMissing);
  EXPECT_EQ(cell(1, 1), chart::DivergingScale{2.0}.colour(1.0));
  EXPECT_GT(g.plot.x, test_font().text_width("PickBox: DistanceToBox1", 11));  // the long name fits
}

TEST(HeatMap, AllZeroMatrixIsWhite) {
  HeatMapFigure f;
  f.values = {{0, 0}, {0, 0}};
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok()) << r.error;
  const PanelGeometry& g = r.panels[0];
  EXPECT_EQ(r.canvas->at(static_cast<int>(g.x.to_px(1.5)), static_cast<int>(g.y.to_px(0.5))), kWhite);
}

TEST(LineChart, BandsAndLinesLandWhereTheAxesSay) {
  LineFigure f;
  LinePanel panel;
  LineSeries s;
  s.label = "tuned";
  s.colour = kRed;
  s.width = 2;
  s.x = {0, 10, 20, 30};
  s.y = {0, 10, 20, 30};
  s.lo = {-5, 5, 15, 25};
  s.hi = {5, 15, 25, 35};
  panel.series.push_back(s);
  f.panels.push_back(panel);
  f.legend = false;
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok()) << r.error;
  const PanelGeometry& g = r.panels[0];
  const Canvas& c = *r.canvas;
  const auto px = [&](double x, double y) { return c.at(static_cast<int>(g.x.to_px(x)), static_cast<int>(g.y.to_px(y))); };
  EXPECT_EQ(px(17, 17), kRed);  // on the line
  const Color band = px(17, 20.5);
  EXPECT_GT(band.r, band.g);    // tinted by the band
  EXPECT_GT(band.g, 150);       // but translucent
  EXPECT_EQ(px(17, 29), kWhite);  // above the band
}

TEST(Figures, EmptyInputGivesASmallNoDataCanvas) {
  const std::vector<Rendered> all{render(BoxPlotFigure{}), render(HeatMapFigure{}), render(LineFigure{}),
                                  render(StackedBarFigure{}), render(BarFigure{})};
  for (const Rendered& r : all) {
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_LE(r.canvas->width(), 400);
    EXPECT_GT(ink_of(*r.canvas, {0, 0, 1e4f, 1e4f}).count, 50);  // the message
  }
  LineFigure empty_series;
  empty_series.panels.push_back({"p", {LineSeries{}}, std::nullopt, ""});
  EXPECT_TRUE(render(empty_series).ok());
}

TEST(Figures, NonFiniteNumbersAreSkipped) {
  const double inf = std::numeric_limits<double>::infinity();
  BoxPlotFigure box;
  box.panels.push_back({"p", {{"a", {kNaN, 1, 2, 3, inf, 3}, kNaN}, {"b", {0, 1, kNaN, 3, 4, 3}, 2}}, kNaN, "ref"});
  EXPECT_TRUE(render(box).ok());
  LineFigure line;
  LineSeries s;
  s.x = {0, 1, kNaN, 3, 4};
  s.y = {1, inf, 2, 3, -inf};
  s.lo = {0, kNaN, 1, 2, 3};
  s.hi = {2, 3, kNaN, 4, 5};
  line.panels.push_back({"p", {s}, inf, "r"});
  EXPECT_TRUE(render(line).ok());
  BarFigure bar;
  bar.bars = {"a", "b"};
  bar.values = {kNaN, 3};
  bar.whisker_lo = {1, kNaN};
  bar.whisker_hi = {2, 4};
  EXPECT_TRUE(render(bar).ok());
  StackedBarFigure stacked;
  stacked.panels.push_back({"p", {"a", "b"}, {"x", "y"}, {{0.5, kNaN}, {inf, -1}}});
  EXPECT_TRUE(render(stacked).ok());
  HeatMapFigure heat;
  heat.values = {{kNaN, inf}, {-inf}};
  EXPECT_TRUE(render(heat).ok());
}

TEST(Figures, SameInputGivesSameBytes) {
  EXPECT_EQ(render(sample_box_figure()).canvas->encode_png(), render(sample_box_figure()).canvas->encode_png());
  EXPECT_EQ(render(sample_heat_map()).canvas->encode_png(), render(sample_heat_map()).canvas->encode_png());
  EXPECT_EQ(render(sample_line_figure()).canvas->encode_png(), render(sample_line_figure()).canvas->encode_png());
}

TEST(Figures, LongBoxLabelsEnlargeThePanelInsteadOfOverlapping) {
  BoxPlotFigure f;
  BoxPanel p;
  for (const char* name : {"AVeryLongFeatureSetNameNumberOne", "AnotherQuiteLongFeatureSetName", "Short"}) {
    p.boxes.push_back({name, {1, 2, 3, 4, 5, 10}, 3});
  }
  f.panels.push_back(p);
  const Rendered r = render(f);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r.canvas->height(), f.panel_height + 40);
  EXPECT_LT(r.panels[0].plot.bottom() + test_font().text_width("AVeryLongFeatureSetNameNumberOne", 11),
            static_cast<float>(r.canvas->height()));
}

// --- PNG and files ------------------------------------------------------------------------------------------

TEST(Png, EncodesAndDecodesToTheSamePixels) {
  for (const Color background : {kWhite, Color{0, 0, 0, 0}}) {
    Canvas c(37, 23, background);
    c.line({2, 2}, {30, 20}, kRed.with_alpha(200), 3);
    c.fill_rect({10, 3, 5, 5}, Color{10, 200, 30, 255});
    const std::string png = c.encode_png();
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                  static_cast<int>(png.size()), &w, &h, &channels, 4);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(w, 37);
    EXPECT_EQ(h, 23);
    EXPECT_EQ(channels, background.a == 255 ? 3 : 4);
    EXPECT_TRUE(std::equal(c.rgba().begin(), c.rgba().end(), pixels));
    stbi_image_free(pixels);
  }
}

TEST(Png, WritePngNamesTheFileWhenTheFolderIsMissing) {
  const std::string path = "/nonexistent-eurosim-dir/figure.png";
  const std::string error = write_png(path, Canvas(4, 4));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  const std::string ok_path = ::testing::TempDir() + "eurosim_plot_test.png";
  ASSERT_EQ(write_png(ok_path, Canvas(4, 4)), "");
  std::ifstream in(ok_path, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  std::remove(ok_path.c_str());
}

TEST(Font, MissingFontIsAnErrorNamingThePath) {
  const char* missing = "/nonexistent/NoSuchFont.ttf";
  {
    const ScopedEnv env("EUROSIM_FONT", missing);
    EXPECT_EQ(Font::default_path(), missing);
    for (const Rendered& r : {render(sample_box_figure()), render(HeatMapFigure{}), render(LineFigure{})}) {
      EXPECT_FALSE(r.ok());
      EXPECT_NE(r.error.find(missing), std::string::npos) << r.error;
      EXPECT_NE(r.error.find("install fonts-dejavu-core"), std::string::npos) << r.error;
    }
  }
  EXPECT_TRUE(render(sample_box_figure()).ok());  // restored: the default font again
  const std::string not_a_font = ::testing::TempDir() + "eurosim_not_a_font.ttf";
  std::ofstream(not_a_font) << "hello";
  std::string error;
  EXPECT_EQ(Font::cached(not_a_font, error), nullptr);
  EXPECT_NE(error.find(not_a_font), std::string::npos) << error;
  std::remove(not_a_font.c_str());
}

TEST(Font, FoundThroughTheEnvironmentDebiansPathOrFontconfig) {
  const std::string debian = kDebianDejaVuSans;
  ASSERT_TRUE(std::ifstream(debian).good()) << "the test needs fonts-dejavu-core";
  FontLookup f = find_font("/some/font.ttf", debian, "DejaVu Sans");
  EXPECT_EQ(f.path, "/some/font.ttf");  // an explicit choice is taken as given (and reported when loaded)
  EXPECT_EQ(f.how, "$EUROSIM_FONT");
  f = find_font("", debian, "DejaVu Sans");
  EXPECT_EQ(f.path, debian);
  EXPECT_EQ(f.how, "Debian's fonts-dejavu-core");
  // Not at Debian's path (another distribution): fontconfig's file for the family.
  f = find_font(nullptr, "/nonexistent/DejaVuSans.ttf", "DejaVu Sans");
  EXPECT_EQ(f.how, "fontconfig");
  EXPECT_NE(f.path.find("DejaVuSans"), std::string::npos) << f.path;
  std::string error;
  EXPECT_NE(Font::cached(f.path, error), nullptr) << error;
  // A family fontconfig does not have: its substitute is not taken, and the message says what was tried.
  f = find_font(nullptr, "/nonexistent/DejaVuSans.ttf", "No Such Family EuroSim");
  EXPECT_EQ(f.path, "");
  EXPECT_NE(f.error.find("$EUROSIM_FONT is not set, /nonexistent/DejaVuSans.ttf does not exist and fontconfig knows "
                         "no \"No Such Family EuroSim\" (install fonts-dejavu-core"),
            std::string::npos)
      << f.error;
}

/// Writes the sample figures to $EUROSIM_PLOT_SAMPLES (a folder) for a person to look at.
TEST(Samples, WriteWhenAsked) {
  const char* folder = std::getenv("EUROSIM_PLOT_SAMPLES");
  if (folder == nullptr) GTEST_SKIP() << "set EUROSIM_PLOT_SAMPLES to a folder to write the sample figures";
  const std::string dir = std::string(folder) + "/";
  EXPECT_EQ(write_png(dir + "boxplot.png", *render(sample_box_figure()).canvas), "");
  EXPECT_EQ(write_png(dir + "heatmap.png", *render(sample_heat_map()).canvas), "");
  EXPECT_EQ(write_png(dir + "lines.png", *render(sample_line_figure()).canvas), "");
  StackedBarFigure stacked;
  stacked.title = "Actions chosen";
  for (int p = 0; p < 2; ++p) {
    StackedBarPanel panel;
    panel.title = p == 0 ? "medium_1" : "large_1";
    panel.bars = {"ActionStates", "SMSF-static", "Multiple 60k"};
    panel.segments = {"PickBox", "DropBox", "MoveTo", "Wait"};
    panel.shares = {{0.4, 0.3, 0.2, 0.1}, {0.25, 0.25, 0.35, 0.15}, {0.5, 0.2, 0.25, 0.05}};
    stacked.panels.push_back(panel);
  }
  EXPECT_EQ(write_png(dir + "stacked.png", *render(stacked).canvas), "");
  BarFigure bar;
  bar.title = "Mean score";
  bar.y_label = "score";
  bar.bars = {"ActionStates", "SMSF-static", "Multiple 60k", "PerAction"};
  bar.values = {310, 325, 290, 350};
  bar.whisker_lo = {290, 300, 270, 340};
  bar.whisker_hi = {330, 345, 305, 362};
  bar.reference = 370.5;
  bar.reference_label = "optimum 370.5";
  EXPECT_EQ(write_png(dir + "bars.png", *render(bar).canvas), "");
}

}  // namespace
}  // namespace eurosim::plot
