#pragma once
/// Learning on the real field: SARSA(λ) at the level of GOAP actions, with the match engine as the
/// environment (DESIGN.md, "The real field is the product's stage"). Every episode is a full match on the
/// map against one of the training opponents (static, patrol, random, rival — the rival plays the policy
/// being learnt, as it was at the episode's start); our robot asks the learner for one action at every
/// decision (match::Strategy::External), so the travel times, emergency stops and what the opponent takes
/// are the match's own. The reward of a decision is the change of our Eurobot score until the next one.
///
/// The value function is the one the planner rates with (learn::QFunction: linear or neural, one head per
/// field action type); the features are the field's (goap/FieldFeatures.h). Deterministic: the same map,
/// config and seed give the same parameters bit for bit.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/Features.h"
#include "core/learn/QFunction.h"
#include "core/learn/SarsaTrainer.h"
#include "core/learn/Training.h"
#include "core/match/Match.h"
#include "core/world/Map.h"

namespace eurosim::field {

struct FieldTrainConfig {
  learn::FeatureSet features;                     ///< a field set ("Field", "Field+Opponent")
  learn::WeightsMode weights = learn::WeightsMode::PerAction;
  learn::SarsaParams params;                      ///< α, γ (per decision), ρ, λ, ... as on the grid
  std::string params_name = "field";
  learn::Approximator approximator = learn::Approximator::Linear;
  std::vector<int> hidden = {32, 32};             ///< hidden layers (neural only)
  double output_scale = 10.0;                     ///< Q = output_scale · network output (neural only) [Limit: > 0]
  std::vector<match::OpponentKind> opponents = {match::OpponentKind::Static};  ///< episode e plays opponents[e % n]
  /// Match lengths, in turn after every round of opponents: episode e lasts durations[(e / n) % m] [Units: s]
  /// [Limit: (0, 90]]. Several teach the policy short matches too.
  std::vector<double> durations = {90.0};
  int episodes = 2000;                            ///< [Limit: >= 1]
  std::uint64_t seed = 1;                         ///< exploration and the matches' seeds
  int curve_points = 100;                         ///< learning-curve resolution
  /// Snapshot selection: every `select_every` episodes the greedy policy (the planner with the policy, as
  /// `eurosim sim` plays it) plays `select_matches` matches per training opponent; the best snapshot by mean
  /// score is kept, the latest on ties. 0: the result is the last parameters.
  int select_every = 0;
  int select_matches = 2;
};

/// A field run's result is a grid run's: q, the learning curve (mean match score per bucket), episodes and
/// decisions, divergence and cancellation, and the kept snapshot (selected_pf: its mean greedy match score).
using FieldTrainResult = learn::TrainResult;

/// Trains one policy on `map` (a field map with a robot; patrol needs the map's waypoints).
FieldTrainResult train_field(const Map& map, const FieldTrainConfig& config, learn::TrainProgress progress = {});

/// The policy-file recipe of a field run on `file_map` (the map as the file has it: its hash is recorded),
/// `config.seed` being the run's own seed; learn::make_policy turns it and the result into the file.
learn::PolicyRecipe field_recipe(const FieldTrainConfig& config, const Map& file_map);

/// "field": the default field recipe (α 0.1 on a normalised step, γ 1, ρ 0.1, λ 0.5 accumulating traces).
learn::SarsaParams field_params();

/// Our robot's mean match score over `matches` seeded matches (seeds seed, seed+1, ...) against `opponent`,
/// playing the planner with the policy (match::Strategy::Policy).
double mean_field_score(const Map& map, const learn::QFunction& q, const learn::FeatureSet& features,
                        match::OpponentKind opponent, int matches, std::uint64_t seed, double match_s = 90.0);

}  // namespace eurosim::field
