#pragma once
/// A trained policy rating grid actions with its features: Q(s, a) of the linear function or the network;
/// terms explain it by feature (weights, or gradient × input for the network).
#include "core/goap/GridDomain.h"
#include "core/goap/Planner.h"
#include "core/learn/Features.h"
#include "core/learn/QFunction.h"

namespace eurosim::goap {

class GridPolicyRater final : public ActionRater {
 public:
  GridPolicyRater(const GridDomain& domain, const learn::QFunction& q, const learn::FeatureSet& features)
      : domain_(domain), q_(q), fx_(domain.env(), features) {}

  double q(const WorldState& s, PlanAction a) const override;
  void terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const override;

 private:
  const GridDomain& domain_;
  const learn::QFunction& q_;
  learn::FeatureExtractor fx_;
};

}  // namespace eurosim::goap
