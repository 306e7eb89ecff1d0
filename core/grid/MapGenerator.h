#pragma once
/// Random grid maps of the thesis's presets (table 5.1), reproducible from a seed.
#include <cstdint>
#include <optional>
#include <string>

#include "core/world/Map.h"

namespace eurosim::grid {

struct GridPreset {
  std::string name;
  int width_cells = 0;
  int height_cells = 0;
  int boxes = 0;
  int stands = 0;
};

/// "small" (10×10, 6 boxes, 1 stand), "medium" (30×20, 14, 2), "large" (60×40, 50, 7); nullopt otherwise.
std::optional<GridPreset> find_preset(const std::string& name);

struct GenerateOptions {
  GridPreset preset;
  std::uint64_t seed = 1;
  std::optional<int> time_limit_updates;
  bool opponent = false;          ///< place an opponent next to one box (threat distance 1)
  int blocked_cells = 0;          ///< random blocked cells, placed so that everything stays reachable
};

/// True when start, boxes, stands and blocked cells fit on distinct cells of the preset's grid.
bool preset_fits(const GridPreset& preset, int blocked_cells = 0);

/// Places start, boxes and stands on distinct random cells (and the opponent next to a random box). The
/// same options give the same map on every platform. [Limit: preset_fits(preset, blocked_cells)]
Map generate_grid_map(const GenerateOptions& options);

}  // namespace eurosim::grid
