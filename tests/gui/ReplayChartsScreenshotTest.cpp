// The replay's timeline and charts under a (virtual) display: the events as ticks under the time slider in
// their kinds' colours, at the slider's positions of their times; `replay-view` zooms every chart of the
// replay at once (the cursor line moves to where the zoomed axis puts it).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tests/gui/ScreenshotUtil.h"
#include "core/common/AtomicFile.h"
#include "core/common/ChartModel.h"
#include "core/learn/PolicyFile.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "render/Layout.h"
#include "render/Plots.h"
#include "workbench/LiveView.h"

namespace eurosim::render {
namespace {

constexpr int kW = 1280;
constexpr int kH = 1300;  // the score and two signal charts fit under the replay's details

bool same(Rgba a, Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

/// A 20 s match with the default policy (carpets, stands, clapperboards: events of several kinds), recorded.
struct Recorded {
  Map map = load_reference_map();
  TempDir dir;
  std::string path = dir.file("match.jsonl");
  Recorded() {
    static const learn::Policy policy = *learn::load_policy_file(EUROSIM_DEFAULT_POLICY).policy;
    match::MatchConfig c;
    c.policy = {&policy.q, policy.features};
    c.duration_s = 20.0;
    match::NavMeshNavigatorFactory navigators;
    match::Match m(map, c, std::ref(navigators));
    m.run();
    EXPECT_TRUE(write_file_atomically(path, match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"})).ok);
  }
};

/// The workbench after `script`, as a screenshot.
Image shot(const Map& map, const TempDir& dir, const std::string& script, const std::string& name) {
  GuiOptions o;
  o.map = map;
  o.policy_path = EUROSIM_DEFAULT_POLICY;
  o.theme_path = EUROSIM_THEME;
  o.script = script;
  o.screenshot_path = dir.file(name);
  o.width_px = kW;
  o.height_px = kH;
  o.frames = 2;
  std::string error;
  EXPECT_EQ(run_gui(o, error), 0) << error;
  if (const char* keep = std::getenv("EUROSIM_SCREENSHOT_DIR"); keep != nullptr && *keep != '\0') {
    std::error_code ec;
    fs::copy_file(o.screenshot_path, fs::path(keep) / name, fs::copy_options::overwrite_existing, ec);
  }
  return Image::load(o.screenshot_path);
}

int panel_x() { return static_cast<int>(layout_for(kW, kH).side_panel.x_px); }

/// Rows of the side panel with a run of the plot background: [first row, last row] of each band, and the
/// leftmost and rightmost plot pixel (background, grid, or `also`) in it.
struct Band {
  int y0 = 0, y1 = 0, x0 = 0, x1 = 0;
};
std::vector<Band> plot_bands(const Image& img, const std::vector<Rgba>& also) {
  std::vector<Band> out;
  bool in = false;
  for (int y = 0; y < img.height; ++y) {
    int count = 0, lo = img.width, hi = -1;
    for (int x = panel_x(); x < img.width; ++x) {
      const Rgba p = img.at(x, y);
      const bool plot = same(p, chart_theme::kPlotBackground, 0) || same(p, chart_theme::kGrid, 0) ||
                        std::any_of(also.begin(), also.end(), [&](Rgba c) { return same(p, c, 2); });
      if (!plot) continue;
      count += same(p, chart_theme::kPlotBackground, 0) || same(p, chart_theme::kGrid, 0);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    if (count < 100) {
      in = false;
      continue;
    }
    // A flat line may cover nearly a whole row: a band resumes after a few rows at the same left edge.
    const bool resumes = !out.empty() && y - out.back().y1 <= 4 && std::abs(out.back().x0 - lo) <= 1;
    if (!in && !resumes) out.push_back({y, y, lo, hi + 1});
    Band& b = out.back();
    b.y1 = y;
    b.x0 = std::min(b.x0, lo);
    b.x1 = std::max(b.x1, hi + 1);
    in = true;
  }
  return out;
}

TEST(ReplayChartsScreenshot, TheEventsAreTicksUnderTheTimeSliderInTheirKindsColours) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Recorded rec;
  const workbench::ReplaySession replay(rec.map, telemetry::read_recording(rec.path));
  ASSERT_GE(replay.events().size(), 3u);
  const Image img = shot(rec.map, rec.dir, "replay " + rec.path + "\npanel live\n", "replay-markers.png");
  ASSERT_NE(img.pixels, nullptr);
  // Each event's colour: its kind's palette entry, in the order the kinds first appear.
  std::vector<std::string> kinds;
  std::vector<Rgba> colours;
  for (const workbench::ReplayEvent& e : replay.events()) {
    if (std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end()) continue;
    kinds.push_back(e.kind);
    colours.push_back(to_rgba(chart::palette(kinds.size() - 1)));
  }
  ASSERT_GE(kinds.size(), 2u) << "events of several kinds";
  // The strip is the first band of plot background in the panel, 8 rows high, above every chart.
  const std::vector<Band> bands = plot_bands(img, colours);
  ASSERT_FALSE(bands.empty()) << "no marker strip";
  const Band strip = bands.front();
  EXPECT_EQ(strip.y1 - strip.y0 + 1, 8);
  // Every column of the strip: the colour of the last event drawn over it (ticks are 2 px wide, later ones
  // drawn over earlier ones), else the background.
  const double span = replay.end_s() - replay.start_s();
  std::map<int, Rgba> want;
  for (const workbench::ReplayEvent& e : replay.events()) {
    const float frac = static_cast<float>(std::clamp((e.t_s - replay.start_s()) / span, 0.0, 1.0));
    const auto x = std::min(strip.x1 - 2, static_cast<int>(std::floor(static_cast<float>(strip.x0) + frac * static_cast<float>(strip.x1 - strip.x0))));
    const Rgba c = colours[static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), e.kind) - kinds.begin())];
    want[x] = want[x + 1] = c;
  }
  const int row = (strip.y0 + strip.y1) / 2;
  int ticks = 0;
  for (int x = strip.x0; x < strip.x1; ++x) {
    const auto it = want.find(x);
    const Rgba expected = it == want.end() ? chart_theme::kPlotBackground : it->second;
    EXPECT_TRUE(same(img.at(x, row), expected, 2)) << "column " << x - strip.x0 << " of the strip is " << describe(img.at(x, row))
                                                   << ", expected " << describe(expected);
    ticks += it != want.end();
  }
  EXPECT_GE(ticks, 4);
}

TEST(ReplayChartsScreenshot, ReplayViewZoomsTheScoreAndEverySignalChartTogether) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Recorded rec;
  const workbench::ReplaySession replay(rec.map, telemetry::read_recording(rec.path));
  const double span = replay.end_s() - replay.start_s();
  const std::string base = "replay " + rec.path + "\npanel live\nreplay-seek 7\nreplay-signals pose[main].x_mm,pose[main].y_mm\n";
  const Image full = shot(rec.map, rec.dir, base, "replay-full.png");
  const Image zoomed = shot(rec.map, rec.dir, base + "replay-view 2 8\n", "replay-zoomed.png");
  ASSERT_NE(full.pixels, nullptr);
  ASSERT_NE(zoomed.pixels, nullptr);
  // The cursor line (axis colour, nearly the plot's whole height) in each chart, as a fraction of its width.
  const auto cursor_fractions = [](const Image& img) {
    std::vector<double> out;
    for (const Band& b : plot_bands(img, {})) {
      if (b.y1 - b.y0 < 30) continue;  // the marker strip
      int best = -1, best_rows = 0;
      for (int x = b.x0 + 1; x < b.x1 - 1; ++x) {
        int rows = 0;
        for (int y = b.y0; y <= b.y1; ++y) rows += same(img.at(x, y), chart_theme::kAxis, 40);
        if (rows > best_rows) best = x, best_rows = rows;
      }
      if (best_rows > 0.8 * (b.y1 - b.y0)) out.push_back((best + 0.5 - b.x0) / (b.x1 - b.x0));
    }
    return out;
  };
  const chart::Ticks axis = chart::nice_ticks(0.0, span);
  const std::vector<double> before = cursor_fractions(full), after = cursor_fractions(zoomed);
  ASSERT_EQ(before.size(), 3u) << "the score and two signals, each with the cursor";
  ASSERT_EQ(after.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(before[k], (7.0 - axis.lo) / (axis.hi - axis.lo), 0.01) << "chart " << k;
    EXPECT_NEAR(after[k], (7.0 - 2.0) / (8.0 - 2.0), 0.01) << "chart " << k;
  }
}

}  // namespace
}  // namespace eurosim::render
