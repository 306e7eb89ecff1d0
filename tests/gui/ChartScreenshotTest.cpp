// The Training tab's charts under a (virtual) display: the learning curves, the weight heat map and the box
// plot are drawn with axes whose tick marks sit where the chart model puts them, a legend for two runs, and
// the heat map's colour bar on the model's diverging scale with its zero tick in the middle.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/gui/ScreenshotUtil.h"
#include "core/common/ChartModel.h"
#include "core/learn/Evaluation.h"
#include "render/Layout.h"
#include "render/Plots.h"

namespace eurosim::render {
namespace {

constexpr int kW = 1280;
constexpr int kH = 1300;  // tall enough for the box plot under the heat map
constexpr int kEpisodes = 200;

bool same(Rgba a, Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}
bool same(Rgba a, chart::Colour b, int tolerance) { return same(a, to_rgba(b), tolerance); }
bool axis_at(const Image& img, int x, int y) { return same(img.at(x, y), chart_theme::kAxis, 8); }

/// Two runs trained on a small grid map, the best saved and evaluated on two maps: all three charts show.
struct TrainingShot {
  TempDir dir;
  std::string policy = dir.file("p.json");
  std::vector<std::string> maps{EUROSIM_MAPS_DIR "/thesis/small_1.json", EUROSIM_MAPS_DIR "/thesis/medium_1.json"};
  std::string error;
  int exit_code = -1;
  Image image;

  TrainingShot() {
    GuiOptions o;
    o.map = load_reference_map();
    o.policy_path = EUROSIM_DEFAULT_POLICY;
    o.theme_path = EUROSIM_THEME;
    o.script = "panel training\ntrain " + maps[0] + " episodes=" + std::to_string(kEpisodes) +
               " runs=2 seed=5\nwait-training\nsave-policy " + policy + "\nevaluate " + policy + " on " + maps[0] +
               " " + maps[1] + "\n";
    o.screenshot_path = dir.file("training.png");
    o.width_px = kW;
    o.height_px = kH;
    o.frames = 2;
    exit_code = run_gui(o, error);
    if (exit_code == 0) image = Image::load(o.screenshot_path);
  }
};

/// A plot rectangle: x0, y0 its first pixel inside, x1, y1 one past the last (as render::Plot).
struct PlotRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int px(const chart::Ticks& t, double v) const {
    return static_cast<int>(std::floor(static_cast<float>(x0) + static_cast<float>((v - t.lo) / (t.hi - t.lo)) * static_cast<float>(x1 - x0)));
  }
  int py(const chart::Ticks& t, double v) const {
    const float y = static_cast<float>(y1) - static_cast<float>((v - t.lo) / (t.hi - t.lo)) * static_cast<float>(y1 - y0);
    return std::clamp(static_cast<int>(std::floor(y)), y0 - 1, y1);
  }
};

/// The plots in the side panel, top to bottom: bands of rows holding the plot background (or its grid).
std::vector<PlotRect> plot_rects(const Image& img) {
  const int from = static_cast<int>(layout_for(kW, kH).side_panel.x_px);
  std::vector<PlotRect> out;
  bool in = false;
  for (int y = 0; y < img.height; ++y) {
    int count = 0, lo = img.width, hi = -1;
    for (int x = from; x < img.width; ++x) {
      const Rgba p = img.at(x, y);
      if (!same(p, chart_theme::kPlotBackground, 0) && !same(p, chart_theme::kGrid, 0)) continue;
      ++count;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    if (count < 40) {
      in = false;
      continue;
    }
    // A flat line may cover nearly a whole row: a band resumes after a few rows at the same left edge.
    const bool resumes = !out.empty() && y - out.back().y1 <= 4 && std::abs(out.back().x0 - lo) <= 1;
    if (!in && !resumes) out.push_back({lo, y, hi + 1, y + 1});
    PlotRect& r = out.back();
    r.x0 = std::min(r.x0, lo);
    r.x1 = std::max(r.x1, hi + 1);
    r.y1 = y + 1;
    in = true;
  }
  return out;
}

/// Starts of the runs of axis-coloured pixels along a row or a column.
std::vector<int> axis_runs(const Image& img, int fixed, int from, int to, bool along_row) {
  std::vector<int> starts;
  bool in = false;
  for (int i = from; i <= to; ++i) {
    const bool on = along_row ? axis_at(img, i, fixed) : axis_at(img, fixed, i);
    if (on && !in) starts.push_back(i);
    in = on;
  }
  return starts;
}

/// `got` and `want` are equally long and pairwise within 1 px.
testing::AssertionResult ticks_match(const std::vector<int>& got, const std::vector<int>& want) {
  bool ok = got.size() == want.size();
  for (std::size_t i = 0; ok && i < got.size(); ++i) ok = std::abs(got[i] - want[i]) <= 1;
  if (ok) return testing::AssertionSuccess();
  std::string g, w;
  for (int v : got) g += std::to_string(v) + " ";
  for (int v : want) w += std::to_string(v) + " ";
  return testing::AssertionFailure() << "tick marks at " << g << "expected at " << w;
}

/// The learning curves: x and y tick marks where the model puts them, a legend of both runs.
void check_learning_curves(const Image& img, const PlotRect& p) {
  // x: the episodes at the end of each of the 100 buckets, 2..200; the marks under the frame are exactly
  // the model's ticks (the pixels between them are background).
  const chart::Ticks x = chart::nice_ticks(kEpisodes / 100.0, kEpisodes);
  std::vector<int> want;
  for (const double v : x.values) want.push_back(std::clamp(p.px(x, v), p.x0 - 1, p.x1));
  EXPECT_TRUE(ticks_match(axis_runs(img, p.y1 + 2, p.x0 - 2, p.x1 + 1, true), want));
  // y: the axis runs from the first tick to the last, so both ends have a mark; 4 to 7 marks in all.
  const std::vector<int> y_marks = axis_runs(img, p.x0 - 3, p.y0 - 2, p.y1 + 1, false);
  ASSERT_GE(y_marks.size(), 4u);
  EXPECT_LE(y_marks.size(), 7u);
  EXPECT_LE(std::abs(y_marks.front() - p.y0), 1);
  EXPECT_LE(std::abs(y_marks.back() - p.y1), 1);
  // The legend above the plot: a line sample in each run's colour.
  for (std::size_t run = 0; run < 2; ++run) {
    int longest = 0;
    for (int y = p.y0 - 30; y < p.y0; ++y) {
      int len = 0;
      for (int xx = p.x0 - 40; xx < p.x1; ++xx) {
        len = same(img.at(xx, y), chart::palette(run), 3) ? len + 1 : 0;
        longest = std::max(longest, len);
      }
    }
    EXPECT_GE(longest, 12) << "legend sample of run " << run;
  }
}

/// The box plot: value-axis tick marks at the model's ticks of the same evaluation, the box, the optimum.
void check_box_plot(const Image& img, const PlotRect& p, const TrainingShot& shot) {
  // The same evaluation the window ran, through the model: the marks left of the frame are its ticks.
  const Loaded<learn::Evaluation> e = learn::evaluate_policy_files({shot.policy}, shot.maps);
  ASSERT_TRUE(e.ok()) << e.error;
  const chart::Ticks y = chart::box_ticks({{"p", e.value->policies[0].gap}}, 0.0);
  std::vector<int> want;
  for (const double v : y.values) want.push_back(p.py(y, v));
  std::sort(want.begin(), want.end());
  EXPECT_TRUE(ticks_match(axis_runs(img, p.x0 - 3, p.y0 - 2, p.y1 + 1, false), want));
  // The box in the first series colour, and the dashed reference line at gap 0.
  int box = 0;
  for (int yy = p.y0; yy < p.y1; ++yy) {
    for (int xx = p.x0; xx < p.x1; ++xx) box += same(img.at(xx, yy), chart::palette(0), 3);
  }
  EXPECT_GT(box, 20);
  int dashes = 0;
  for (int xx = p.x0; xx < p.x1; ++xx) {
    for (int dy = -1; dy <= 1; ++dy) dashes += same(img.at(xx, p.py(y, 0.0) + dy), chart_theme::kReference, 40);
  }
  EXPECT_GT(dashes, (p.x1 - p.x0) / 3);
}

/// The heat map's colour bar: the model's scale from +limit to -limit, white and a tick at 0 in the middle.
void check_colour_bar(const Image& img) {
  // The bar's top row: the scale's +limit colour inside the frame (a cell of that colour has no frame).
  const int from = static_cast<int>(layout_for(kW, kH).side_panel.x_px);
  int bx = -1, by = -1;
  for (int y = 1; y < img.height && bx < 0; ++y) {
    for (int x = from + 1; x + 12 < img.width; ++x) {
      if (same(img.at(x, y), chart::DivergingScale::kPositive, 4) && same(img.at(x + 11, y), chart::DivergingScale::kPositive, 4) &&
          axis_at(img, x - 1, y) && axis_at(img, x, y - 1) && axis_at(img, x + 12, y)) {
        bx = x;
        by = y;
        break;
      }
    }
  }
  ASSERT_GE(bx, 0) << "no colour bar";
  int bar_h = 0;
  while (by + bar_h < img.height && !axis_at(img, bx + 5, by + bar_h)) ++bar_h;
  ASSERT_GT(bar_h, 50);
  EXPECT_TRUE(same(img.at(bx + 5, by + bar_h - 1), chart::DivergingScale::kNegative, 4));
  const int zero = by + bar_h / 2;
  EXPECT_TRUE(same(img.at(bx + 5, zero), chart::DivergingScale::kZero, 6));
  // Tick marks right of the bar: 0 in the middle, the others in pairs ±v around it.
  const std::vector<int> marks = axis_runs(img, bx + 14, by - 1, by + bar_h, false);
  ASSERT_GE(marks.size(), 3u);
  EXPECT_LE(marks.size(), 7u);
  EXPECT_EQ(marks.size() % 2, 1u);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    EXPECT_LE(std::abs(marks[i] + marks[marks.size() - 1 - i] - 2 * zero), 2) << "tick " << i << " at " << marks[i];
  }
}

// One screenshot for the three charts (a GUI start costs more than the checks).
TEST(ChartScreenshot, TheTrainingTabsChartsHaveTheModelsTicksALegendAndTheColourBar) {
  REQUIRE_DISPLAY_OR_SKIP();
  const TrainingShot shot;
  ASSERT_EQ(shot.exit_code, 0) << shot.error;
  ASSERT_NE(shot.image.pixels, nullptr) << "the PNG cannot be decoded";
  const std::vector<PlotRect> plots = plot_rects(shot.image);
  ASSERT_EQ(plots.size(), 2u) << "the learning curves and the box plot";
  {
    SCOPED_TRACE("learning curves");
    check_learning_curves(shot.image, plots[0]);
  }
  {
    SCOPED_TRACE("box plot");
    check_box_plot(shot.image, plots[1], shot);
  }
  {
    SCOPED_TRACE("heat map");
    check_colour_bar(shot.image);
  }
}

}  // namespace
}  // namespace eurosim::render
