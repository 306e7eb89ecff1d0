#include "workbench/GridEpisode.h"

#include <algorithm>

#include "core/learn/SarsaTrainer.h"

namespace eurosim::workbench {
namespace {

Vec2 centre(Cell c) { return {c.x + 0.5, c.y + 0.5}; }

}  // namespace

GridEpisode::GridEpisode(const Map& grid_map, const learn::Policy& policy) : map_(grid_map) {
  const grid::GridEnv env(map_.grid, policy.rewards);
  learn::play_greedy(policy.q, env, policy.features, &actions_);
  grid::GridState s = env.initial_state();
  states_.push_back(s);
  for (const grid::GridAction& a : actions_) {
    env.step(s, a);
    states_.push_back(s);
  }
}

Cell GridEpisode::target(std::size_t k) const {
  const grid::GridAction a = actions_.at(k);
  const auto i = static_cast<std::size_t>(a.target);
  return a.kind == grid::GridAction::Kind::PickBox ? map_.grid.boxes.at(i) : map_.grid.stands.at(i);
}

double GridEpisode::final_game_score() const { return game_score(states_.back().outcome); }
double GridEpisode::final_performance() const { return performance(states_.back().outcome); }

void GridEpisode::draw(std::size_t k, const MatchLayers& layers, DrawSink& sink) const {
  const grid::GridState& s = states_.at(std::min(k, states_.size() - 1));
  Map shown = map_;
  shown.grid.boxes.clear();
  for (std::size_t b = 0; b < map_.grid.boxes.size(); ++b) {
    if (b < s.box_available.size() && s.box_available[b]) shown.grid.boxes.push_back(map_.grid.boxes[b]);
  }
  shown.grid.start = s.robot;
  draw_map(shown, sink);
  const Team team = map_.robots.empty() ? Team::Yellow : map_.robots.front().team;
  if (layers.trails) {
    for (std::size_t i = 0; i + 1 <= k && i + 1 < states_.size(); ++i) {
      sink.segment(centre(states_[i].robot), centre(states_[i + 1].robot), DrawRole::Trail, team);
    }
  }
  if (layers.route) {
    for (std::size_t i = k + 1; i < actions_.size(); ++i) sink.segment(centre(target(i - 1)), centre(target(i)), DrawRole::Route, team);
  }
  if (layers.path && k < actions_.size()) {
    sink.segment(centre(s.robot), centre(target(k)), DrawRole::Path, team);
    sink.circle(centre(target(k)), 0.45, DrawRole::Target, Team::Common, false);
  }
}

}  // namespace eurosim::workbench
