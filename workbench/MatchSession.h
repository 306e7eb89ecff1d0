#pragma once
/// The workbench's match player: one Match on a field map, simulated on demand and kept tick by tick, so that
/// the view can play, pause, step one tick or to the next decision, step back through the history, seek and
/// restart with another seed, opponent or policy. Everything the GUI shows of a match comes from here; the
/// GUI only draws it. No SDL, ImGui or GL: scripts and tests drive it without a window.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"
#include "core/nav/NavMesh.h"
#include "workbench/Playback.h"
#include "core/world/DrawSink.h"

namespace eurosim::workbench {

/// Which match layers the board shows.
/// One leg of the planned route, as the route layer draws it: from the robot (leg 1) or the previous leg's end
/// to the target of the plan's next action, then along its final drive when it has one. [Units: mm]
struct RouteLeg {
  int number = 0;              ///< 1, 2, 3 ... in plan order; drawn at `points[1]`, the action's target
  std::vector<Vec2> points;    ///< start, the action's approach point, and its finish point when elsewhere
};

struct MatchLayers {
  bool sensors = true;   ///< rays of the three distance sensors, ending at their readings
  bool path = true;      ///< the path being driven and the current target
  bool route = true;     ///< the rest of the plan as numbered legs, robot to target to target
  bool trails = true;    ///< where each robot has been over the last `trail_s`
  bool navmesh = false;  ///< our robot's NavMesh: rectangles and portals, as at the shown tick
  double trail_s = 10.0; ///< [Units: s]
  bool board = true;     ///< the field and the elements (off: the caller draws them, e.g. from a cache)
};

class MatchSession : public Playback {
 public:
  /// Plays `map` (a field map; it must outlive the session) with `config`; the match starts at t = 0. With
  /// `table` set, `map` is the engine's mirror image of the table (our robot green, world/TeamFrame.h): what the
  /// session draws and describes is mirrored back to table coordinates and colours.
  MatchSession(const Map& map, match::MatchConfig config, std::optional<Mirror> table = std::nullopt);
  ~MatchSession();
  MatchSession(const MatchSession&) = delete;
  MatchSession& operator=(const MatchSession&) = delete;

  /// A new match with `config` (seed, opponent, policy...): history cleared, shown tick 0, paused.
  void restart(match::MatchConfig config);
  const match::MatchConfig& config() const { return config_; }

  // ---- Playback (play, pause, speed from Playback: 0.1x to 100x, 0 as fast as possible) ---------------------
  /// Advances the shown tick by `wall_s` × speed of match time while playing (pauses at the end).
  void update(double wall_s);
  /// One tick forward (simulating it when it is new); false at the end of the match.
  bool step();
  /// One tick back through the history; false at tick 0.
  bool step_back();
  /// Forward to the next tick on which a robot decided (a plan was made); false when there is none.
  bool step_to_next_decision();
  /// Shows the last tick at or before `t_s` (simulating up to it when needed).
  void seek(double t_s);
  /// Simulates to the end (the shown tick stays where it is).
  void finish();

  // ---- What is shown -----------------------------------------------------------------------------------------
  std::size_t cursor() const { return cursor_; }       ///< index of the shown tick
  std::size_t recorded() const { return ticks().size(); }
  bool at_end() const { return match_->finished() && cursor_ + 1 == recorded(); }
  const match::TickRecord& tick() const { return ticks()[cursor_]; }
  double time() const { return tick().t; }
  /// The board at the shown tick (held elements' positions are not meaningful: they ride on a robot).
  const BoardState& board() const { return *boards_[board_of_tick_[cursor_]]; }
  ScoreBreakdown score(Team team) const { return score_eurobot2015(map_, board(), team); }
  /// Events up to the shown tick: [0, events_shown()) of events().
  std::size_t events_shown() const;
  const std::vector<match::MatchEvent>& events() const { return match_->events(); }
  /// Decisions made up to the shown tick: [0, decisions_shown()) of decisions().
  std::size_t decisions_shown() const;
  const std::vector<match::MatchDecision>& decisions() const { return match_->decisions(); }
  /// The decision our robot is carrying out at the shown tick (or its last one), -1 before the first.
  int current_decision() const;
  /// The engine's map (the mirror image of the table when mirrored()).
  const Map& map() const { return map_; }
  const match::Match& match() const { return *match_; }
  bool mirrored() const { return table_.has_value(); }
  /// A colour as the table shows it, from the engine's.
  Team table_team(Team engine) const { return mirrored() ? opposite(engine) : engine; }
  /// The map in table coordinates with the elements and both robots where they are at the shown tick (for
  /// tooltips: what is under the cursor now).
  Map shown_map() const;
  /// The field and the elements at the shown tick, and the NavMesh overlay when asked, in table coordinates
  /// (the GUI caches this picture).
  void draw_board_layer(bool navmesh, DrawSink& sink) const;

  /// The rest of decision `d`'s plan from step `from_step`, as the points the robot drives to (each step's
  /// approach and finish points, in order).
  std::vector<Vec2> route(int d, int from_step) const;
  /// The same steps as legs numbered 1, 2, 3 ..., leg 1 starting at `from` (where the robot is).
  std::vector<RouteLeg> route_legs(int d, int from_step, Vec2 from) const;
  /// The path our robot would drive from where decision `d` was made to candidate `c` of its explanation,
  /// with the board as it was then. Empty when there is no such candidate or no path.
  std::vector<Vec2> preview(int d, int c) const;
  /// Our robot's NavMesh as at the shown tick (elements that had left the table removed).
  const nav::NavMesh& navmesh() const;

  /// The overlay's lines: every rectangle edge of navmesh() once, merged into straight runs (cached).
  const std::vector<std::pair<Vec2, Vec2>>& navmesh_edges() const;

  /// Describes the shown tick: the board, both robots (gripper and arm state), and the enabled layers;
  /// `preview` (from preview()) is drawn on top when not empty. With `navmesh_layer` set, the NavMesh layer
  /// is drawn by calling it at its place in the painter's order instead of through draw_navmesh (the GUI
  /// shows a cached picture of it).
  void draw(const MatchLayers& layers, const std::vector<Vec2>& preview, DrawSink& sink,
            const std::function<void()>& navmesh_layer = {}) const;
  /// The NavMesh layer alone: rectangle outlines (navmesh_edges) and a dot per portal.
  void draw_navmesh(DrawSink& sink) const;
  /// Changes whenever draw_navmesh would draw something else (the shown board's mesh).
  std::uint64_t navmesh_version() const;

 private:
  const std::vector<match::TickRecord>& ticks() const { return match_->record(); }
  bool simulate_one();
  void keep_board();

  void navmesh_into(DrawSink& sink) const;  // in the engine's frame
  void draw_engine(const MatchLayers& layers, const std::vector<Vec2>& preview, DrawSink& sink,
                   const std::function<void()>& navmesh_layer) const;
  const Map& map_;
  std::optional<Mirror> table_;
  match::MatchConfig config_;
  match::NavMeshNavigatorFactory navigators_;
  std::unique_ptr<match::Match> match_;
  std::vector<std::shared_ptr<const BoardState>> boards_;  ///< one per board revision
  std::vector<std::size_t> board_of_tick_;                 ///< per recorded tick: index into boards_
  std::uint64_t kept_revision_ = 0;
  std::size_t cursor_ = 0;
  double pending_s_ = 0.0;  ///< match time owed to playback, less than a tick
  std::uint64_t restarts_ = 0;
  // The overlay's mesh, synced forward to the shown board (rebuilt from `pristine_` when going back).
  mutable std::unique_ptr<nav::NavMesh> mesh_;
  mutable std::unique_ptr<nav::NavMesh> pristine_;
  mutable std::size_t mesh_board_ = SIZE_MAX;
  mutable std::vector<ElementId> mesh_elements_;
  mutable std::vector<std::pair<Vec2, Vec2>> edges_;
  mutable std::size_t edges_board_ = SIZE_MAX;
  mutable std::uint64_t edges_revision_ = UINT64_MAX;
};

}  // namespace eurosim::workbench
