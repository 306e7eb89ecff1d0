#pragma once
/// Mid-game grid states as files (`"format": "eurosim-state", "version": 1`), for `eurosim plan --state`:
/// where the robot is, how long the episode has run, what it carries, which boxes are gone and which
/// stands are closed. Validated against the map like every other input.
#include <optional>
#include <string>

#include "core/common/Diagnostics.h"
#include "core/goap/WorldState.h"
#include "core/world/Map.h"

namespace eurosim::goap {

struct StateLoadResult {
  std::optional<WorldState> state;
  Diagnostics problems;
  bool ok() const { return state.has_value(); }
};

/// `base` is the map's initial state (sizes of the flag vectors); the file overrides what it names.
StateLoadResult parse_grid_state(const std::string& text, const GridSpec& grid, const WorldState& base);
StateLoadResult load_grid_state(const std::string& path, const GridSpec& grid, const WorldState& base);

}  // namespace eurosim::goap
