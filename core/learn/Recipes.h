#pragma once
/// Training recipes: everything a preset name sets — features, weights mode, value function, SARSA
/// parameters and snapshot selection. `eurosim train --params NAME` applies one and then only the options
/// the user gave; the thesis's parameter sets stay available by name for reproduction, and the default is
/// the best recipe EuroSim has (docs/learning.md, "Recipes", lists every recipe with its values).
#include <string>
#include <vector>

#include "core/learn/QFunction.h"
#include "core/learn/SarsaTrainer.h"

namespace eurosim::learn {

struct Recipe {
  std::string name;
  std::string source;     ///< where it comes from: a thesis table or the EuroSim experiment behind it
  std::string features;   ///< feature-set spec (parse_feature_set)
  WeightsMode weights = WeightsMode::Single;
  Approximator approximator = Approximator::Linear;
  std::vector<int> hidden = {32, 32};  ///< network layers (neural only)
  SarsaParams params;
  int select_every = 0;   ///< snapshot selection every N episodes (0: keep the last weights)
};

/// Every recipe: the thesis's normal, multi, initial; EuroSim's tuned, stable, stable-neural, geometry.
const std::vector<Recipe>& recipes();

/// The recipe called `name`, or null.
const Recipe* find_recipe(const std::string& name);

/// What plain `eurosim train` trains: the stable linear recipe (Rollout feature, snapshot selection).
inline constexpr const char* kDefaultRecipe = "stable";

/// One line with every value of the recipe: "ActionStates, single weights, linear; alpha 0.1, gamma 0.6,
/// rho 0.05" and whatever else it sets.
std::string describe(const Recipe& r);

/// The training configuration of a recipe (features parsed; episodes, seed and maps left at their defaults).
TrainConfig recipe_config(const Recipe& r);

}  // namespace eurosim::learn
