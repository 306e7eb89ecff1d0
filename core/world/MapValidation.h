#pragma once
/// Semantic checks of a structurally valid map: geometry inside the field, nothing inside obstacles,
/// unique ids, reachable starts. Shared by the loader, `eurosim map check` and the GUI editor's live
/// validation, so that all three print the same messages.
#include "core/common/Diagnostics.h"
#include "core/world/Map.h"

namespace eurosim {

/// Appends every semantic problem of `map` to `out`, with the JSON path of the offending entry. A field map
/// over a complexity limit (MapLimits.h) gets only those problems: the other checks are bounded by them.
void validate_map(const Map& map, Diagnostics& out);

/// Grid maps: distance in moves from `from` to every cell (row-major, -1 = unreachable), 4-connected,
/// avoiding blocked cells.
std::vector<int> grid_distances(const GridSpec& grid, Cell from);

}  // namespace eurosim
