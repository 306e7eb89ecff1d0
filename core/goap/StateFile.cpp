#include "core/goap/StateFile.h"

#include <algorithm>

#include "core/common/JsonReader.h"

namespace eurosim::goap {
namespace {

void indices(JsonReader& r, const Json& root, const char* key, std::vector<std::uint8_t>& flags) {
  const Json* list = JsonReader::optional(root, key);
  if (list == nullptr || !r.array(*list, key)) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    if (auto v = r.integer((*list)[i], index_path(key, i), 0, static_cast<int>(flags.size()) - 1)) {
      flags[static_cast<std::size_t>(*v)] = 0;
    }
  }
}

}  // namespace

StateLoadResult parse_grid_state(const std::string& text, const GridSpec& grid, const WorldState& base) {
  StateLoadResult result;
  std::optional<Json> root = parse_json_strict(text, result.problems);
  if (!root) return result;
  JsonReader r(result.problems);
  if (!r.object(*root, "", {"format", "version", "robot_cell", "updates", "carried", "picked", "delivered",
                            "boxes_taken", "stands_closed"}) ||
      !r.header(*root, "eurosim-state", 1, "state")) {
    return result;
  }
  WorldState s = base;
  if (const Json* c = JsonReader::optional(*root, "robot_cell")) {
    if (!c->is_array() || c->size() != 2) {
      r.error("robot_cell", "expected a cell [x, y], got " + describe_json(*c));
    } else {
      const auto x = r.integer((*c)[0], "robot_cell[0]", 0, grid.width_cells - 1);
      const auto y = r.integer((*c)[1], "robot_cell[1]", 0, grid.height_cells - 1);
      if (x && y) {
        s.robot = {static_cast<double>(*x), static_cast<double>(*y)};
        for (Cell b : grid.blocked) {
          if (b.x == *x && b.y == *y) r.error("robot_cell", "the robot cannot stand on a blocked cell");
        }
      }
    }
  }
  const int limit = grid.time_limit_updates.value_or(1000000);
  if (const Json* u = JsonReader::optional(*root, "updates")) s.time = r.integer(*u, "updates", 0, limit).value_or(0);
  if (const Json* c = JsonReader::optional(*root, "carried")) s.carried = r.integer(*c, "carried", 0, grid.capacity).value_or(0);
  indices(r, *root, "boxes_taken", s.box_available);
  indices(r, *root, "stands_closed", s.depot_open);
  const int taken = static_cast<int>(std::count(s.box_available.begin(), s.box_available.end(), std::uint8_t{0}));
  if (const Json* p = JsonReader::optional(*root, "picked")) s.picked = r.integer(*p, "picked", 0, taken).value_or(0);
  if (const Json* d = JsonReader::optional(*root, "delivered")) {
    s.delivered = r.integer(*d, "delivered", 0, s.picked + grid.carried_boxes).value_or(0);
  }
  if (result.problems.empty()) {
    s.location = -1;
    s.score = 30.0 * s.delivered + 10.0 * s.picked - 0.5 * s.time;
    result.state = s;
  }
  return result;
}

StateLoadResult load_grid_state(const std::string& path, const GridSpec& grid, const WorldState& base) {
  StateLoadResult failed;
  const std::optional<std::string> text = read_input_file(path, failed.problems, kMaxStateFileBytes);
  return text ? parse_grid_state(*text, grid, base) : failed;
}

}  // namespace eurosim::goap
