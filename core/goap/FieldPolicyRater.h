#pragma once
/// A field policy rating the field's actions: Q(s, a) from the field features (goap/FieldFeatures.h) and the
/// head of the action's type, so every candidate of every type has a finite value. Grid policies are not
/// field policies: `field_policy_problem` says why, for the boundaries (CLI, workbench) to reject them.
#include <optional>
#include <string>

#include "core/goap/FieldDomain.h"
#include "core/goap/FieldFeatures.h"
#include "core/goap/Planner.h"
#include "core/learn/QFunction.h"

namespace eurosim::goap {

/// Empty when `q` with `features` can rate every field action; else what is missing, e.g. "features
/// \"ActionStates\" are grid features: a field policy needs field features (Field...) and a head for every
/// field action type (pick_stand, ..., climb)".
std::string field_policy_problem(const learn::FeatureSet& features, const learn::QFunction& q);

class FieldPolicyRater final : public ActionRater {
 public:
  /// `q` with `features` must be a field policy (field_policy_problem empty).
  FieldPolicyRater(const FieldDomain& domain, const learn::QFunction& q, learn::FeatureSet features);

  double q(const WorldState& s, PlanAction a) const override;
  void terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const override;

  /// Where the opponent is (the match sets it before every plan); none: the features' "no opponent" value.
  void set_opponent(std::optional<Vec2> p) { opponent_ = p; }
  /// Writes F(s, a) (features().size() values).
  void extract(const WorldState& s, PlanAction a, double* out) const { fx_.extract(s, a, opponent_, out); }
  const FieldFeatureExtractor& extractor() const { return fx_; }

 private:
  const learn::QFunction& q_;
  FieldFeatureExtractor fx_;
  std::optional<Vec2> opponent_;
};

}  // namespace eurosim::goap
