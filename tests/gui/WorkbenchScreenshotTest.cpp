// The workbench under a (virtual) display, driven by scripts: pixels of the match at the simulated state,
// the path between robot and target, the NavMesh overlay, the plan stepper's candidate rows, an edit; and one
// test per panel.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "tests/gui/ScreenshotUtil.h"
#include "tests/net/ChildProcess.h"
#include "core/common/ChartModel.h"
#include "core/learn/PolicyFile.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/DrawOverlays.h"
#include "workbench/MatchSession.h"

namespace eurosim::render {
namespace {

constexpr int kW = 1280;
constexpr int kH = 800;
constexpr Rgba kQBar{86, 156, 214};      // WorkbenchWindow's Q bars
constexpr Rgba kChosenBar{235, 160, 40};

bool same(Rgba a, Rgba b, int tolerance = kTolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

/// One screenshot of the workbench after `script`.
struct Shot {
  Map map = load_reference_map();
  TempDir dir;
  std::string error;
  int exit_code = -1;
  Image image;

  int width_px = kW;
  int height_px = kH;

  explicit Shot(const std::string& script, const std::string& name = "shot.png", int width = kW, int height = kH)
      : width_px(width), height_px(height) {
    GuiOptions o;
    o.map = map;
    o.map_path = EUROSIM_MAPS_DIR "/eurobot2015.json";
    o.policy_path = EUROSIM_DEFAULT_POLICY;
    o.theme_path = EUROSIM_THEME;
    o.script = script;
    o.screenshot_path = dir.file(name);
    o.width_px = width_px;
    o.height_px = height_px;
    o.frames = 2;
    exit_code = run_gui(o, error);
    if (exit_code == 0) image = Image::load(o.screenshot_path);
    if (const char* keep = std::getenv("EUROSIM_SCREENSHOT_DIR"); keep != nullptr && *keep != '\0' && exit_code == 0) {
      std::error_code ec;
      fs::copy_file(o.screenshot_path, fs::path(keep) / name, fs::copy_options::overwrite_existing, ec);
    }
  }
  ViewTransform view() const { return board_view_for(map, width_px, height_px); }
};

#define ASSERT_SHOT(shot)                                                          \
  do {                                                                             \
    ASSERT_EQ((shot).exit_code, 0) << (shot).error;                                \
    ASSERT_NE((shot).image.pixels, nullptr) << "the PNG cannot be decoded";        \
  } while (false)

/// The match the workbench plays (same map, policy and default configuration), at its start.
std::unique_ptr<workbench::MatchSession> window_match() {
  static const Map map = load_reference_map();
  static const learn::Policy policy = *learn::load_policy_file(EUROSIM_DEFAULT_POLICY).policy;
  match::MatchConfig c;
  c.policy = {&policy.q, policy.features};
  return std::make_unique<workbench::MatchSession>(map, c);
}

/// That match shown at `t`.
match::TickRecord simulated(double t) {
  const std::unique_ptr<workbench::MatchSession> s = window_match();
  s->seek(t);
  return s->tick();
}

/// Any pixel within `radius` px of the field point has colour `c`.
bool colour_near(const Image& img, const ViewTransform& view, Vec2 p, Rgba c, int radius) {
  const Vec2 s = view.to_screen(p);
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = static_cast<int>(s.x) + dx;
      const int y = static_cast<int>(s.y) + dy;
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && same(img.at(x, y), c)) return true;
    }
  }
  return false;
}

TEST(WorkbenchScreenshot, TheRobotIsDrawnWhereTheSimulationHasItAfterTSeconds) {
  REQUIRE_DISPLAY_OR_SKIP();
  for (double t : {7.5, 31.0}) {
    const Shot shot("play " + std::to_string(t) + "\n");
    ASSERT_SHOT(shot);
    const match::TickRecord r = simulated(t);
    const Pose pose = r.ours.pose;
    // Half a radius to the side of the heading: inside the footprint, off the heading line and the grippers.
    const double side = pose.theta_rad + 1.5707963267948966;
    const Vec2 p{pose.position_mm.x + 0.5 * r.ours.radius_mm * std::cos(side),
                 pose.position_mm.y + 0.5 * r.ours.radius_mm * std::sin(side)};
    EXPECT_TRUE(pixel_is(shot.image, shot.view(), p, themed(DrawRole::Robot, Team::Yellow))) << "t = " << t;
    // And not at its start any more.
    const Vec2 start = shot.map.robots[0].start.position_mm;
    if (distance(start, pose.position_mm) > 2.0 * r.ours.radius_mm) {
      EXPECT_FALSE(pixel_is(shot.image, shot.view(), start, themed(DrawRole::Robot, Team::Yellow))) << "t = " << t;
    }
  }
}

TEST(WorkbenchScreenshot, ThePathIsDrawnBetweenTheRobotAndItsTarget) {
  REQUIRE_DISPLAY_OR_SKIP();
  // A tick where the robot drives a long first segment.
  double t = 0.0;
  match::TickRecord r;
  for (double cand = 1.0; cand < 80.0; cand += 0.5) {
    r = simulated(cand);
    if (!r.ours.path.empty() && distance(r.ours.pose.position_mm, r.ours.path.front()) > 3.0 * r.ours.radius_mm) {
      t = cand;
      break;
    }
  }
  ASSERT_GT(t, 0.0) << "no long drive found";
  const Shot shot("play " + std::to_string(t) + "\nlayer sensors off\nlayer route off\n");
  ASSERT_SHOT(shot);
  const Vec2 a = r.ours.pose.position_mm;
  const Vec2 b = r.ours.path.front();
  const double len = distance(a, b);
  int on_path = 0;
  int samples = 0;
  // Sample the segment outside the robot's footprint and short of the waypoint.
  for (double d = r.ours.radius_mm + 30.0; d < len - 30.0; d += 25.0) {
    const Vec2 p{a.x + (b.x - a.x) * d / len, a.y + (b.y - a.y) * d / len};
    ++samples;
    on_path += colour_near(shot.image, shot.view(), p, themed(DrawRole::Path), 1);
  }
  ASSERT_GT(samples, 3);
  EXPECT_EQ(on_path, samples) << "path pixels on " << on_path << " of " << samples << " samples at t = " << t;
  // Turning the layer off removes it.
  const Shot off("play " + std::to_string(t) + "\nlayer sensors off\nlayer route off\nlayer path off\n");
  ASSERT_SHOT(off);
  int still = 0;
  for (double d = r.ours.radius_mm + 30.0; d < len - 30.0; d += 25.0) {
    still += colour_near(off.image, off.view(), {a.x + (b.x - a.x) * d / len, a.y + (b.y - a.y) * d / len}, themed(DrawRole::Path), 1);
  }
  EXPECT_EQ(still, 0);
}

/// Pixels of colour `c` in the square of `half` px around the field point.
int count_near(const Image& img, const ViewTransform& view, Vec2 p, Rgba c, int half, int tolerance = kTolerance) {
  const Vec2 s = view.to_screen(p);
  int n = 0;
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      const int x = static_cast<int>(s.x) + dx;
      const int y = static_cast<int>(s.y) + dy;
      n += x >= 0 && y >= 0 && x < img.width && y < img.height && same(img.at(x, y), c, tolerance);
    }
  }
  return n;
}

TEST(WorkbenchScreenshot, AStackOnTheTableShowsItsHeight) {
  REQUIRE_DISPLAY_OR_SKIP();
  // The first tick of the window's match with a stack of two or more on the table, away from both robots.
  const std::unique_ptr<workbench::MatchSession> played = window_match();
  workbench::MatchSession& s = *played;
  double t = -1.0;
  Vec2 base;
  int height = 0;
  for (double cand = 2.0; cand <= 90.0 && t < 0.0; cand += 1.0) {
    s.seek(cand);
    std::map<int, std::pair<Vec2, int>> stacks;
    for (const ElementState& e : s.board().elements) {
      if (!e.on_table() || e.stack < 0) continue;
      auto& st = stacks[e.stack];
      if (e.level == 0) st.first = e.position_mm;
      st.second = std::max(st.second, e.level + 1);
    }
    for (const auto& [id, st] : stacks) {
      if (st.second < 2 || distance(st.first, s.tick().ours.pose.position_mm) < 400.0 ||
          distance(st.first, s.tick().opponent.pose.position_mm) < 400.0) {
        continue;
      }
      t = cand;
      base = st.first;
      height = st.second;
      break;
    }
  }
  ASSERT_GT(t, 0.0) << "the match builds no stack";
  const Shot shot("play " + std::to_string(t) + "\nlayer sensors off\nlayer route off\nlayer path off\nlayer trails off\n");
  ASSERT_SHOT(shot);
  // The height's digit in the label colour on the stack (a single stand is plain team colour there).
  EXPECT_GE(count_near(shot.image, shot.view(), base, themed(DrawRole::Label), 5, 60), 4) << "height " << height << " at t = " << t;
  // The first ring around the stand, in the team's border colour, all around.
  int on_ring = 0;
  for (int k = 0; k < 12; ++k) {
    const double a = k * 3.14159265358979323846 / 6.0;
    const double r = 30.0 + kStackRingStepMm;
    on_ring += colour_near(shot.image, shot.view(), {base.x + r * std::cos(a), base.y + r * std::sin(a)},
                           themed(DrawRole::Border, Team::Yellow), 1);
  }
  EXPECT_GE(on_ring, 9) << "ring pixels in " << on_ring << " of 12 directions";
}

TEST(WorkbenchScreenshot, TheRouteShowsItsLegNumbersAtTheTargets) {
  REQUIRE_DISPLAY_OR_SKIP();
  // A tick with a plan of three or more actions left whose second target is away from the robots.
  const std::unique_ptr<workbench::MatchSession> played = window_match();
  workbench::MatchSession& s = *played;
  double t = -1.0;
  std::vector<workbench::RouteLeg> legs;
  for (double cand = 1.0; cand <= 60.0 && t < 0.0; cand += 0.5) {
    s.seek(cand);
    const match::RobotSnapshot& r = s.tick().ours;
    if (r.decision < 0) continue;
    legs = s.route_legs(r.decision, r.plan_step, r.pose.position_mm);
    if (legs.size() >= 3 && distance(legs[1].points[1], r.pose.position_mm) > 400.0 &&
        distance(legs[1].points[1], s.tick().opponent.pose.position_mm) > 400.0 &&
        distance(legs[1].points[1], legs[2].points[1]) > 200.0 && distance(legs[1].points[1], legs[0].points[1]) > 200.0) {
      t = cand;
    }
  }
  ASSERT_GT(t, 0.0) << "no plan with three legs found";
  const Shot shot("play " + std::to_string(t) + "\nlayer sensors off\nlayer path off\nlayer trails off\n");
  ASSERT_SHOT(shot);
  const Shot off("play " + std::to_string(t) + "\nlayer sensors off\nlayer path off\nlayer trails off\nlayer route off\n");
  ASSERT_SHOT(off);
  // Leg 2's badge: a patch of the route's colour around its target (a 2 px line alone covers far less) with
  // the digit in the label colour on it; none of it without the route layer.
  const Vec2 p = legs[1].points[1];
  EXPECT_GE(count_near(shot.image, shot.view(), p, themed(DrawRole::Route), 5), 40) << "t = " << t;
  EXPECT_GE(count_near(shot.image, shot.view(), p, themed(DrawRole::Label), 5, 60), 4) << "t = " << t;
  EXPECT_EQ(count_near(off.image, off.view(), p, themed(DrawRole::Route), 5), 0);
}

TEST(WorkbenchScreenshot, TheNavMeshOverlayChangesThePixels) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Shot off("play 2\nlayer navmesh off\n");
  const Shot on("play 2\nlayer navmesh on\n");
  ASSERT_SHOT(off);
  ASSERT_SHOT(on);
  const Viewport board = layout_for(kW, kH).board;
  int differ = 0;
  int overlay = 0;
  int overlay_off = 0;
  for (int y = static_cast<int>(board.y_px); y < static_cast<int>(board.y_px + board.height_px); ++y) {
    for (int x = 0; x < static_cast<int>(board.width_px); ++x) {
      differ += !same(on.image.at(x, y), off.image.at(x, y), 0);
      overlay += same(on.image.at(x, y), themed(DrawRole::NavRect), 24);
      overlay_off += same(off.image.at(x, y), themed(DrawRole::NavRect), 24);
    }
  }
  EXPECT_GT(differ, 5000);
  EXPECT_GT(overlay, 2000);
  EXPECT_LT(overlay_off, overlay / 20);
}

TEST(WorkbenchScreenshot, ThePlanStepperShowsOneRowPerCandidate) {
  REQUIRE_DISPLAY_OR_SKIP();
  // The candidates of the first decision, from the same match the window plays.
  static const Map map = load_reference_map();
  static const learn::Policy policy = *learn::load_policy_file(EUROSIM_DEFAULT_POLICY).policy;
  match::MatchConfig c;
  c.policy = {&policy.q, policy.features};
  workbench::MatchSession s(map, c);
  ASSERT_TRUE(s.step_to_next_decision());
  const std::size_t candidates = s.decisions()[0].explanation->candidates.size();
  ASSERT_GT(candidates, 5u);
  const Shot shot("next-decision\npanel plan\n", "plan-stepper.png");
  ASSERT_SHOT(shot);
  // Count the rows of the side panel holding a Q bar (runs of pixel rows with the bar colours).
  const Viewport panel = layout_for(kW, kH).side_panel;
  int rows = 0;
  bool in_row = false;
  int chosen_rows = 0;
  bool in_chosen = false;
  for (int y = static_cast<int>(panel.y_px); y < kH; ++y) {
    bool bar = false;
    bool chosen = false;
    for (int x = static_cast<int>(panel.x_px); x < kW; ++x) {
      const Rgba p = shot.image.at(x, y);
      bar = bar || same(p, kQBar, 2) || same(p, kChosenBar, 2);
      chosen = chosen || same(p, kChosenBar, 2);
    }
    rows += bar && !in_row;
    chosen_rows += chosen && !in_chosen;
    in_row = bar;
    in_chosen = chosen;
  }
  EXPECT_EQ(rows, static_cast<int>(candidates));
  EXPECT_EQ(chosen_rows, 1);  // the chosen candidate's bar is highlighted
}

TEST(WorkbenchScreenshot, MovingTheOpponentInTheEditorMovesItOnTheBoard) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Shot shot("panel editor\nedit opponent 1500 1000 3.14159\n", "editor.png");
  ASSERT_SHOT(shot);
  const Rgba opponent = themed(DrawRole::Opponent, Team::Green);
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), {1500, 1060}, opponent));
  EXPECT_FALSE(pixel_is(shot.image, shot.view(), {2750, 1060}, opponent)) << "still at its start";
}

TEST(WorkbenchScreenshot, AReplayedMatchRecordDrawsTheRobotWhereTheRecordHasIt) {
  REQUIRE_DISPLAY_OR_SKIP();
  static const Map map = load_reference_map();
  static const learn::Policy policy = *learn::load_policy_file(EUROSIM_DEFAULT_POLICY).policy;
  match::MatchConfig c;
  c.policy = {&policy.q, policy.features};
  match::NavMeshNavigatorFactory navigators;
  match::Match m(map, c, std::ref(navigators));
  m.run();
  TempDir dir;
  const std::string rec = dir.file("match.jsonl");
  ASSERT_TRUE(write_file_atomically(rec, match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"})).ok);
  const match::TickRecord& at = m.record()[400];  // t = 24 s
  const Shot shot("replay " + rec + "\npanel live\nreplay-seek " + std::to_string(at.t) + "\n", "replay.png");
  ASSERT_SHOT(shot);
  const Pose pose = at.ours.pose;
  const double side = pose.theta_rad + 1.5707963267948966;
  const Vec2 p{pose.position_mm.x + 0.5 * at.ours.radius_mm * std::cos(side), pose.position_mm.y + 0.5 * at.ours.radius_mm * std::sin(side)};
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), p, themed(DrawRole::Robot, Team::Yellow)));
}

TEST(WorkbenchScreenshot, AReplayShowsTheBoardAsTheRecordLeftItAtTheChosenEvent) {
  REQUIRE_DISPLAY_OR_SKIP();
  static const Map map = load_reference_map();
  static const learn::Policy policy = *learn::load_policy_file(EUROSIM_DEFAULT_POLICY).policy;
  match::MatchConfig c;
  c.policy = {&policy.q, policy.features};
  c.duration_s = 20.0;
  match::NavMeshNavigatorFactory navigators;
  match::Match m(map, c, std::ref(navigators));
  m.run();
  TempDir dir;
  const std::string rec = dir.file("match.jsonl");
  ASSERT_TRUE(write_file_atomically(rec, match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"})).ok);
  // The first carpet the robot lays, and the event index the replay's list gives it.
  std::size_t index = 0;
  while (index < m.events().size() && m.events()[index].kind != "carpet") ++index;
  ASSERT_LT(index, m.events().size()) << "the match lays a carpet";
  const std::string walkway = m.events()[index].detail;
  const auto zone = std::find_if(map.zones.begin(), map.zones.end(), [&](const Zone& z) { return z.name == walkway; });
  ASSERT_NE(zone, map.zones.end()) << walkway;
  ASSERT_FALSE(zone->shapes.empty());
  const Rect box = bounds(zone->shapes.front());
  const Vec2 on_walkway{(box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2};
  const Shot before("replay " + rec + "\npanel live\nreplay-event " + std::to_string(index - 1) + "\n", "replay-before.png");
  const Shot after("replay " + rec + "\npanel live\nreplay-event " + std::to_string(index) + "\n", "replay-after.png");
  ASSERT_SHOT(before);
  ASSERT_SHOT(after);
  EXPECT_FALSE(pixel_is(before.image, before.view(), on_walkway, themed(DrawRole::Carpet))) << walkway;
  EXPECT_TRUE(pixel_is(after.image, after.view(), on_walkway, themed(DrawRole::Carpet))) << walkway;
  // The event list highlights the chosen event: the side panel differs between the two pictures.
  int differing = 0;
  for (int y = 0; y < after.image.height; ++y) {
    for (int x = after.image.width * 3 / 4; x < after.image.width; ++x) {
      const Rgba a = before.image.at(x, y), b = after.image.at(x, y);
      differing += a.r != b.r || a.g != b.g || a.b != b.b;
    }
  }
  EXPECT_GT(differing, 100);
}

/// Pixels of the side panel (the window's right third) within 3 of `want` in each channel.
int side_panel_pixels_of(const Image& image, const chart::Colour& want) {
  int found = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = image.width * 2 / 3; x < image.width; ++x) {
      const Rgba p = image.at(x, y);
      found += std::abs(p.r - want.r) <= 3 && std::abs(p.g - want.g) <= 3 && std::abs(p.b - want.b) <= 3;
    }
  }
  return found;
}

TEST(WorkbenchScreenshot, AReplayPlotsThreeSignalsOnOneTimeAxisAndExportsThem) {
  REQUIRE_DISPLAY_OR_SKIP();
  static const Map map = load_reference_map();
  match::MatchConfig c;
  c.duration_s = 15.0;
  match::NavMeshNavigatorFactory navigators;
  match::Match m(map, c, std::ref(navigators));
  m.run();
  TempDir dir;
  const std::string rec = dir.file("match.jsonl");
  ASSERT_TRUE(write_file_atomically(rec, match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"})).ok);
  const std::string csv = dir.file("signals.csv");
  const std::string names = "pose[main].x_mm,pose[main].y_mm,sensors[main].front_mm";
  const Shot shot("replay " + rec + "\npanel live\nreplay-seek 7\nreplay-signals " + names + "\nreplay-csv " + csv + "\n",
                  "signals.png", 1280, 1300);
  ASSERT_SHOT(shot);
  // Each plotted signal draws its line in its palette colour, in the side panel.
  for (int k = 0; k < 3; ++k) EXPECT_GT(side_panel_pixels_of(shot.image, chart::palette(k)), 20) << "signal " << k;
  // The export is what `eurosim replay --csv` prints for the same names.
  std::string text, error;
  ASSERT_TRUE(read_whole_file(csv, text, error)) << error;
  ASSERT_EQ(text.rfind("t_s," + names + "\n", 0), 0u) << text.substr(0, 200);
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 200);
}

TEST(WorkbenchScreenshot, TheLiveTabPlotsThreeSignalsDuringAnAutonomousEmulatorRun) {
  REQUIRE_DISPLAY_OR_SKIP();
  // `eurosim robot --autonomous` on loopback, watched by `eurosim gui` (the app wires the network in).
  test::Child robot({"robot", "--bind-telemetry", "tcp://127.0.0.1:*", "--bind-commands", "tcp://127.0.0.1:*", "--rate", "50",
                     "--autonomous"});
  const std::string endpoint = test::endpoint_in(robot.line());
  ASSERT_FALSE(endpoint.empty());
  TempDir dir;
  const std::string csv = dir.file("live.csv"), png = dir.file("live-signals.png"), script = dir.file("live.script");
  const std::string names = "pose[main].x_mm,controller[main].queue_length,pose[main].latency_ms";
  ASSERT_TRUE(write_file_atomically(script, "panel live\nconnect " + endpoint + "\nlive-wait 400\nlive-signals " + names +
                                                "\nlive-csv " + csv + "\n")
                  .ok);
  test::Child gui({"gui", "--map", EUROSIM_MAPS_DIR "/eurobot2015.json", "--policy", "none", "--script", script, "--screenshot",
                   png, "--size", "1280x1300"});
  ASSERT_EQ(gui.wait(), 0);
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
  const Image image = Image::load(png);
  ASSERT_NE(image.pixels, nullptr);
  // Each plotted signal draws its line in its palette colour, in the side panel.
  for (int k = 0; k < 3; ++k) EXPECT_GT(side_panel_pixels_of(image, chart::palette(k)), 20) << "signal " << k;
  // The export holds the run's values: the header, and pose and controller rows of the autonomous match.
  std::string text, error;
  ASSERT_TRUE(read_whole_file(csv, text, error)) << error;
  ASSERT_EQ(text.rfind("t_s," + names + "\n", 0), 0u) << text.substr(0, 200);
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 50);
}

TEST(WorkbenchScreenshot, ABadScriptLineIsAnErrorWithItsLine) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Shot shot("play 3\nfly away\n");
  EXPECT_EQ(shot.exit_code, 2);
  EXPECT_EQ(shot.error, "script:2: unknown command \"fly\"");
}

}  // namespace
}  // namespace eurosim::render

namespace eurosim::render {

TEST(WorkbenchScreenshot, AGreenMatchIsDrawnAsTheMirrorImageOfTheYellowOne) {
  REQUIRE_DISPLAY_OR_SKIP();
  const double t = 20.0;  // two carpets laid, the first stand being fetched
  const Shot shot("team green\nplay " + std::to_string(t) + "\n", "green.png");
  ASSERT_SHOT(shot);
  const match::TickRecord r = simulated(t);  // the yellow match: the green one is its mirror image
  const Mirror mirror{shot.map.field.width_mm};
  const Pose yellow = r.ours.pose;
  const Pose green = mirror.pose(yellow);
  const auto inside = [&](const Pose& p) {  // half a radius to the side of the heading
    const double side = p.theta_rad + 1.5707963267948966;
    return Vec2{p.position_mm.x + 0.5 * r.ours.radius_mm * std::cos(side), p.position_mm.y + 0.5 * r.ours.radius_mm * std::sin(side)};
  };
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), inside(green), themed(DrawRole::Robot, Team::Green)));
  EXPECT_FALSE(pixel_is(shot.image, shot.view(), inside(yellow), themed(DrawRole::Robot, Team::Yellow)));
  // The opponent is yellow now and waits at the yellow start.
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), {250, 1060}, themed(DrawRole::Opponent, Team::Yellow)));
  // The green carpets lie on the green walkways (x 1500..1600 and 1933..2033), none on the yellow ones.
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), {1983, 440}, themed(DrawRole::Carpet)));
  EXPECT_FALSE(pixel_is(shot.image, shot.view(), {1017, 440}, themed(DrawRole::Carpet)));
}

TEST(WorkbenchScreenshot, TheEditorsMirrorCommandPutsTheImageForTheOtherTeam) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Shot shot("panel editor\nedit move stand.yellow.6 1200 1300\nedit mirror stand.yellow.6\n", "mirror.png");
  ASSERT_SHOT(shot);
  const Rgba green_stand = themed(DrawRole::Stand, Team::Green);
  EXPECT_TRUE(pixel_is(shot.image, shot.view(), {1800, 1300}, green_stand)) << "the image is at x = 3000 - 1200";
  EXPECT_FALSE(pixel_is(shot.image, shot.view(), {1700, 1400}, green_stand)) << "stand.green.6 moved, not copied";
}

}  // namespace eurosim::render

// ---- One test per panel: each opens its panel by script and finds something only that panel draws. ----------------

namespace eurosim::render {
namespace {

/// A colour of the window's ImGui style (ImGui's dark style, see render/Gui.cpp).
Rgba style_colour(ImGuiCol c) {
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  const ImVec4 v = style.Colors[c];
  const auto channel = [](float f) { return static_cast<std::uint8_t>(std::lround(f * 255.0f)); };
  return {channel(v.x), channel(v.y), channel(v.z), 255};
}

/// The side panel's area in the screenshots, and its content width (inside ImGui's 8 px window padding).
Viewport panel_area() { return layout_for(kW, kH).side_panel; }
double panel_content_width() { return panel_area().width_px - 16.0; }

/// Pixels of `area` with colour `c`.
int count_in(const Image& img, const Viewport& area, Rgba c, int tolerance = kTolerance) {
  int n = 0;
  for (int y = static_cast<int>(area.y_px); y < static_cast<int>(area.y_px + area.height_px); ++y) {
    for (int x = static_cast<int>(area.x_px); x < static_cast<int>(area.x_px + area.width_px); ++x) {
      n += same(img.at(x, y), c, tolerance);
    }
  }
  return n;
}

/// Rows of `area` by the longest horizontal run of colour `c` on each.
std::vector<int> runs_in(const Image& img, const Viewport& area, Rgba c, int tolerance = kTolerance) {
  std::vector<int> longest;
  for (int y = static_cast<int>(area.y_px); y < static_cast<int>(area.y_px + area.height_px); ++y) {
    int run = 0;
    int best = 0;
    for (int x = static_cast<int>(area.x_px); x < static_cast<int>(area.x_px + area.width_px); ++x) {
      run = same(img.at(x, y), c, tolerance) ? run + 1 : 0;
      best = std::max(best, run);
    }
    longest.push_back(best);
  }
  return longest;
}

/// Bands of consecutive rows whose run of `c` spans at least `min_run` px.
int bands_in(const Image& img, const Viewport& area, Rgba c, double min_run, int tolerance = kTolerance) {
  int bands = 0;
  bool in_band = false;
  for (int run : runs_in(img, area, c, tolerance)) {
    const bool wide = run >= min_run;
    bands += wide && !in_band;
    in_band = wide;
  }
  return bands;
}

int longest_in(const Image& img, const Viewport& area, Rgba c) {
  const std::vector<int> runs = runs_in(img, area, c);
  return runs.empty() ? 0 : *std::max_element(runs.begin(), runs.end());
}

TEST(PanelScreenshot, MatchTheTimeBarIsAsLongAsThePartOfTheMatchPlayed) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba bar = style_colour(ImGuiCol_PlotHistogram);
  for (double share : {0.25, 0.5}) {
    const Shot shot("play " + std::to_string(90.0 * share) + "\npanel match\n", "panel-match.png");
    ASSERT_SHOT(shot);
    EXPECT_NEAR(longest_in(shot.image, panel_area(), bar) / panel_content_width(), share, 0.02) << "at " << share;
  }
}

TEST(PanelScreenshot, PlanTheStepBeingExecutedIsHighlighted) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Shot shot("next-decision\npanel plan\n", "panel-plan.png");
  ASSERT_SHOT(shot);
  // One full-width row in the path's colour: the plan's first step, which the robot executes.
  EXPECT_EQ(bands_in(shot.image, panel_area(), themed(DrawRole::Path), 0.9 * panel_content_width()), 1);
  const Shot match("next-decision\npanel match\n");
  ASSERT_SHOT(match);
  EXPECT_EQ(bands_in(match.image, panel_area(), themed(DrawRole::Path), 0.9 * panel_content_width()), 0);
}

TEST(PanelScreenshot, EditorTheMapCheckTurnsFromValidToProblems) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba ok{120, 220, 120};  // WorkbenchWindow's kOkText and kErrorText
  const Rgba error{255, 110, 100};
  const Shot valid("panel editor\n", "panel-editor.png");
  ASSERT_SHOT(valid);
  EXPECT_GT(count_in(valid.image, panel_area(), ok), 50);
  EXPECT_EQ(count_in(valid.image, panel_area(), error), 0);
  const Shot broken("panel editor\nedit move stand.yellow.6 10 10\n");  // a stand half off the table
  ASSERT_SHOT(broken);
  EXPECT_EQ(count_in(broken.image, panel_area(), ok), 0);
  EXPECT_GT(count_in(broken.image, panel_area(), error), 50);
}

TEST(PanelScreenshot, TrainingAFinishedJobFillsItsProgressBar) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba bar = style_colour(ImGuiCol_PlotHistogram);
  const Shot idle("panel training\n");
  ASSERT_SHOT(idle);
  EXPECT_EQ(count_in(idle.image, panel_area(), bar), 0) << "no job, no progress bar";
  const std::string grid = EUROSIM_MAPS_DIR "/thesis/medium_1.json";
  const Shot done("train " + grid + " episodes=200 runs=1 seed=1\nwait-training\npanel training\n", "panel-training.png");
  ASSERT_SHOT(done);
  EXPECT_GE(longest_in(done.image, panel_area(), bar), 0.98 * panel_content_width());
}

TEST(PanelScreenshot, LiveAReplayShowsItsSpeedAndTimeSliders) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba grab = style_colour(ImGuiCol_SliderGrab);
  const Shot none("panel live\n");
  ASSERT_SHOT(none);
  // A short match record to replay: the engine's record of the first seconds.
  static const Map map = load_reference_map();
  match::MatchConfig c;
  c.duration_s = 5.0;
  match::NavMeshNavigatorFactory navigators;
  match::Match m(map, c, std::ref(navigators));
  m.run();
  TempDir dir;
  const std::string rec = dir.file("short.jsonl");
  ASSERT_TRUE(write_file_atomically(rec, match::record_to_jsonl(m, {"eurobot2015", 1, "static", "test"})).ok);
  const Shot replay("replay " + rec + "\npanel live\n", "panel-live.png");
  ASSERT_SHOT(replay);
  // Each slider's grab is about 10 x 15 px; without a replay the tab has no slider.
  EXPECT_LT(count_in(none.image, panel_area(), grab), 30);
  EXPECT_GT(count_in(replay.image, panel_area(), grab), 2 * 100);
}

TEST(PanelScreenshot, MapTheElementTableHasItsHeaderRow) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba header = style_colour(ImGuiCol_TableHeaderBg);
  const Shot map("panel map\n", "panel-map.png");
  const Shot editor("panel editor\n");  // a panel without tables
  ASSERT_SHOT(map);
  ASSERT_SHOT(editor);
  EXPECT_GE(bands_in(map.image, panel_area(), header, 0.95 * panel_content_width(), 2), 1);
  EXPECT_EQ(bands_in(editor.image, panel_area(), header, 0.95 * panel_content_width(), 2), 0);
}

TEST(PanelScreenshot, HelpTheHelpWindowCoversTheBoard) {
  REQUIRE_DISPLAY_OR_SKIP();
  const Rgba window = style_colour(ImGuiCol_WindowBg);  // opaque in the workbench
  const Viewport body{60.0, 200.0, 440.0, 300.0};       // inside the help window at (40, 60), 520 x 460
  const Shot off("play 1\n");
  const Shot on("play 1\nhelp on\n", "panel-help.png");
  ASSERT_SHOT(off);
  ASSERT_SHOT(on);
  const double area = body.width_px * body.height_px;
  EXPECT_GT(count_in(on.image, body, window) / area, 0.8);
  EXPECT_LT(count_in(off.image, body, window) / area, 0.05);
}

}  // namespace
}  // namespace eurosim::render
