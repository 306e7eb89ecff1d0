#pragma once
// A small trained policy for tests that need Q-values on the field: per-action weights on
// ActionStates+Time+StaticThreat, trained briefly on a generated Medium grid map.
#include <string>

#include "core/common/Random.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/SarsaTrainer.h"

namespace eurosim::test {

inline learn::FeatureSet quick_policy_features() {
  std::string error;
  return *learn::parse_feature_set("ActionStates+Time+StaticThreat", error);
}

inline learn::TrainResult train_quick_policy(int episodes) {
  const Map grid_map = grid::generate_grid_map({*grid::find_preset("medium"), 1, std::nullopt, false, 0});
  learn::TrainConfig c;
  c.features = quick_policy_features();
  c.params = *learn::find_params_preset("tuned");
  c.weights = learn::WeightsMode::PerAction;
  c.episodes = episodes;
  return learn::train_sarsa({{"m", "", grid_map.grid}}, c);
}

/// A field policy (Field+Opponent, one head per field action type) with fixed pseudo-random weights: for
/// tests that need finite Q-values on the field without training.
inline learn::FeatureSet field_policy_features() {
  std::string error;
  return *learn::parse_feature_set("Field+Opponent", error);
}

inline const learn::QFunction& field_test_policy() {
  static const learn::QFunction q = [] {
    learn::QFunction f(field_policy_features().size(), learn::WeightsMode::PerAction, learn::kFieldActionTypes);
    Rng rng(7);
    for (Eigen::VectorXd& w : f.parameters()) {
      for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = 20.0 * rng.uniform() - 10.0;
    }
    return f;
  }();
  return q;
}

}  // namespace eurosim::test
