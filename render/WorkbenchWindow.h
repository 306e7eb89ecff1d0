#pragma once
/// The workbench window's UI: menu bar, the board, and the side panel with its tabs (Map, Match, Plan,
/// Editor, Training, Live; its left edge drags, the width is remembered), the help overlay, messages and the
/// unsaved-changes prompt. It draws the WorkbenchModel and turns clicks and keys into the model's commands;
/// it owns no game state. Each tab's contents are in its own file (render/MapPanel.cpp, MatchPanel.cpp, ...).
#include <memory>
#include <string>

#include "render/BoardView.h"
#include "workbench/Settings.h"
#include "workbench/TrainingJob.h"
#include "workbench/WorkbenchModel.h"

namespace eurosim::render {

struct Theme;

/// The shipped data the window's menus and forms start from (the program finds it at run time).
struct WorkbenchData {
  std::string template_map;    ///< File > New field map starts from a copy of this map
  std::string maps_dir;        ///< the shipped maps: the training and comparison forms start with its thesis
                               ///< maps ("": paths relative to the working folder, maps/thesis/...)
  std::string default_policy;  ///< the comparison form starts with this policy ("": assets/policies/default.json)
};

class WorkbenchWindow {
 public:
  /// `settings_path` empty: nothing is remembered (screenshots and tests). `theme` must outlive the window.
  WorkbenchWindow(workbench::WorkbenchModel& model, std::string settings_path, const Theme& theme,
                  WorkbenchData data);
  ~WorkbenchWindow();

  /// Builds one frame of UI for a window of `width_px` × `height_px`; `dt_s` is the wall time since the
  /// last frame (playback). [Units: px, s]
  void frame(double width_px, double height_px, double dt_s, bool interactive);

  /// The user (or the window manager) asked to close: prompts when the map has unsaved changes.
  void request_quit();
  /// True once quitting is decided (saved, discarded, or nothing to save).
  bool quit_confirmed() const { return quit_confirmed_; }

  const BoardView& board() const { return board_; }
  /// Where the side panel was laid out in the last frame. The panel draws no background of its own: the
  /// frame is cleared to the panel's colour there (a clear costs a software rasteriser nearly nothing, a
  /// filled window ~2 ms), see render/Gui.cpp.
  const Viewport& side_panel_area() const { return panel_area_; }
  /// Saves the remembered settings (on exit); errors become messages.
  void save_settings();

 private:
  Viewport panel_area_{};
  struct Ui;
  void shortcuts();
  void menu_bar();
  void side_panel(const Viewport& area);
  void map_tab();
  void match_tab();
  void plan_tab();
  void editor_tab();
  void training_tab();
  void live_tab();
  void live_details(const telemetry::LiveState& state, const std::vector<workbench::Ghost>& ghosts);
  void replay_timeline(workbench::ReplaySession& replay);
  void teleop_section();  ///< render/TeleopPanel.cpp
  void board_frame(const Viewport& area, bool interactive);
  void editor_mouse();
  void help_overlay();
  void messages_overlay(const Viewport& area);
  void prompts();
  void open_dialog();
  void remember_map(const std::string& path);

  workbench::WorkbenchModel& model_;
  std::string settings_path_;
  const Theme& theme_;
  WorkbenchData data_;
  workbench::WorkbenchSettings settings_;
  BoardView board_;
  std::unique_ptr<Ui> ui_;
  bool quit_requested_ = false;
  bool quit_confirmed_ = false;
};

}  // namespace eurosim::render
