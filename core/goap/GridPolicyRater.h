#pragma once
/// A trained linear policy rating grid actions: Q(s, a) = w0 + Σ wi·Fi(s, a) with the policy's features.
#include "goap/GridDomain.h"
#include "goap/Planner.h"
#include "learn/Features.h"
#include "learn/LinearQ.h"

namespace eurosim::goap {

class GridPolicyRater final : public ActionRater {
 public:
  GridPolicyRater(const GridDomain& domain, const learn::LinearQ& q, const learn::FeatureSet& features)
      : domain_(domain), q_(q), fx_(domain.env(), features) {}

  double q(const WorldState& s, PlanAction a) const override;
  void terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const override;

 private:
  const GridDomain& domain_;
  const learn::LinearQ& q_;
  learn::FeatureExtractor fx_;
};

}  // namespace eurosim::goap
