#pragma once
/// Entry point of the workbench window (SDL2 + OpenGL3 + Dear ImGui 1.86).
#include <string>

#include "Layout.h"  // board_view_for(): where a screenshot puts the field
#include "world/Map.h"

namespace eurosim::render {

struct GuiOptions {
  Map map;                        ///< the map to show (already loaded and validated)
  std::string map_path;           ///< shown in the title bar; empty for an unsaved map
  std::string screenshot_path;    ///< when set: render `frames` frames ignoring user input, write a PNG of the
                                  ///< last one (RGBA, exactly width_px × height_px) and exit; the board then
                                  ///< shows `board_view_for(map, width_px, height_px)`
  int frames = 3;                 ///< frames to render before the screenshot [Limit: >= 1]
  int width_px = 1280;            ///< window size [Limit: 320..8192]
  int height_px = 800;            ///< [Limit: 240..8192]
};

/// Opens the window and runs until the user closes it (or, with a screenshot path, until the PNG is
/// written). Returns a process exit code: 0 success, 1 runtime failure (no display, GL error, cannot
/// write the PNG); `error` then says what failed.
int run_gui(const GuiOptions& options, std::string& error);

/// True when a display is available for a window (X11 or Wayland environment variables are set).
bool display_available();

}  // namespace eurosim::render
