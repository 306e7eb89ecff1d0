#pragma once
/// What the workbench remembers between runs: recent files, layers, the open panel and its width, playback
/// speed and the editor's snapping, in `workbench.json` in the user's config directory (next to ImGui's
/// window layout, `imgui.ini`). Written atomically; a missing file gives the defaults, a broken one a clear error.
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "workbench/MatchSession.h"

namespace eurosim::workbench {

inline constexpr std::size_t kRecentFiles = 8;
/// The side panel's width: the default, and the range a settings file may hold (the window narrows it
/// further to leave the board room). [Units: px]
inline constexpr double kDefaultPanelWidthPx = 420.0;
inline constexpr double kMinPanelWidthPx = 240.0;
inline constexpr double kMaxPanelWidthPx = 4000.0;

struct WorkbenchSettings {
  std::vector<std::string> recent_maps;      ///< most recent first, at most kRecentFiles
  std::vector<std::string> recent_policies;
  MatchLayers layers;
  std::string panel = "match";
  double speed = 1.0;                        ///< 0: as fast as possible
  double snap_mm = 10.0;
  double panel_width_px = kDefaultPanelWidthPx;  ///< the side panel, as the user dragged it [Units: px]
                                                 ///< [Limit: kMinPanelWidthPx..kMaxPanelWidthPx]
};

/// $EUROSIM_CONFIG_DIR, else $XDG_CONFIG_HOME/eurosim, else $HOME/.config/eurosim; empty when none is set.
std::string config_dir();

/// Reads `path`; a missing file leaves `out` at its defaults and succeeds. False with `error` naming the
/// file and the field when the file is not valid settings JSON (out then holds the defaults).
bool load_settings(const std::string& path, WorkbenchSettings& out, std::string& error);
/// Writes atomically, creating the directory when needed.
WriteResult save_settings(const std::string& path, const WorkbenchSettings& s);

/// Puts `path` first in `list` (removing an older entry), keeping at most kRecentFiles.
void remember(std::vector<std::string>& list, const std::string& path);

}  // namespace eurosim::workbench
