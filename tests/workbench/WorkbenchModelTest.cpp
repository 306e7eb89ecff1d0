// The workbench's model driven by script commands, without a window: the match follows the edited map,
// selections and previews, layers and panels, and errors that name the line and what was wrong.
#include <gtest/gtest.h>

#include "tests/core/TestUtil.h"
#include "core/learn/SarsaTrainer.h"
#include "workbench/Settings.h"
#include "workbench/WorkbenchModel.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

std::string map_path() { return test::maps_dir() + "/eurobot2015.json"; }
std::string policy_path() { return std::string(EUROSIM_TEST_DATA_DIR) + "/../../assets/policies/default.json"; }

WorkbenchModel open_field(bool with_policy = true) {
  return WorkbenchModel(test::load_valid(map_path()), map_path(), with_policy ? policy_path() : std::string());
}

}  // namespace

TEST(WorkbenchModel, OpensTheMatchWithThePolicy) {
  WorkbenchModel w = open_field();
  ASSERT_TRUE(w.messages().empty()) << w.messages().front().text;
  ASSERT_NE(w.policy(), nullptr);
  ASSERT_NE(w.session(), nullptr);
  EXPECT_EQ(w.session()->cursor(), 0u);
  EXPECT_EQ(w.run_script("play 20\n", "s"), "");
  EXPECT_NEAR(w.session()->time(), 19.98, 1e-9);
  EXPECT_GT(w.session()->decisions_shown(), 0u);
}

TEST(WorkbenchModel, ScriptErrorsNameTheLineAndTheProblem) {
  WorkbenchModel w = open_field(false);
  EXPECT_EQ(w.run_script("# a comment\n\nplay 1\njump 3\nplay 2\n", "test.script"),
            "test.script:4: unknown command \"jump\"");
  EXPECT_NEAR(w.session()->time(), 0.96, 1e-9);  // line 5 never ran
  EXPECT_EQ(w.command("play soon"), "time in seconds: expected a number, got \"soon\"");
  EXPECT_EQ(w.command("layer lasers on"), "layer: expected sensors, path, route, trails or navmesh, got \"lasers\"");
  EXPECT_EQ(w.command("layer navmesh maybe"), "state: expected on or off, got \"maybe\"");
  EXPECT_EQ(w.command("speed 500"), "speed: expected 0.1 to 100 or max, got \"500\"");
  EXPECT_EQ(w.command("opponent ghost"), "opponent: expected static, patrol, random or rival, got \"ghost\"");
  EXPECT_EQ(w.command("step 2 3"), "unexpected \"3\" after the command");
  EXPECT_EQ(w.command("edit move stand.nowhere 100 100").find("stand.nowhere") != std::string::npos, true);
  EXPECT_EQ(w.command("select-candidate 0"),
            "select-candidate: the shown decision has no candidates (no policy, or no decision yet)");
  EXPECT_EQ(w.command("undo"), "nothing to undo");
  const std::string missing = w.command("policy /nonexistent/p.json");
  EXPECT_NE(missing.find("/nonexistent/p.json"), std::string::npos) << missing;
  EXPECT_TRUE(w.messages().back().error);
}

TEST(WorkbenchModel, LayersPanelsAndPlaybackCommands) {
  WorkbenchModel w = open_field();
  EXPECT_EQ(w.command("layer navmesh on"), "");
  EXPECT_TRUE(w.layers.navmesh);
  EXPECT_EQ(w.command("layer sensors off"), "");
  EXPECT_FALSE(w.layers.sensors);
  EXPECT_EQ(w.command("panel plan"), "");
  EXPECT_EQ(w.panel, Panel::Plan);
  EXPECT_EQ(w.command("step 10"), "");
  EXPECT_EQ(w.session()->cursor(), 10u);
  EXPECT_EQ(w.command("back 4"), "");
  EXPECT_EQ(w.session()->cursor(), 6u);
  EXPECT_EQ(w.command("speed max"), "");
  EXPECT_EQ(w.session()->speed(), 0.0);
  EXPECT_EQ(w.command("end"), "");
  EXPECT_TRUE(w.session()->at_end());
  EXPECT_EQ(w.command("seed 7"), "");
  EXPECT_EQ(w.session()->config().seed, 7u);
  EXPECT_EQ(w.session()->cursor(), 0u);
  EXPECT_EQ(w.command("opponent rival"), "");
  EXPECT_EQ(w.session()->config().opponent, match::OpponentKind::Rival);
  EXPECT_EQ(w.session()->config().seed, 7u);  // kept
}

TEST(WorkbenchModel, SelectingACandidatePreviewsItsPath) {
  WorkbenchModel w = open_field();
  ASSERT_EQ(w.run_script("next-decision\nselect-decision 0\n", "s"), "");
  EXPECT_EQ(w.shown_decision(), 0);
  EXPECT_TRUE(w.preview().empty());
  ASSERT_EQ(w.command("select-candidate 2"), "");
  const std::vector<Vec2> p = w.preview();
  ASSERT_GE(p.size(), 2u);
  EXPECT_EQ(p.front(), w.session()->decisions()[0].pose.position_mm);
  EXPECT_EQ(w.command("select-candidate 999").rfind("select-candidate: expected none or 0..", 0), 0u);
  EXPECT_EQ(w.command("select-candidate none"), "");
  EXPECT_TRUE(w.preview().empty());
}

TEST(WorkbenchModel, TheMatchFollowsTheEditedMapAndKeepsTheLastValidOne) {
  WorkbenchModel w = open_field();
  ASSERT_EQ(w.command("play 5"), "");
  const Vec2 before = w.session()->map().element(w.session()->map().find_element("stand.yellow.6")).position_mm;
  ASSERT_EQ(w.command("edit move stand.yellow.6 1300 1200"), "");
  // The match restarted on the edited map.
  EXPECT_EQ(w.session()->cursor(), 0u);
  const Vec2 after = w.session()->map().element(w.session()->map().find_element("stand.yellow.6")).position_mm;
  EXPECT_FALSE(before == after);
  EXPECT_EQ(after, (Vec2{1300, 1200}));
  EXPECT_FALSE(w.match_is_stale());
  // An edit that makes the map invalid (a stand on the stairs) keeps the match on the last valid map.
  ASSERT_EQ(w.command("edit move stand.yellow.6 1500 1700"), "");
  EXPECT_FALSE(w.editor().diagnostics().items().empty());
  EXPECT_TRUE(w.match_is_stale());
  EXPECT_EQ(w.session()->map().element(w.session()->map().find_element("stand.yellow.6")).position_mm, after);
  ASSERT_EQ(w.command("undo 2"), "");
  EXPECT_FALSE(w.match_is_stale());
  EXPECT_EQ(w.session()->map().element(w.session()->map().find_element("stand.yellow.6")).position_mm, before);
  EXPECT_FALSE(w.editor().dirty());
}

TEST(WorkbenchModel, TrainsSavesAndEvaluatesPoliciesFromCommands) {
  WorkbenchModel w = open_field(false);
  const std::string small = test::maps_dir() + "/thesis/small_1.json";
  EXPECT_EQ(w.command("train"), "train: needs at least one grid map file");
  EXPECT_EQ(w.command("train " + small + " episodes=lots").rfind("train: bad option \"episodes=lots\"", 0), 0u);
  ASSERT_EQ(w.run_script("train " + small + " episodes=300 runs=2 seed=5\nwait-training\n", "s"), "");
  const JobSnapshot snap = w.training()->snapshot();
  EXPECT_EQ(snap.state, JobState::Finished);
  EXPECT_EQ(snap.policies.size(), 2u);
  EXPECT_EQ(snap.episodes_done, 600);
  const std::string out = ::testing::TempDir() + "/workbench_trained.json";
  ASSERT_EQ(w.command("save-policy " + out), "");
  EXPECT_TRUE(learn::load_policy_file(out).ok());
  ASSERT_EQ(w.command("evaluate " + out + " on " + small), "");
  ASSERT_TRUE(w.evaluation().has_value());
  ASSERT_EQ(w.evaluation()->policies.size(), 1u);
  EXPECT_GE(w.evaluation()->policies[0].maps[0].gap, 0.0);
  EXPECT_EQ(w.evaluation_names(), std::vector<std::string>{"workbench_trained"});
  // A bad map file fails the job with its name.
  ASSERT_EQ(w.command("train /nonexistent/grid.json episodes=10"), "");
  const std::string failed = w.command("wait-training");
  EXPECT_NE(failed.find("/nonexistent/grid.json"), std::string::npos) << failed;
  EXPECT_EQ(w.command("evaluate " + out), "evaluate: expected POLICY... on MAP...");
}

TEST(WorkbenchModel, SelectionHighlightsWhatTheEditorWorksOn) {
  WorkbenchModel w = open_field(false);
  EXPECT_FALSE(w.selection_outline().has_value());
  ASSERT_EQ(w.command("select stand.yellow.1"), "");
  const std::optional<Shape> outline = w.selection_outline();
  ASSERT_TRUE(outline.has_value());
  const auto disc = std::get_if<Disc>(&*outline);
  ASSERT_NE(disc, nullptr);
  EXPECT_EQ(disc->center, (Vec2{90, 200}));
  ASSERT_EQ(w.command("select opponent"), "");
  EXPECT_EQ(w.selection->kind, PickKind::Opponent);
  ASSERT_EQ(w.command("select waypoint 0"), "");  // the shipped map's patrol route has four
  EXPECT_EQ(w.selection->kind, PickKind::Waypoint);
  EXPECT_EQ(w.command("select waypoint 4"), "select: no waypoint 4");
  EXPECT_EQ(w.command("select unicorn"), "select: nothing called \"unicorn\" on the map");
  ASSERT_EQ(w.command("select stairs"), "");
  EXPECT_EQ(w.selection->kind, PickKind::Obstacle);
  ASSERT_EQ(w.command("select none"), "");
  EXPECT_FALSE(w.selection.has_value());
}

TEST(WorkbenchModel, ObstaclesAndZonesAreAddedAndDeletedWithUndo) {
  WorkbenchModel w = open_field(false);
  const std::string before = w.editor().text();
  const std::size_t obstacles = w.editor().map().obstacles.size();
  const std::size_t zones = w.editor().map().zones.size();
  ASSERT_EQ(w.command("edit obstacle-add 1500 1000 200 100"), "");
  ASSERT_EQ(w.editor().map().obstacles.size(), obstacles + 1);
  const Obstacle& o = w.editor().map().obstacles.back();
  EXPECT_EQ(o.name, "obstacle.1");
  const Rect* r = std::get_if<Rect>(&o.shape);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->min, (Vec2{1400, 950}));
  EXPECT_EQ(r->max, (Vec2{1600, 1050}));
  EXPECT_EQ(w.command("edit obstacle-add 2950 1000 200 100"),
            "a 200 x 100 mm rectangle at (2950, 1000) reaches outside the field [0, 3000] x [0, 2000]");
  EXPECT_EQ(w.command("edit obstacle-add 1500 1000 0 100"), "size 0 x 100 mm: both sides must be > 0");
  ASSERT_EQ(w.command("edit zone-add forbidden yellow 1500 700 300 200"), "");
  const Zone& z = w.editor().map().zones.back();
  EXPECT_EQ(z.name, "zone.1");
  EXPECT_TRUE(z.has_role(ZoneRole::Forbidden));
  EXPECT_EQ(z.forbidden_to, Team::Green);
  EXPECT_EQ(w.command("edit zone-add garden yellow 1500 700 300 200"), "edit zone-add: unknown zone role \"garden\"");
  ASSERT_EQ(w.command("edit zone-delete zone.1"), "");
  EXPECT_EQ(w.editor().map().zones.size(), zones);
  EXPECT_NE(w.command("edit zone-delete zone.1").find("zone.1"), std::string::npos);
  ASSERT_EQ(w.command("undo 3"), "");
  EXPECT_EQ(w.editor().text(), before);  // byte for byte
  ASSERT_EQ(w.command("redo 1"), "");
  EXPECT_EQ(w.editor().map().obstacles.size(), obstacles + 1);
}

TEST(WorkbenchSettings, RoundTripDefaultsAndClearErrors) {
  const std::string dir = ::testing::TempDir() + "/eurosim_settings_test";
  const std::string path = dir + "/workbench.json";
  std::string error;
  WorkbenchSettings s;
  ASSERT_TRUE(load_settings(dir + "/missing.json", s, error));  // no file: the defaults
  EXPECT_TRUE(s.recent_maps.empty());
  EXPECT_EQ(s.panel, "match");
  for (int i = 0; i < 12; ++i) remember(s.recent_maps, "map" + std::to_string(i % 10) + ".json");
  EXPECT_EQ(s.recent_maps.size(), kRecentFiles);
  EXPECT_EQ(s.recent_maps.front(), "map1.json");  // the last one remembered, first
  EXPECT_EQ(s.recent_maps[1], "map0.json");
  s.layers.navmesh = true;
  s.panel = "plan";
  s.speed = 4.5;
  ASSERT_TRUE(save_settings(path, s).ok);
  WorkbenchSettings back;
  ASSERT_TRUE(load_settings(path, back, error)) << error;
  EXPECT_EQ(back.recent_maps, s.recent_maps);
  EXPECT_TRUE(back.layers.navmesh);
  EXPECT_EQ(back.panel, "plan");
  EXPECT_EQ(back.speed, 4.5);
  ASSERT_TRUE(write_file_atomically(path, R"({"format": "eurosim-workbench-settings", "version": 1, "speed": "fast"})").ok);
  EXPECT_FALSE(load_settings(path, back, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("speed"), std::string::npos) << error;
  EXPECT_EQ(back.speed, 1.0);  // the defaults after an error
}

TEST(WorkbenchModel, GridMapsShowThePolicysGreedyEpisode) {
  WorkbenchModel w = open_field();
  const std::string grid = test::maps_dir() + "/thesis/medium_1.json";
  EXPECT_EQ(w.command("grid-step 1"), "grid-step needs a grid map and a policy");
  // The shipped policy plays the field; a grid policy is trained and opened for the grid map.
  const std::string trained = ::testing::TempDir() + "/workbench_grid_steps.json";
  ASSERT_EQ(w.run_script("train " + grid + " episodes=300 seed=1\nwait-training\nsave-policy " + trained + "\n", "s"), "");
  ASSERT_EQ(w.command("map " + grid), "");
  ASSERT_EQ(w.command("policy " + trained), "");
  EXPECT_EQ(w.session(), nullptr);
  const GridEpisode* e = w.grid_episode();
  ASSERT_NE(e, nullptr);
  // The same episode as greedy play with the policy.
  const Map m = test::load_valid(grid);
  const grid::GridEnv env(m.grid, w.policy()->rewards);
  std::vector<grid::GridAction> actions;
  const grid::GridState final_state = learn::play_greedy(w.policy()->q, env, w.policy()->features, &actions);
  ASSERT_EQ(e->decisions(), actions.size());
  EXPECT_EQ(e->final_performance(), performance(final_state.outcome));
  EXPECT_EQ(e->state(e->decisions()).robot.x, final_state.robot.x);
  ASSERT_EQ(w.command("grid-step end"), "");
  EXPECT_EQ(w.grid_step, actions.size());
  ASSERT_EQ(w.command("grid-step next"), "");
  EXPECT_EQ(w.grid_step, actions.size());  // stays at the end
  ASSERT_EQ(w.command("grid-step 2"), "");
  ASSERT_EQ(w.command("grid-step back"), "");
  EXPECT_EQ(w.grid_step, 1u);
  EXPECT_EQ(w.command("grid-step 9999").rfind("grid-step: expected 0..", 0), 0u);
  ASSERT_EQ(w.command("policy none"), "");
  EXPECT_EQ(w.grid_episode(), nullptr);
}

TEST(WorkbenchModel, TheTeamCommandPlaysTheMatchFromTheOtherSide) {
  WorkbenchModel w = open_field();
  EXPECT_EQ(w.team(), Team::Yellow);
  ASSERT_EQ(w.command("team green"), "");
  EXPECT_EQ(w.team(), Team::Green);
  ASSERT_NE(w.session(), nullptr);
  EXPECT_TRUE(w.session()->mirrored());
  EXPECT_EQ(w.session()->table_team(w.session()->tick().ours.team), Team::Green);
  ASSERT_EQ(w.command("play 12"), "");
  // In table coordinates our robot is on the green side, where the shown map has it too.
  const Map shown = w.session()->shown_map();
  EXPECT_GT(shown.robots[0].start.position_mm.x, 1500.0);
  EXPECT_EQ(shown.robots[0].team, Team::Green);
  EXPECT_EQ(w.command("team blue"), "team: expected yellow or green, got \"blue\"");
  ASSERT_EQ(w.command("team yellow"), "");
  EXPECT_FALSE(w.session()->mirrored());
  // With an edit in progress that makes the map invalid, the other colour plays the last valid map.
  ASSERT_EQ(w.command("edit move stand.yellow.6 1500 1700"), "");  // onto cup.3: the map has a problem
  w.sync();
  ASSERT_TRUE(w.match_is_stale());
  ASSERT_EQ(w.command("team green"), "");
  ASSERT_NE(w.session(), nullptr);
  EXPECT_TRUE(w.session()->mirrored());
  const Map shown_green = w.session()->shown_map();
  EXPECT_EQ(shown_green.robots[0].start.position_mm.x, 2750.0);
  const Element& moved = shown_green.element(shown_green.find_element("stand.yellow.6"));
  EXPECT_EQ(moved.position_mm, (Vec2{1300, 1400})) << "the invalid edit must not be played";
}
