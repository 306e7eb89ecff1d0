#include "core/grid/GridEnv.h"

#include <algorithm>
#include <cstdlib>

#include "core/world/MapValidation.h"

namespace eurosim::grid {

GridEnv::GridEnv(const GridSpec& grid, GridRewardConfig rewards) : grid_(grid), rewards_(rewards) {
  // Distances are symmetric on a 4-connected grid, so one field per target serves every start cell.
  for (Cell b : grid_.boxes) box_dist_.push_back(grid_distances(grid_, b));
  for (Cell s : grid_.stands) stand_dist_.push_back(grid_distances(grid_, s));
  threatened_.assign(grid_.boxes.size(), 0);
  if (grid_.opponent) {
    for (std::size_t i = 0; i < grid_.boxes.size(); ++i) {
      const Cell b = grid_.boxes[i];
      const int d = std::abs(b.x - grid_.opponent->cell.x) + std::abs(b.y - grid_.opponent->cell.y);
      threatened_[i] = d <= grid_.opponent->threat_distance_cells ? 1 : 0;
    }
  }
}

GridState GridEnv::initial_state() const {
  GridState s;
  reset(s);
  return s;
}

void GridEnv::reset(GridState& s) const {
  // Every member back to its default, the two vectors keeping their storage.
  std::vector<std::uint8_t> boxes = std::move(s.box_available);
  std::vector<std::uint8_t> stands = std::move(s.stand_open);
  s = GridState{};
  s.robot = grid_.start;
  s.box_available = std::move(boxes);
  s.stand_open = std::move(stands);
  s.box_available.assign(grid_.boxes.size(), 1);
  s.stand_open.assign(grid_.stands.size(), 1);
  s.carried = grid_.carried_boxes;
}

void GridEnv::legal_actions(const GridState& s, std::vector<GridAction>& out) const {
  out.clear();
  if (s.crashed || s.timed_out) return;
  if (grid_.time_limit_updates && s.updates >= *grid_.time_limit_updates) return;
  // Written without a branch per box (whether a box is still there is hard to predict): every candidate
  // is stored, and the count moves on past the legal ones only.
  out.resize(s.box_available.size() + s.stand_open.size());
  std::size_t n = 0;
  if (s.carried < grid_.capacity) {
    for (std::size_t b = 0; b < s.box_available.size(); ++b) {
      out[n] = {GridAction::Kind::PickBox, static_cast<int>(b)};
      n += s.box_available[b] != 0;
    }
  }
  if (s.carried > 0) {
    for (std::size_t t = 0; t < s.stand_open.size(); ++t) {
      out[n] = {GridAction::Kind::Deliver, static_cast<int>(t)};
      n += s.stand_open[t] != 0;
    }
  }
  out.resize(n);
}

bool GridEnv::is_terminal(const GridState& s) const {
  if (s.crashed || s.timed_out) return true;
  if (grid_.time_limit_updates && s.updates >= *grid_.time_limit_updates) return true;
  const bool can_pick = s.carried < grid_.capacity &&
                        std::any_of(s.box_available.begin(), s.box_available.end(), [](std::uint8_t v) { return v; });
  const bool can_deliver =
      s.carried > 0 && std::any_of(s.stand_open.begin(), s.stand_open.end(), [](std::uint8_t v) { return v; });
  return !can_pick && !can_deliver;
}

bool GridEnv::is_threatened(int box) const { return threatened_[static_cast<std::size_t>(box)] != 0; }

StepResult GridEnv::step(GridState& s, GridAction a) const {
  StepResult r;
  const double pf_before = performance(s.outcome);
  const int full = duration(s, a);
  // Step 1. Time: an action that would pass the limit uses up what is left and ends the episode undone.
  if (grid_.time_limit_updates && s.updates + full > *grid_.time_limit_updates) {
    r.duration = *grid_.time_limit_updates - s.updates;
    s.updates += r.duration;
    s.outcome.updates = s.updates;
    s.timed_out = true;
    r.reward = performance(s.outcome) - pf_before;
    r.done = true;
    return r;
  }
  r.duration = full;
  s.updates += full;
  s.outcome.updates = s.updates;
  double extra = 0.0;
  // Step 2. The action's effect.
  if (a.kind == GridAction::Kind::PickBox) {
    s.robot = grid_.boxes[static_cast<std::size_t>(a.target)];
    if (is_threatened(a.target)) {
      s.crashed = true;
      extra = rewards_.crash_penalty;
    } else {
      s.box_available[static_cast<std::size_t>(a.target)] = 0;
      ++s.carried;
      ++s.outcome.picked;
    }
  } else {
    s.robot = grid_.stands[static_cast<std::size_t>(a.target)];
    s.stand_open[static_cast<std::size_t>(a.target)] = 0;
    if (s.carried == grid_.capacity) extra = rewards_.full_stand_bonus;
    s.outcome.delivered += s.carried;
    s.carried = 0;
  }
  // Step 3. Reward = change of Pf plus the variant's penalty or bonus.
  r.reward = performance(s.outcome) - pf_before + extra;
  r.done = is_terminal(s);
  return r;
}

}  // namespace eurosim::grid
