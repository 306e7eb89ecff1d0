#include "core/goap/FieldPolicyRater.h"

#include <cassert>

namespace eurosim::goap {

std::string field_policy_problem(const learn::FeatureSet& features, const learn::QFunction& q) {
  std::string heads;
  for (const char* h : learn::kFieldHeadNames) heads += std::string(heads.empty() ? "" : ", ") + h;
  if (!learn::is_field_set(features)) {
    return "features \"" + features.name + "\" are grid features: a field policy needs field features (Field, " +
           "Field+Opponent) and a value for every field action type (" + heads +
           "); train one on the field with `eurosim train --map maps/eurobot2015.json`";
  }
  if (q.types() != learn::kFieldActionTypes || q.features() != features.size()) {
    return "the value function has " + std::to_string(q.types()) + " action types and " + std::to_string(q.features()) +
           " features; a field policy needs " + std::to_string(learn::kFieldActionTypes) + " (" + heads + ") and " +
           std::to_string(features.size());
  }
  return "";
}

FieldPolicyRater::FieldPolicyRater(const FieldDomain& domain, const learn::QFunction& q, learn::FeatureSet features)
    : q_(q), fx_(domain, std::move(features)) {
  assert(field_policy_problem(fx_.set(), q_).empty());
}

double FieldPolicyRater::q(const WorldState& s, PlanAction a) const {
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  return q_.value(field_kind_index(a.kind), f);
}

void FieldPolicyRater::terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const {
  out.clear();
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  double w[learn::kMaxFeatures];
  bias = q_.attribution(field_kind_index(a.kind), f, w);
  const auto& set = fx_.set().features;
  for (std::size_t i = 0; i < set.size(); ++i) out.push_back({learn::to_string(set[i]), f[i], w[i], w[i] * f[i]});
}

}  // namespace eurosim::goap
