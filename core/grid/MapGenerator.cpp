#include "core/grid/MapGenerator.h"

#include <algorithm>

#include "core/common/Random.h"
#include "core/world/MapValidation.h"

namespace eurosim::grid {
namespace {

/// A uniformly random unused cell. [Limit: at least one unused cell — checked by generate_grid_map]
Cell random_free_cell(Rng& rng, const GridSpec& g, const std::vector<std::uint8_t>& used) {
  for (;;) {
    const Cell c{static_cast<int>(rng.below(static_cast<std::uint64_t>(g.width_cells))),
                 static_cast<int>(rng.below(static_cast<std::uint64_t>(g.height_cells)))};
    if (!used[static_cast<std::size_t>(c.y) * g.width_cells + c.x]) return c;
  }
}

bool all_reachable(const GridSpec& g) {
  const std::vector<int> d = grid_distances(g, g.start);
  const auto ok = [&](Cell c) { return d[static_cast<std::size_t>(c.y) * g.width_cells + c.x] >= 0; };
  return std::all_of(g.boxes.begin(), g.boxes.end(), ok) && std::all_of(g.stands.begin(), g.stands.end(), ok);
}

}  // namespace

bool preset_fits(const GridPreset& p, int blocked_cells) {
  if (p.width_cells < 1 || p.height_cells < 1 || p.boxes < 0 || p.stands < 1 || blocked_cells < 0) return false;
  const long long cells = static_cast<long long>(p.width_cells) * p.height_cells;
  return 1LL + p.boxes + p.stands + blocked_cells <= cells;
}

std::optional<GridPreset> find_preset(const std::string& name) {
  if (name == "small") return GridPreset{"small", 10, 10, 6, 1};
  if (name == "medium") return GridPreset{"medium", 30, 20, 14, 2};
  if (name == "large") return GridPreset{"large", 60, 40, 50, 7};
  return std::nullopt;
}

Map generate_grid_map(const GenerateOptions& o) {
  Rng rng(o.seed);
  Map map;
  map.kind = MapKind::Grid;
  map.rules = RuleSet::ThesisGrid;
  map.name = o.preset.name + "_seed" + std::to_string(o.seed);
  map.description = "Generated: preset " + o.preset.name + ", seed " + std::to_string(o.seed);
  GridSpec& g = map.grid;
  g.width_cells = o.preset.width_cells;
  g.height_cells = o.preset.height_cells;
  g.time_limit_updates = o.time_limit_updates;
  std::vector<std::uint8_t> used(static_cast<std::size_t>(g.width_cells) * g.height_cells, 0);
  if (!preset_fits(o.preset, o.blocked_cells)) return map;  // callers check preset_fits first
  const auto take = [&](Cell c) {
    used[static_cast<std::size_t>(c.y) * g.width_cells + c.x] = 1;
    return c;
  };
  g.start = take(random_free_cell(rng, g, used));
  for (int i = 0; i < o.preset.stands; ++i) g.stands.push_back(take(random_free_cell(rng, g, used)));
  for (int i = 0; i < o.preset.boxes; ++i) g.boxes.push_back(take(random_free_cell(rng, g, used)));
  // Blocked cells are added one at a time and kept only while everything stays reachable.
  for (int i = 0, tries = 0; i < o.blocked_cells && tries < 50 * o.blocked_cells; ++tries) {
    if (std::count(used.begin(), used.end(), 0) == 0) break;
    const Cell c = random_free_cell(rng, g, used);
    g.blocked.push_back(c);
    if (all_reachable(g)) {
      take(c);
      ++i;
    } else {
      g.blocked.pop_back();
    }
  }
  if (o.opponent && !g.boxes.empty()) {
    // Next to a random box, on a free neighbouring cell when there is one (otherwise on the box itself).
    const Cell box = g.boxes[rng.below(g.boxes.size())];
    Cell spot = box;
    const Cell around[4] = {{box.x + 1, box.y}, {box.x - 1, box.y}, {box.x, box.y + 1}, {box.x, box.y - 1}};
    const std::uint64_t first = rng.below(4);
    for (std::uint64_t k = 0; k < 4; ++k) {
      const Cell n = around[(first + k) % 4];
      if (n.x >= 0 && n.y >= 0 && n.x < g.width_cells && n.y < g.height_cells &&
          !used[static_cast<std::size_t>(n.y) * g.width_cells + n.x]) {
        spot = n;
        break;
      }
    }
    g.opponent = GridOpponent{spot, 1};
  }
  return map;
}

}  // namespace eurosim::grid
