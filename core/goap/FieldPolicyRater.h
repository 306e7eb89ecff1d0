#pragma once
/// A policy trained on grid maps rating actions on the 2015 field. The features are computed from the
/// field's decision state in the same [0, 1] ranges as on the grid (see docs/planner.md for what carries
/// over); PickBox and stand deliveries are rated, the actions the grid never had (PickPopcorn, cup
/// deliveries, FlipClapper) are not: their Q is NaN and the policy search tries them last.
#include "goap/FieldDomain.h"
#include "goap/Planner.h"
#include "learn/Features.h"
#include "learn/QFunction.h"

namespace eurosim::goap {

class FieldPolicyRater final : public ActionRater {
 public:
  FieldPolicyRater(const FieldDomain& domain, const learn::QFunction& q, learn::FeatureSet features)
      : domain_(domain), q_(q), features_(std::move(features)) {}

  double q(const WorldState& s, PlanAction a) const override;
  void terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const override;

  /// True for the actions a grid-trained policy can rate.
  bool rated(PlanAction a) const;
  /// Writes F(s, a) for a rated action.
  void extract(const WorldState& s, PlanAction a, double* out) const;

 private:
  double value(learn::Feature f, const WorldState& s, PlanAction a) const;
  double nearest_box(const WorldState& s, PlanAction a, int rank) const;
  double rollout(const WorldState& s, PlanAction a) const;
  static grid::GridAction head_action(PlanAction a);

  const FieldDomain& domain_;
  const learn::QFunction& q_;
  learn::FeatureSet features_;
};

}  // namespace eurosim::goap
