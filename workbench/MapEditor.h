#pragma once
/// The map editor's model: one map being edited, with commands, undo/redo, live validation, hit testing and
/// atomic saving. The workbench GUI and headless scripts drive it alike; it never draws and never prints.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "core/common/Diagnostics.h"
#include "core/world/Map.h"

namespace eurosim::workbench {

/// Outcome of an editor command or file operation. A failed command changes nothing and records no undo step.
struct EditResult {
  bool ok = true;
  std::string message;  ///< what was wrong, e.g. `no element with id "stand.x"`; empty on success
  std::string created;  ///< add_element: the id given to the new element
};

/// What a grid cell can be painted as. Start and opponent cells are set by their own commands.
enum class GridCellKind : std::uint8_t { Free, Blocked, Box, Stand };

/// What `MapEditor::pick` found. Grid maps report grid contents with the same kinds (RobotStart, Opponent).
enum class PickKind : std::uint8_t { Opponent, Waypoint, RobotStart, Element, Obstacle, Zone, Box, Stand, BlockedCell };

struct PickHit {
  PickKind kind = PickKind::Element;
  std::string name;  ///< id of the element, obstacle, zone, robot or opponent; empty for waypoints and cells
  int index = -1;    ///< waypoint index; for the other kinds the entry's index in its map list (-1 if none)
  Cell cell;         ///< grid maps: the cell picked
};

/// Settings of a new grid map (see grid::generate_grid_map).
struct NewGridOptions {
  std::string preset = "medium";  ///< "small", "medium" or "large"
  std::uint64_t seed = 1;
  int blocked_cells = 0;          ///< [Limit: >= 0, grid::preset_fits]
  bool opponent = false;
  std::optional<int> time_limit_updates;
};

/// Radius of a patrol waypoint's handle, as MapDrawing draws it (mm).
inline constexpr double kWaypointHandleRadiusMm = 20.0;

class MapEditor {
 public:
  /// Starts with an empty, untitled field map; call one of the "document" functions below before editing.
  MapEditor();

  // ---- Document ---------------------------------------------------------------------------------------------
  // Each of these replaces the whole document: the undo history is cleared and the result counts as saved.

  /// Loads a map file. On failure the message holds every loader problem (`PATH: WHERE: WHAT`, one a line)
  /// and the current map stays as it was.
  EditResult open(const std::string& path);
  /// A new untitled map copied from a template file (e.g. maps/eurobot2015.json); saving needs `save_as`.
  EditResult new_from_template(const std::string& template_path);
  /// A new untitled grid map generated from a preset; fails on an unknown preset or too many blocked cells.
  EditResult new_grid(const NewGridOptions& options);
  /// Edits an in-memory map (scripts, tests). `path` may be empty (untitled).
  void reset(Map map, std::string path = {});

  /// Saves to the current path atomically. Fails (and stays dirty) when the map is untitled or the write
  /// fails; the file on disk then keeps its previous contents. `before_rename` is the tests' failure hook.
  EditResult save(BeforeRenameHook before_rename = nullptr);
  /// Saves to `path` atomically; on success `path` becomes the current path.
  EditResult save_as(const std::string& path, BeforeRenameHook before_rename = nullptr);

  const Map& map() const { return map_; }
  const std::string& path() const { return path_; }
  /// Canonical text of the current map (serialize_map), cached.
  const std::string& text() const;
  /// True when the canonical text differs from the last one loaded or saved (undoing back to it is clean).
  bool dirty() const { return text() != saved_text_; }
  /// Whether closing or replacing the document should ask about unsaved changes.
  bool needs_save_prompt() const { return dirty(); }

  // ---- Validation ---------------------------------------------------------------------------------------------

  /// Every problem `eurosim map check` would report for the saved map, as {where, what}; empty when the map
  /// is valid. Computed from the canonical text with parse_map (structure, then validate_map), cached until
  /// the next change.
  const Diagnostics& diagnostics() const;
  /// The same problems as `map check` prints them: `SOURCE: WHERE: WHAT`, the source being the path (or
  /// "untitled").
  std::vector<std::string> diagnostic_lines() const;
  /// Warnings, not errors: the parts of a field map without a mirror image for the other team ("element
  /// stand.yellow.9 has no mirror image"), as `map check` warns (world/TeamFrame.h).
  std::vector<std::string> mirror_warnings() const;

  // ---- Settings -----------------------------------------------------------------------------------------------

  /// Positions given to field commands are rounded to multiples of this step (mm); 0 turns snapping off.
  /// [Limit: >= 0] [Default: 10]
  void set_snap_step_mm(double step_mm) { snap_step_mm_ = step_mm > 0.0 ? step_mm : 0.0; }
  double snap_step_mm() const { return snap_step_mm_; }

  // ---- Field map commands (positions in mm, snapped; [Limit: inside the field]) -----------------------------

  EditResult move_element(const std::string& id, Vec2 to_mm);
  /// Adds an element with the next free id of its kind ("stand.yellow.9", "cup.6"); cups start with 4
  /// popcorn, machines with 5. The id is in `EditResult::created`.
  EditResult add_element(ElementType type, Team team, Vec2 at_mm);
  EditResult delete_element(const std::string& id);
  /// Translates the obstacle so that the centre of its bounding box lands on `centre_mm`.
  EditResult move_obstacle(const std::string& name, Vec2 centre_mm);
  EditResult delete_obstacle(const std::string& name);
  /// Adds a rectangular obstacle of `size_mm` centred on `centre_mm` (snapped), named "obstacle.N" (the id
  /// is in `EditResult::created`). [Limit: size > 0, the rectangle inside the field]
  EditResult add_obstacle(Vec2 centre_mm, Vec2 size_mm);
  /// Adds a rectangular zone of `team` with `role` (Forbidden zones are forbidden to the other team), named
  /// "zone.N". [Limit: as add_obstacle]
  EditResult add_zone(ZoneRole role, Team team, Vec2 centre_mm, Vec2 size_mm);
  EditResult delete_zone(const std::string& name);
  /// Translates every shape of the zone so that the centre of the zone's bounding box lands on `centre_mm`.
  EditResult move_zone(const std::string& name, Vec2 centre_mm);
  /// "Mirror to the other team": the element or zone `name` gets its mirror image for the other team
  /// (x → W − x, the other colour; common parts stay common). The image is the part whose name has the other
  /// colour (stand.yellow.3 → stand.green.3), moved or reshaped to the mirror place, or added under that name
  /// when missing; a part without a colour in its name gets a new id, unless its image is already there. The
  /// image's name is in `EditResult::created`.
  EditResult mirror_to_other_team(const std::string& name);
  /// [Limit: theta_rad in [-2π, 2π]]
  EditResult set_robot_start(const std::string& robot, Pose start);
  EditResult set_opponent_start(Pose start);
  /// A patrolling opponent needs a waypoint; until it has one, diagnostics() reports it as map check does.
  EditResult set_opponent_behaviour(OpponentBehaviour behaviour);
  /// Inserts a waypoint before `index` (the end when nullopt). [Limit: index in 0..waypoint count]
  EditResult add_waypoint(Vec2 at_mm, std::optional<int> index = std::nullopt);
  EditResult move_waypoint(int index, Vec2 to_mm);
  EditResult delete_waypoint(int index);

  // ---- Grid map commands ([Limit: cells inside the grid]) ------------------------------------------------------

  /// Makes the cell free, blocked, a box or a stand, replacing whatever of these it was (placing and removing
  /// boxes and stands is painting Box/Stand and Free).
  EditResult paint_cell(Cell cell, GridCellKind kind);
  EditResult set_start_cell(Cell cell);
  /// Moves the grid opponent, or adds one (threat distance 1) when the map has none.
  EditResult set_grid_opponent(Cell cell);
  EditResult remove_grid_opponent();

  // ---- Undo / redo --------------------------------------------------------------------------------------------

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  /// Restores the map exactly as it was before the last command (or group); false when there is nothing.
  bool undo();
  bool redo();
  /// Labels for the Edit menu, oldest first: "move stand.yellow.1", "paint cell (3, 4) box", ...
  std::vector<std::string> undo_labels() const;
  std::vector<std::string> redo_labels() const;

  /// Commands between begin_group and end_group become one undo step labelled `label` (a drag that moves an
  /// element many times). A group that changed nothing records no step. undo/redo close an open group.
  void begin_group(std::string label);
  void end_group();

  // ---- Hit testing --------------------------------------------------------------------------------------------

  /// Everything under `point` (mm on field maps, cell units on grid maps), topmost first in the painter's
  /// order of draw_map: opponent, waypoints, robots, elements on the table, obstacles, zones; on grid maps
  /// the opponent, the start, then the box, stand or blocked cell. [Limit: tolerance_mm >= 0, field maps only]
  std::vector<PickHit> pick(Vec2 point, double tolerance_mm) const;

 private:
  struct Step {
    std::string label;
    Map map;  ///< the map to restore (undo: before the step, redo: after it)
  };

  /// Runs `edit` (returns an error message, empty on success) on a copy of the map that needs `kind`, and
  /// commits the copy as one undo step when it succeeded and changed the canonical text.
  template <typename Edit>
  EditResult apply(MapKind kind, const std::string& label, Edit&& edit);
  void replace_document(Map map, std::string path);
  void set_map(Map map);
  bool step(std::vector<Step>& from, std::vector<Step>& to);
  static std::vector<std::string> labels(const std::vector<Step>& steps);
  Vec2 snap(Vec2 p_mm) const;

  Map map_;
  std::string path_;
  std::string saved_text_;
  std::vector<Step> undo_;
  std::vector<Step> redo_;
  std::optional<Step> group_;  ///< open group: its label and the map before it
  double snap_step_mm_ = 10.0;

  mutable std::optional<std::string> text_;
  mutable std::optional<Diagnostics> diagnostics_;
};

}  // namespace eurosim::workbench
