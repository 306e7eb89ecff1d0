#include "core/learn/Recipes.h"

#include <cassert>

#include "core/common/JsonReader.h"

namespace eurosim::learn {
namespace {

Recipe make(std::string name, std::string source, std::string features, WeightsMode weights, SarsaParams params,
            int select_every = 0) {
  Recipe r;
  r.name = std::move(name);
  r.source = std::move(source);
  r.features = std::move(features);
  r.weights = weights;
  r.params = params;
  r.select_every = select_every;
  return r;
}

std::vector<Recipe> all_recipes() {
  std::vector<Recipe> out;
  // The thesis (table 5.2, section 5.3.1): its feature extractor and parameter sets.
  out.push_back(make("normal", "thesis table 5.2, single weight vector", "ActionStates", WeightsMode::Single,
                     {0.1, 0.6, 0.05, 0.0}));
  out.push_back(make("multi", "thesis table 5.2, one weight vector per action", "ActionStates", WeightsMode::PerAction,
                     {0.3, 0.6, 0.05, 0.0}));
  out.push_back(make("initial", "thesis section 5.3.1", "ActionStates", WeightsMode::Single, {0.7, 0.3, 0.2, 0.0}));
  // EuroSim's. A far-sighted discount and a small step, which per-action weights need to learn to fill the
  // robot before delivering (docs/results/policy-table.md).
  out.push_back(make("tuned", "EuroSim, docs/results/policy-table.md", "ActionStates", WeightsMode::PerAction,
                     {0.02, 0.99, 0.1, 0.0}));
  // The stabilised recipes (docs/experiments/stability): undiscounted episodes (the score is what counts),
  // a step normalised by the gradient's norm for the linear function, a clipped TD error for the network,
  // snapshot selection, the Rollout feature.
  SarsaParams stable{0.3, 1.0, 0.1, 0.0};
  stable.normalised_step = true;
  out.push_back(make("stable", "EuroSim, docs/experiments/stability; the default", "ActionStates+Rollout",
                     WeightsMode::PerAction, stable, 250));
  SarsaParams neural{0.03, 1.0, 0.1, 0.0};
  neural.delta_clip = 1.0;
  Recipe n = make("stable-neural", "EuroSim, docs/experiments/stability", "ActionStates+Rollout",
                  WeightsMode::PerAction, neural, 250);
  n.approximator = Approximator::Neural;
  out.push_back(std::move(n));
  // Without the Rollout feature: position-free geometry, to be trained on many maps (docs/experiments/ablation).
  out.push_back(make("geometry", "EuroSim, docs/experiments/ablation; no Rollout feature",
                     "NoPosition+Stand+Gap+Density", WeightsMode::PerAction, stable, 100));
  return out;
}

}  // namespace

const std::vector<Recipe>& recipes() {
  static const std::vector<Recipe> all = all_recipes();
  return all;
}

const Recipe* find_recipe(const std::string& name) {
  for (const Recipe& r : recipes()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::string describe(const Recipe& r) {
  std::string out = r.features + ", " + (r.weights == WeightsMode::Single ? "single weights" : "per-action weights") + ", ";
  if (r.approximator == Approximator::Neural) {
    std::string layers;
    for (const int h : r.hidden) layers += (layers.empty() ? "" : "x") + std::to_string(h);
    out += "neural " + layers;
  } else {
    out += "linear";
  }
  const SarsaParams& p = r.params;
  out += "; alpha " + format_number(p.alpha) + (p.normalised_step ? " (normalised step)" : "") + ", gamma " +
         format_number(p.gamma) + ", rho " + format_number(p.rho);
  if (p.alpha_decay > 0) out += ", alpha decay " + format_number(p.alpha_decay);
  if (p.lambda > 0) out += ", lambda " + format_number(p.lambda) + " " + to_string(p.traces);
  if (p.rho_decay > 0) out += ", rho decay " + format_number(p.rho_decay);
  if (p.delta_clip > 0) out += ", TD error clipped to +-" + format_number(p.delta_clip);
  if (r.select_every > 0) out += "; best snapshot every " + std::to_string(r.select_every) + " episodes";
  return out;
}

TrainConfig recipe_config(const Recipe& r) {
  TrainConfig c;
  std::string error;
  const std::optional<FeatureSet> features = parse_feature_set(r.features, error);
  assert(features && "recipes name valid feature sets");
  c.features = *features;
  c.weights = r.weights;
  c.approximator = r.approximator;
  c.hidden = r.hidden;
  c.params = r.params;
  c.params_name = r.name;
  c.select_every = r.select_every;
  return c;
}

}  // namespace eurosim::learn
