#pragma once
/// Entry point of the workbench window (SDL2 + OpenGL3 + Dear ImGui 1.86).
#include <functional>
#include <string>

#include "render/Layout.h"  // board_view_for(): where a screenshot puts the field
#include "core/world/Map.h"
#include "workbench/WorkbenchModel.h"

namespace eurosim::render {

struct GuiOptions {
  Map map;                        ///< the map to show (already loaded and validated)
  std::string map_path;           ///< shown in the title bar; empty for an unsaved map
  std::string screenshot_path;    ///< when set: render `frames` frames ignoring user input, write a PNG of the
                                  ///< last one (RGBA, exactly width_px × height_px) and exit; the board then
                                  ///< shows `board_view_for(map, width_px, height_px)`
  int frames = 3;                 ///< frames to render before the screenshot [Limit: >= 1]
  std::string policy_path;        ///< policy for the match ("" for none: A* goal by goal)
  std::string theme_path;         ///< the board theme (assets/theme/board.json of the data folder) [required]
  std::string template_map_path;  ///< File > New field map starts from this map (the default map: $EUROSIM_MAP, else the shipped field)
  std::string maps_dir;           ///< the shipped maps, for the forms' starting values ("": relative paths)
  std::string default_policy_path;  ///< the comparison form's starting policy ("": assets/policies/default.json)
  std::string team;               ///< our colour, "yellow" or "green" ("": the map's)
  std::string script;             ///< commands run before the first frame (WorkbenchModel::run_script)
  std::string script_source = "script";  ///< the script's name in error messages
  /// When > 0: render this many workbench frames headless, then as many empty frames, print the p50/p99
  /// frame times of both and exit (the frame-time measurement of docs/workbench.md).
  int measure_frames = 0;
  std::string settings_path;      ///< interactive runs: workbench.json to load and save ("" for none)
  std::string imgui_ini_path;     ///< interactive runs: ImGui's window layout ("" for none)
  /// Live mode's network: app passes net::connect_live and net::wall_clock_s (render links no network
  /// code). Without a connector the Live tab's Connect reports that live mode is unavailable.
  workbench::WorkbenchModel::LiveConnector live_connector;
  std::function<double()> live_clock;
  /// Teleop's command link: app passes one to net's ZeroMQ worker (with --client-key/--server-public-key's
  /// CURVE keys); without it the teleop section's Connect reports that teleop is unavailable.
  workbench::WorkbenchModel::TeleopConnector teleop_connector;
  int width_px = 1280;            ///< window size [Limit: 320..8192]
  int height_px = 800;            ///< [Limit: 240..8192]
};

/// Opens the window and runs until the user closes it (or, with a screenshot path, until the PNG is
/// written). Returns a process exit code: 0 success, 1 runtime failure (no display, GL error, cannot
/// write the PNG), 2 bad input (a script line, the policy or the theme file); `error` then says what failed.
int run_gui(const GuiOptions& options, std::string& error);

/// True when a display is available for a window (X11 or Wayland environment variables are set).
bool display_available();

}  // namespace eurosim::render
