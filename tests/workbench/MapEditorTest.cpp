#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>

#include "tests/core/TestUtil.h"
#include "core/common/Random.h"
#include "workbench/MapEditor.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"

using namespace eurosim;
using eurosim::workbench::EditResult;
using eurosim::workbench::GridCellKind;
using eurosim::workbench::MapEditor;
using eurosim::workbench::PickKind;
namespace fs = std::filesystem;

namespace {

const std::string kEurobot = test::maps_dir() + "/eurobot2015.json";
const std::string kGrid = test::maps_dir() + "/thesis/medium_1.json";

MapEditor opened(const std::string& path) {
  MapEditor ed;
  const EditResult r = ed.open(path);
  EXPECT_TRUE(r.ok) << r.message;
  return ed;
}

/// A fresh folder for one test's files, removed when the test ends (also when it fails).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : dir_(fs::temp_directory_path() / ("eurosim_editor_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~ScratchDir() { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

bool crash_before_rename(const std::string&) { return false; }

/// Asserts that a command failed, named the problem, and changed neither the map nor the history.
void expect_refused(MapEditor& ed, const std::function<EditResult()>& command, const std::string& message) {
  const std::string before = ed.text();
  const std::vector<std::string> undo = ed.undo_labels();
  const std::vector<std::string> redo = ed.redo_labels();
  const EditResult r = command();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, message);
  EXPECT_EQ(ed.text(), before);
  EXPECT_EQ(ed.undo_labels(), undo);
  EXPECT_EQ(ed.redo_labels(), redo);
}

// ---- Seeded random edits ----------------------------------------------------------------------------------------

/// One random edit of command kind `kind`; about one in five is deliberately invalid.
using RandomEdit = std::function<EditResult(MapEditor&, Rng&)>;

Vec2 random_point(const Map& m, Rng& rng) { return {rng.uniform() * m.field.width_mm, rng.uniform() * m.field.height_mm}; }
Pose random_pose(const Map& m, Rng& rng) { return {random_point(m, rng), (rng.uniform() - 0.5) * 6.0}; }
int random_index(std::size_t count, Rng& rng) { return static_cast<int>(rng.below(count + 1)) - (rng.below(5) == 0 ? 0 : 1); }

std::string random_element(const Map& m, Rng& rng) {
  if (m.elements.empty() || rng.below(5) == 0) return "stand.x";
  return m.elements[rng.below(m.elements.size())].name;
}

Vec2 maybe_off_field(const Map& m, Rng& rng) {
  Vec2 p = random_point(m, rng);
  if (rng.below(5) == 0) p.x = m.field.width_mm + 500.0;
  return p;
}

/// Centre of the shapes' joint bounding box (what move_obstacle and move_zone place).
Vec2 joint_centre(const std::vector<Shape>& shapes) {
  Rect joint = bounds(shapes.at(0));
  for (const Shape& s : shapes) {
    const Rect b = bounds(s);
    joint = {{std::min(joint.min.x, b.min.x), std::min(joint.min.y, b.min.y)},
             {std::max(joint.max.x, b.max.x), std::max(joint.max.y, b.max.y)}};
  }
  return {(joint.min.x + joint.max.x) / 2, (joint.min.y + joint.max.y) / 2};
}

/// A point up to 100 mm from `p` towards the middle of the field (so a shape moved there stays inside), or
/// (one in five) one far off the field.
Vec2 nudged(const Map& m, Vec2 p, Rng& rng) {
  if (rng.below(5) == 0) return {p.x, -1000.0};
  const auto towards_middle = [&](double v, double size) { return v + (v < size / 2 ? 1 : -1) * rng.uniform() * 100.0; };
  return {towards_middle(p.x, m.field.width_mm), towards_middle(p.y, m.field.height_mm)};
}

std::size_t waypoint_count(const Map& m) { return m.opponent ? m.opponent->waypoints_mm.size() : 0; }

std::vector<RandomEdit> field_edits() {
  return {
      [](MapEditor& ed, Rng& rng) { return ed.move_element(random_element(ed.map(), rng), maybe_off_field(ed.map(), rng)); },
      [](MapEditor& ed, Rng& rng) {
        const auto type = static_cast<ElementType>(rng.below(kElementTypeCount));
        return ed.add_element(type, static_cast<Team>(rng.below(3)), maybe_off_field(ed.map(), rng));
      },
      [](MapEditor& ed, Rng& rng) { return ed.delete_element(random_element(ed.map(), rng)); },
      [](MapEditor& ed, Rng& rng) {
        const std::vector<Obstacle>& obstacles = ed.map().obstacles;
        if (obstacles.empty()) return ed.move_obstacle("stairs", {1500, 1000});
        return ed.move_obstacle(obstacles[0].name, nudged(ed.map(), joint_centre({obstacles[0].shape}), rng));
      },
      [](MapEditor& ed, Rng& rng) {
        const Zone& z = ed.map().zones[rng.below(ed.map().zones.size())];
        return ed.move_zone(z.name, nudged(ed.map(), joint_centre(z.shapes), rng));
      },
      [](MapEditor& ed, Rng& rng) { return ed.set_robot_start(rng.below(5) ? "main" : "nobody", random_pose(ed.map(), rng)); },
      [](MapEditor& ed, Rng& rng) {
        Pose p = random_pose(ed.map(), rng);
        if (rng.below(5) == 0) p.theta_rad = 7.0;
        return ed.set_opponent_start(p);
      },
      [](MapEditor& ed, Rng& rng) {
        return ed.set_opponent_behaviour(rng.below(2) ? OpponentBehaviour::Patrol : OpponentBehaviour::Static);
      },
      [](MapEditor& ed, Rng& rng) {
        const int count = static_cast<int>(waypoint_count(ed.map()));
        const int index = static_cast<int>(rng.below(static_cast<std::uint64_t>(count) + 1)) + (rng.below(5) == 0 ? 1 : 0);
        return ed.add_waypoint(random_point(ed.map(), rng), index);
      },
      [](MapEditor& ed, Rng& rng) {
        return ed.move_waypoint(random_index(waypoint_count(ed.map()), rng), random_point(ed.map(), rng));
      },
      [](MapEditor& ed, Rng& rng) { return ed.delete_waypoint(random_index(waypoint_count(ed.map()), rng)); },
      [](MapEditor& ed, Rng& rng) {
        ed.set_snap_step_mm(rng.below(2) ? 0.0 : 10.0);  // unsnapped edits store arbitrary doubles
        // Late, so that the stairs are moved a few times before they go.
        return ed.delete_obstacle(ed.undo_labels().size() >= 30 ? "stairs" : "nothing");
      },
  };
}

Cell random_cell(const GridSpec& g, Rng& rng) {
  Cell c{static_cast<int>(rng.below(g.width_cells)), static_cast<int>(rng.below(g.height_cells))};
  if (rng.below(5) == 0) c.x = g.width_cells;
  return c;
}

std::vector<RandomEdit> grid_edits() {
  return {
      [](MapEditor& ed, Rng& rng) {
        return ed.paint_cell(random_cell(ed.map().grid, rng), static_cast<GridCellKind>(rng.below(4)));
      },
      [](MapEditor& ed, Rng& rng) { return ed.paint_cell(random_cell(ed.map().grid, rng), GridCellKind::Box); },
      [](MapEditor& ed, Rng& rng) { return ed.set_start_cell(random_cell(ed.map().grid, rng)); },
      [](MapEditor& ed, Rng& rng) { return ed.set_grid_opponent(random_cell(ed.map().grid, rng)); },
      [](MapEditor& ed, Rng&) { return ed.remove_grid_opponent(); },
  };
}

/// Runs random edits until `steps` of them recorded an undo step, then undoes and redoes them all.
void check_undo_redo(MapEditor& ed, const std::vector<RandomEdit>& edits, std::uint64_t seed, std::size_t steps) {
  Rng rng(seed);
  const std::string original = ed.text();
  std::vector<std::string> before;  // the text before each recorded step
  std::set<std::size_t> kinds_recorded;
  for (int attempt = 0; before.size() < steps && attempt < 50 * static_cast<int>(steps); ++attempt) {
    const std::size_t kind = static_cast<std::size_t>(attempt) % edits.size();
    const std::string text = ed.text();
    const std::size_t depth = ed.undo_labels().size();
    const EditResult r = edits[kind](ed, rng);
    if (ed.undo_labels().size() == depth + 1) {
      EXPECT_TRUE(r.ok);
      EXPECT_NE(ed.text(), text);
      before.push_back(text);
      kinds_recorded.insert(kind);
      continue;
    }
    EXPECT_EQ(ed.undo_labels().size(), depth);
    EXPECT_EQ(ed.text(), text) << "a command that recorded no step changed the map: " << r.message;
    EXPECT_EQ(r.ok, r.message.empty()) << r.message;
  }
  ASSERT_EQ(before.size(), steps);
  for (std::size_t k = 0; k < edits.size(); ++k) EXPECT_EQ(kinds_recorded.count(k), 1u) << "edit kind " << k << " never succeeded";
  const std::string after = ed.text();
  for (std::size_t i = steps; i-- > 0;) {
    ASSERT_TRUE(ed.undo());
    ASSERT_EQ(ed.text(), before[i]) << "after undoing step " << i;
  }
  EXPECT_FALSE(ed.can_undo());
  EXPECT_FALSE(ed.undo());
  EXPECT_EQ(ed.text(), original);
  EXPECT_FALSE(ed.dirty());
  for (std::size_t i = 0; i < steps; ++i) {
    ASSERT_TRUE(ed.redo());
    ASSERT_EQ(ed.text(), i + 1 < steps ? before[i + 1] : after) << "after redoing step " << i;
  }
  EXPECT_FALSE(ed.can_redo());
  EXPECT_EQ(ed.text(), after);
}

}  // namespace

// ---- 1. Undo / redo of random edits -----------------------------------------------------------------------------

TEST(MapEditorUndo, FortyRandomFieldEditsUndoAndRedoByteForByte) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    MapEditor ed = opened(kEurobot);
    ASSERT_EQ(ed.text(), test::read_text(kEurobot));
    check_undo_redo(ed, field_edits(), seed, 40);
  }
}

TEST(MapEditorUndo, FortyRandomGridEditsUndoAndRedoByteForByte) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    MapEditor ed = opened(kGrid);
    check_undo_redo(ed, grid_edits(), seed, 40);
  }
}

TEST(MapEditorUndo, NewCommandClearsRedoAndLabelsNameTheCommand) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);
  ASSERT_TRUE(ed.delete_element("cup.1").ok);
  EXPECT_EQ(ed.undo_labels(), (std::vector<std::string>{"move stand.yellow.1", "delete cup.1"}));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.redo_labels(), (std::vector<std::string>{"delete cup.1"}));
  ASSERT_TRUE(ed.set_opponent_behaviour(OpponentBehaviour::Patrol).ok);
  EXPECT_FALSE(ed.can_redo());
  EXPECT_EQ(ed.undo_labels(), (std::vector<std::string>{"move stand.yellow.1", "set opponent behaviour patrol"}));
}

TEST(MapEditorUndo, CommandThatChangesNothingRecordsNoStep) {
  MapEditor ed = opened(kEurobot);
  const EditResult r = ed.move_element("stand.yellow.1", {90, 200});  // where it already is
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(ed.can_undo());
  EXPECT_FALSE(ed.dirty());
}

TEST(MapEditorUndo, GroupIsOneStep) {
  MapEditor ed = opened(kEurobot);
  const std::string original = ed.text();
  ed.begin_group("drag stand.yellow.1");
  for (int i = 1; i <= 5; ++i) ASSERT_TRUE(ed.move_element("stand.yellow.1", {90.0 + 10 * i, 200}).ok);
  ed.end_group();
  EXPECT_EQ(ed.map().elements[0].position_mm, (Vec2{140, 200}));
  EXPECT_EQ(ed.undo_labels(), (std::vector<std::string>{"drag stand.yellow.1"}));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.text(), original);
  ed.begin_group("empty");
  ed.end_group();
  EXPECT_FALSE(ed.can_undo());
}

// ---- 2. Each command ------------------------------------------------------------------------------------------

TEST(MapEditorCommands, MoveElementSnapsToTheStep) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {123.4, 456.6}).ok);
  EXPECT_EQ(ed.map().element(ed.map().find_element("stand.yellow.1")).position_mm, (Vec2{120, 460}));
  ed.set_snap_step_mm(0);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {123.4, 456.6}).ok);
  EXPECT_EQ(ed.map().elements[0].position_mm, (Vec2{123.4, 456.6}));
  ed.set_snap_step_mm(7);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {2999, 1999}).ok);  // y snaps to 2002, clamped to the field
  EXPECT_EQ(ed.map().elements[0].position_mm, (Vec2{2996, 2000}));
}

TEST(MapEditorCommands, AddElementGetsTheNextFreeId) {
  MapEditor ed = opened(kEurobot);
  const std::size_t count = ed.map().elements.size();
  EditResult r = ed.add_element(ElementType::Stand, Team::Yellow, {700, 1500});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.created, "stand.yellow.9");
  ASSERT_EQ(ed.map().elements.size(), count + 1);
  const Element& e = ed.map().elements.back();
  EXPECT_EQ(e.name, "stand.yellow.9");
  EXPECT_EQ(e.type, ElementType::Stand);
  EXPECT_EQ(e.team, Team::Yellow);
  EXPECT_EQ(e.position_mm, (Vec2{700, 1500}));
  EXPECT_EQ(e.popcorn, 0);
  r = ed.add_element(ElementType::Cup, Team::Common, {1500, 1500});
  EXPECT_EQ(r.created, "cup.6");
  EXPECT_EQ(ed.map().elements.back().popcorn, 4);
  EXPECT_EQ(ed.undo_labels().back(), "add cup.6");
}

TEST(MapEditorCommands, DeleteElement) {
  MapEditor ed = opened(kEurobot);
  const std::size_t count = ed.map().elements.size();
  ASSERT_TRUE(ed.delete_element("cup.3").ok);
  EXPECT_EQ(ed.map().elements.size(), count - 1);
  EXPECT_FALSE(ed.map().find_element("cup.3").valid());
}

TEST(MapEditorCommands, MoveAndDeleteObstacle) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_obstacle("stairs", {1500, 1000}).ok);  // 1066 × 580, centre was (1500, 290)
  const Rect r = std::get<Rect>(ed.map().obstacles[0].shape);
  EXPECT_EQ(r.min, (Vec2{967, 710}));
  EXPECT_EQ(r.max, (Vec2{2033, 1290}));
  expect_refused(ed, [&] { return ed.move_obstacle("stairs", {2900, 1000}); },
                 "obstacle \"stairs\" would leave the field: x_mm 3433 is outside the field [0, 3000]");
  ASSERT_TRUE(ed.delete_obstacle("stairs").ok);
  EXPECT_TRUE(ed.map().obstacles.empty());
}

TEST(MapEditorCommands, MoveZoneTranslatesEveryShape) {
  MapEditor ed = opened(kEurobot);
  ed.set_snap_step_mm(0);
  const Zone before = ed.map().zones[0];  // start.yellow: two rects and a polygon
  ASSERT_EQ(before.name, "start.yellow");
  ASSERT_EQ(before.shapes.size(), 3u);
  const Vec2 c = joint_centre(before.shapes);
  const Vec2 centre{c.x + 100, c.y + 50};
  ASSERT_TRUE(ed.move_zone("start.yellow", centre).ok);
  const Zone& after = ed.map().zones[0];
  ASSERT_EQ(after.shapes.size(), before.shapes.size());
  for (std::size_t i = 0; i < after.shapes.size(); ++i) {
    const Rect a = bounds(after.shapes[i]);
    const Rect b = bounds(before.shapes[i]);
    EXPECT_NEAR(a.min.x, b.min.x + 100, 1e-9) << i;
    EXPECT_NEAR(a.min.y, b.min.y + 50, 1e-9) << i;
    EXPECT_NEAR(a.max.x, b.max.x + 100, 1e-9) << i;
  }
  expect_refused(ed, [&] { return ed.move_zone("start.yellow", {100, 1000}); },
                 "zone \"start.yellow\" would leave the field: x_mm -225 is outside the field [0, 3000]");
}

TEST(MapEditorCommands, RobotAndOpponentStart) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.set_robot_start("main", {{300, 1000}, 0.5}).ok);
  EXPECT_EQ(ed.map().robots[0].start.position_mm, (Vec2{300, 1000}));
  EXPECT_EQ(ed.map().robots[0].start.theta_rad, 0.5);
  ASSERT_TRUE(ed.set_opponent_start({{2700, 1100}, -1.0}).ok);
  EXPECT_EQ(ed.map().opponent->start.position_mm, (Vec2{2700, 1100}));
  EXPECT_EQ(ed.map().opponent->start.theta_rad, -1.0);
  EXPECT_EQ(ed.undo_labels(), (std::vector<std::string>{"set start of main", "move opponent"}));
}

TEST(MapEditorCommands, OpponentBehaviourAndWaypoints) {
  MapEditor ed = opened(kEurobot);
  ASSERT_EQ(ed.map().opponent->waypoints_mm.size(), 4u);  // the shipped patrol
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ed.delete_waypoint(0).ok);
  ASSERT_TRUE(ed.set_opponent_behaviour(OpponentBehaviour::Patrol).ok);
  EXPECT_EQ(ed.map().opponent->behaviour, OpponentBehaviour::Patrol);
  ASSERT_TRUE(ed.add_waypoint({2500, 1500}).ok);
  ASSERT_TRUE(ed.add_waypoint({2000, 1500}).ok);
  ASSERT_TRUE(ed.add_waypoint({2200, 1600}, 1).ok);
  EXPECT_EQ(ed.map().opponent->waypoints_mm,
            (std::vector<Vec2>{{2500, 1500}, {2200, 1600}, {2000, 1500}}));
  ASSERT_TRUE(ed.move_waypoint(2, {2100, 1400}).ok);
  EXPECT_EQ(ed.map().opponent->waypoints_mm[2], (Vec2{2100, 1400}));
  ASSERT_TRUE(ed.delete_waypoint(0).ok);
  EXPECT_EQ(ed.map().opponent->waypoints_mm, (std::vector<Vec2>{{2200, 1600}, {2100, 1400}}));
}

TEST(MapEditorCommands, FailedCommandsNameTheProblemAndChangeNothing) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);  // some history, to see it is kept
  ASSERT_TRUE(ed.undo());
  expect_refused(ed, [&] { return ed.move_element("stand.x", {100, 100}); }, "no element with id \"stand.x\"");
  expect_refused(ed, [&] { return ed.move_element("stand.yellow.1", {3500, 100}); },
                 "x_mm 3500 is outside the field [0, 3000]");
  expect_refused(ed, [&] { return ed.add_element(ElementType::Cup, Team::Common, {100, -1}); },
                 "y_mm -1 is outside the field [0, 2000]");
  expect_refused(ed, [&] { return ed.delete_element("nope"); }, "no element with id \"nope\"");
  expect_refused(ed, [&] { return ed.move_obstacle("tower", {100, 100}); }, "no obstacle with id \"tower\"");
  expect_refused(ed, [&] { return ed.delete_obstacle("tower"); }, "no obstacle with id \"tower\"");
  expect_refused(ed, [&] { return ed.move_zone("moon", {100, 100}); }, "no zone with id \"moon\"");
  expect_refused(ed, [&] { return ed.set_robot_start("r2", {{100, 100}, 0}); }, "no robot with id \"r2\"");
  expect_refused(ed, [&] { return ed.set_opponent_start({{100, 100}, 7}); }, "theta_rad 7 is outside [-2π, 2π]");
  expect_refused(ed, [&] { return ed.move_waypoint(4, {100, 100}); }, "no waypoint 4 (the opponent has 4)");
  expect_refused(ed, [&] { return ed.delete_waypoint(-1); }, "no waypoint -1 (the opponent has 4)");
  expect_refused(ed, [&] { return ed.add_waypoint({100, 100}, 6); }, "waypoint index 6 is outside 0..4");
  expect_refused(ed, [&] { return ed.paint_cell({1, 1}, GridCellKind::Box); },
                 "paint cell (1, 1) box: needs a grid map (this is a field map)");
  EXPECT_EQ(ed.redo_labels(), (std::vector<std::string>{"move stand.yellow.1"}));  // failures kept the redo step
}

TEST(MapEditorCommands, GridCells) {
  MapEditor ed = opened(kGrid);
  const GridSpec before = ed.map().grid;
  ASSERT_EQ(before.boxes[0], (Cell{26, 9}));
  ASSERT_TRUE(ed.paint_cell({26, 9}, GridCellKind::Blocked).ok);  // a box becomes a blocked cell
  EXPECT_EQ(ed.map().grid.boxes.size(), before.boxes.size() - 1);
  EXPECT_EQ(ed.map().grid.blocked, (std::vector<Cell>{{26, 9}}));
  ASSERT_TRUE(ed.paint_cell({0, 0}, GridCellKind::Stand).ok);
  EXPECT_EQ(ed.map().grid.stands.back(), (Cell{0, 0}));
  ASSERT_TRUE(ed.paint_cell({0, 0}, GridCellKind::Stand).ok);  // already a stand: nothing to record
  EXPECT_EQ(ed.undo_labels().size(), 2u);
  ASSERT_TRUE(ed.paint_cell({26, 9}, GridCellKind::Free).ok);
  EXPECT_TRUE(ed.map().grid.blocked.empty());
  ASSERT_TRUE(ed.paint_cell({3, 3}, GridCellKind::Box).ok);
  EXPECT_EQ(ed.map().grid.boxes.back(), (Cell{3, 3}));
  ASSERT_TRUE(ed.set_start_cell({5, 5}).ok);
  EXPECT_EQ(ed.map().grid.start, (Cell{5, 5}));
  ASSERT_TRUE(ed.set_grid_opponent({6, 6}).ok);
  ASSERT_TRUE(ed.map().grid.opponent.has_value());
  EXPECT_EQ(ed.map().grid.opponent->cell, (Cell{6, 6}));
  EXPECT_EQ(ed.map().grid.opponent->threat_distance_cells, 1);
  ASSERT_TRUE(ed.remove_grid_opponent().ok);
  EXPECT_FALSE(ed.map().grid.opponent.has_value());
  EXPECT_EQ(ed.undo_labels().back(), "remove opponent");
  expect_refused(ed, [&] { return ed.remove_grid_opponent(); }, "the map has no opponent");
  expect_refused(ed, [&] { return ed.paint_cell({30, 0}, GridCellKind::Box); },
                 "cell (30, 0) is outside the grid (30 × 20 cells)");
  expect_refused(ed, [&] { return ed.set_start_cell({0, -1}); }, "cell (0, -1) is outside the grid (30 × 20 cells)");
  expect_refused(ed, [&] { return ed.move_element("stand.yellow.1", {1, 1}); },
                 "move stand.yellow.1: needs a field map (this is a grid map)");
}

// ---- 3. Dirty flag and documents --------------------------------------------------------------------------------

TEST(MapEditorDocument, DirtyFollowsTheSavedText) {
  const ScratchDir dir("dirty");
  const std::string path = dir.file("map.json");
  MapEditor ed = opened(kEurobot);
  EXPECT_FALSE(ed.dirty());
  EXPECT_FALSE(ed.needs_save_prompt());
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);
  EXPECT_TRUE(ed.dirty());
  EXPECT_TRUE(ed.needs_save_prompt());
  ASSERT_TRUE(ed.undo());
  EXPECT_FALSE(ed.dirty());
  ASSERT_TRUE(ed.redo());
  EXPECT_TRUE(ed.dirty());
  const EditResult r = ed.save_as(path);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.path(), path);
  ASSERT_TRUE(ed.undo());  // back to the file's original state, which is no longer what is saved
  EXPECT_TRUE(ed.dirty());
}

TEST(MapEditorDocument, OpenFailureKeepsTheCurrentMap) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);
  const std::string text = ed.text();
  const EditResult r = ed.open("/nonexistent/map.json");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("/nonexistent/map.json: ", 0), 0u) << r.message;
  EXPECT_EQ(ed.text(), text);
  EXPECT_EQ(ed.path(), kEurobot);
  EXPECT_TRUE(ed.can_undo());
}

TEST(MapEditorDocument, NewMapsAreUntitledAndClean) {
  MapEditor ed;
  ASSERT_TRUE(ed.new_from_template(kEurobot).ok);
  EXPECT_TRUE(ed.path().empty());
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.text(), test::read_text(kEurobot));
  const EditResult untitled = ed.save();
  EXPECT_FALSE(untitled.ok);
  EXPECT_EQ(untitled.message, "the map is untitled: use save as to choose a file");

  ASSERT_TRUE(ed.new_grid({"medium", 1, 0, false, std::nullopt}).ok);
  EXPECT_EQ(ed.map().kind, MapKind::Grid);
  EXPECT_EQ(ed.map().grid.width_cells, 30);
  EXPECT_EQ(ed.map().grid.boxes.size(), 14u);
  EXPECT_TRUE(ed.diagnostics().empty());
  EXPECT_FALSE(ed.can_undo());
  const EditResult bad = ed.new_grid({"huge", 1, 0, false, std::nullopt});
  EXPECT_EQ(bad.message, "unknown grid preset \"huge\" (expected small, medium or large)");
  EXPECT_EQ(ed.map().grid.width_cells, 30);
}

// ---- 4. Saving ------------------------------------------------------------------------------------------------

TEST(MapEditorSave, FailureBeforeRenameKeepsTheFileAndTheDirtyFlag) {
  const ScratchDir dir("save");
  const std::string path = dir.file("map.json");
  fs::copy_file(kEurobot, path);
  const std::string original = test::read_text(path);
  MapEditor ed = opened(path);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);

  const EditResult failed = ed.save(crash_before_rename);
  EXPECT_FALSE(failed.ok);
  EXPECT_EQ(failed.message.rfind(path + ": interrupted before rename", 0), 0u) << failed.message;
  EXPECT_EQ(test::read_text(path), original);
  EXPECT_TRUE(ed.dirty());

  const EditResult saved = ed.save();
  ASSERT_TRUE(saved.ok) << saved.message;
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(test::read_text(path), ed.text());
  MapEditor again = opened(path);
  EXPECT_EQ(again.text(), ed.text());
}

TEST(MapEditorSave, UnwritableFolderNamesThePath) {
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {100, 300}).ok);
  const EditResult r = ed.save_as("/nonexistent-folder/x.json");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("/nonexistent-folder/x.json"), std::string::npos) << r.message;
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.path(), kEurobot);
}

TEST(MapEditorSave, InvalidMapIsNotWrittenBecauseItCouldNotBeOpenedAgain) {
  const ScratchDir dir("invalid");
  const std::string path = dir.file("map.json");
  MapEditor ed = opened(kEurobot);
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {1500, 300}).ok);  // onto the stairs
  const EditResult r = ed.save_as(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind(path + ": not saved: the map has 1 problem(s)", 0), 0u) << r.message;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(ed.dirty());
}

// ---- 5. Validation --------------------------------------------------------------------------------------------

TEST(MapEditorValidation, ElementOnTheStairsGivesTheMessageOfMapCheck) {
  const ScratchDir dir("check");
  const std::string path = dir.file("map.json");
  MapEditor ed = opened(kEurobot);
  EXPECT_TRUE(ed.diagnostics().empty());
  ASSERT_TRUE(ed.move_element("stand.yellow.1", {1500, 300}).ok);
  ASSERT_EQ(ed.diagnostics().size(), 1u);
  EXPECT_EQ(ed.diagnostics().items()[0].where, "elements[0]");
  EXPECT_EQ(ed.diagnostics().items()[0].what, "stand \"stand.yellow.1\" at (1500, 300) lies inside obstacle \"stairs\"");

  // What `eurosim map check` reads for the same file (written directly: the editor refuses to save it).
  ASSERT_TRUE(write_file_atomically(path, ed.text()).ok);
  const MapLoadResult check = load_map_file(path);
  EXPECT_EQ(ed.diagnostics().format(path), check.problems.format(path));
  EXPECT_EQ(ed.diagnostic_lines(), ed.diagnostics().format(kEurobot));

  ASSERT_TRUE(ed.undo());
  EXPECT_TRUE(ed.diagnostics().empty());
}

TEST(MapEditorValidation, PatrolWithoutWaypointsIsReportedLikeTheLoader) {
  MapEditor ed = opened(kEurobot);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ed.delete_waypoint(0).ok);
  ASSERT_TRUE(ed.set_opponent_behaviour(OpponentBehaviour::Patrol).ok);
  ASSERT_EQ(ed.diagnostics().size(), 1u);
  EXPECT_EQ(ed.diagnostics().items()[0].where, "opponent.waypoints_mm");
  ASSERT_TRUE(ed.add_waypoint({2500, 1500}).ok);
  EXPECT_TRUE(ed.diagnostics().empty());
}

// ---- 6. Picking -----------------------------------------------------------------------------------------------

TEST(MapEditorPick, FindsElementsAndTheOpponentTopmostFirst) {
  MapEditor ed = opened(kEurobot);
  std::vector<workbench::PickHit> hits = ed.pick({90, 200}, 2.0);  // stand.yellow.1
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].kind, PickKind::Element);
  EXPECT_EQ(hits[0].name, "stand.yellow.1");
  EXPECT_EQ(hits[0].index, 0);

  hits = ed.pick({2750, 1000}, 2.0);  // the opponent's start, inside the green starting area
  ASSERT_GE(hits.size(), 2u);
  EXPECT_EQ(hits[0].kind, PickKind::Opponent);
  EXPECT_EQ(hits[0].name, "opponent");
  EXPECT_EQ(hits.back().kind, PickKind::Zone);
  EXPECT_EQ(hits.back().name, "start.green");

  hits = ed.pick({250, 1000}, 0.0);
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].kind, PickKind::RobotStart);
  EXPECT_EQ(hits[0].name, "main");

  hits = ed.pick({1017, 400}, 0.0);  // the stairs, drawn over the stairway zone beneath them
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].kind, PickKind::Obstacle);
  EXPECT_EQ(hits[0].name, "stairs");
  EXPECT_EQ(hits[1].kind, PickKind::Zone);
  EXPECT_EQ(hits[1].name, "walkway.yellow.1");

  ASSERT_TRUE(ed.add_waypoint({1500, 1500}).ok);  // after the shipped patrol's 4
  hits = ed.pick({1515, 1500}, 0.0);
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].kind, PickKind::Waypoint);
  EXPECT_EQ(hits[0].index, 4);
  for (const workbench::PickHit& h : ed.pick({1500, 1530}, 5.0)) EXPECT_NE(h.kind, PickKind::Waypoint);
}

TEST(MapEditorPick, GridCells) {
  MapEditor ed = opened(kGrid);
  std::vector<workbench::PickHit> hits = ed.pick({7.5, 2.5}, 0.0);  // start cell (7, 2)
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].kind, PickKind::RobotStart);
  hits = ed.pick({26.1, 9.9}, 0.0);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].kind, PickKind::Box);
  EXPECT_EQ(hits[0].cell, (Cell{26, 9}));
  EXPECT_EQ(hits[0].index, 0);
  EXPECT_TRUE(ed.pick({-0.5, 1}, 0.0).empty());
}

TEST(MapEditor, MirrorPutsTheImageOfAnElementOrZoneForTheOtherTeam) {
  MapEditor ed = opened(kEurobot);
  EXPECT_TRUE(ed.mirror_warnings().empty());
  ASSERT_TRUE(ed.move_element("stand.yellow.6", {1200, 1300}).ok);
  EXPECT_EQ(ed.mirror_warnings(), (std::vector<std::string>{"element stand.yellow.6 has no mirror image for the other team",
                                                            "element stand.green.6 has no mirror image for the other team"}));
  EXPECT_TRUE(ed.diagnostic_lines().empty());  // a warning, not a problem
  const EditResult r = ed.mirror_to_other_team("stand.yellow.6");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.created, "stand.green.6");  // the existing counterpart is moved, not copied
  const Element& image = ed.map().element(ed.map().find_element("stand.green.6"));
  EXPECT_EQ(image.position_mm, (Vec2{1800, 1300}));
  EXPECT_EQ(image.team, Team::Green);
  EXPECT_TRUE(unmirrored_parts(ed.map()).empty());
  // A common element without a colour in its name: a new one, unless its image is already there.
  EXPECT_EQ(ed.mirror_to_other_team("cup.2").created, "cup.4");
  const std::size_t cups = ed.map().elements.size();
  ASSERT_TRUE(ed.move_element("cup.3", {1400, 1650}).ok);
  const EditResult cup = ed.mirror_to_other_team("cup.3");
  ASSERT_TRUE(cup.ok) << cup.message;
  EXPECT_EQ(cup.created, "cup.6");
  EXPECT_EQ(ed.map().elements.size(), cups + 1);
  EXPECT_EQ(ed.map().element(ed.map().find_element("cup.6")).position_mm, (Vec2{1600, 1650}));
  // A zone: its counterpart reshaped to the mirror image.
  ASSERT_TRUE(ed.move_zone("cinema.yellow.front", {2750, 1500}).ok);
  ASSERT_TRUE(ed.mirror_to_other_team("cinema.yellow.front").ok);
  for (const Zone& z : ed.map().zones) {
    if (z.name == "cinema.green.front") {
      EXPECT_EQ(std::get<Rect>(z.shapes[0]).min.x, 3000.0 - 2750.0 - 200.0);
    }
  }
  // One undo step each; an unknown name changes nothing.
  EXPECT_EQ(ed.undo_labels().back(), "mirror cinema.yellow.front");
  const std::string before = ed.text();
  const EditResult missing = ed.mirror_to_other_team("stand.blue.1");
  EXPECT_FALSE(missing.ok);
  EXPECT_EQ(missing.message, "no element or zone called \"stand.blue.1\"");
  EXPECT_EQ(ed.text(), before);
}
