#include "core/goap/GridPolicyRater.h"

namespace eurosim::goap {

double GridPolicyRater::q(const WorldState& s, PlanAction a) const {
  double f[learn::kMaxFeatures];
  const grid::GridAction ga = GridDomain::to_grid(a);
  fx_.extract(domain_.to_grid(s), ga, f);
  return q_.value(ga, f);
}

void GridPolicyRater::terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const {
  double f[learn::kMaxFeatures];
  const grid::GridAction ga = GridDomain::to_grid(a);
  fx_.extract(domain_.to_grid(s), ga, f);
  double w[learn::kMaxFeatures];
  bias = q_.attribution(ga, f, w);
  out.clear();
  for (int i = 0; i < fx_.size(); ++i) {
    const double wi = w[i];
    out.push_back({learn::to_string(fx_.set().features[static_cast<std::size_t>(i)]), f[i], wi, wi * f[i]});
  }
}

}  // namespace eurosim::goap
