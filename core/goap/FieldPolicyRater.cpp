#include "goap/FieldPolicyRater.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::goap {
namespace {

constexpr double kThreatDistanceMm = 400.0;   // the grid's threat distance of one cell, at field scale
constexpr double kDynamicThreatRangeMm = 500.0;

}  // namespace

bool FieldPolicyRater::rated(PlanAction a) const {
  return a.kind == ActionKind::PickBox || (a.kind == ActionKind::DeliverGoods && a.target < domain_.building_depots());
}

const Eigen::VectorXd& FieldPolicyRater::weights(PlanAction a) const {
  const std::size_t type = a.kind == ActionKind::PickBox ? 0 : 1;
  return q_.weights()[q_.mode() == learn::WeightsMode::Single ? 0 : type];
}

double FieldPolicyRater::nearest_box(const WorldState& s, PlanAction a, int rank) const {
  const Vec2 target = domain_.target_point(a);
  const FieldSpec& f = domain_.map().field;
  std::vector<double> d;
  for (int b = 0; b < domain_.box_count(); ++b) {
    if (!s.box_available[static_cast<std::size_t>(b)] || (a.kind == ActionKind::PickBox && b == a.target)) continue;
    d.push_back(distance(target, domain_.box_position(b)));
  }
  if (static_cast<int>(d.size()) < rank) return 1.0;
  std::nth_element(d.begin(), d.begin() + (rank - 1), d.end());
  return std::min(1.0, d[static_cast<std::size_t>(rank - 1)] / (f.width_mm + f.height_mm));
}

double FieldPolicyRater::value(learn::Feature f, const WorldState& s, PlanAction a) const {
  using learn::Feature;
  const FieldSpec& field = domain_.map().field;
  const double span = field.width_mm + field.height_mm;
  const Vec2 t = domain_.target_point(a);
  const bool pick = a.kind == ActionKind::PickBox;
  const int capacity = domain_.config().stand_capacity;
  const double total = std::max(1, domain_.box_count());
  const double available = static_cast<double>(std::count(s.box_available.begin(), s.box_available.end(), std::uint8_t{1}));
  const double towers_max = std::ceil(total / capacity);
  const double after = s.time + domain_.duration(s, a);
  const auto opponent = domain_.map().opponent;
  const double opp_to_target = opponent ? distance(t, opponent->start.position_mm) : span;
  switch (f) {
    case Feature::PosNorth: return std::clamp(t.y / field.height_mm, 0.0, 1.0);
    case Feature::PosWest: return std::clamp(t.x / field.width_mm, 0.0, 1.0);
    case Feature::PosEast: return std::clamp((field.width_mm - t.x) / field.width_mm, 0.0, 1.0);
    case Feature::PosSouth: return std::clamp((field.height_mm - t.y) / field.height_mm, 0.0, 1.0);
    case Feature::BoxesCarrying: return pick ? std::min(1.0, (s.carried + 1.0) / capacity) : 0.0;
    case Feature::AvailableBoxes: return (available - (pick ? 1.0 : 0.0)) / total;
    case Feature::TowersBuilt:
      return std::min(1.0, std::ceil((s.delivered + (pick ? 0.0 : s.carried)) / static_cast<double>(capacity)) / towers_max);
    case Feature::TimeActionComplete:
      return std::min(1.0, domain_.duration(s, a) * domain_.robot().max_speed_mm_s / span);
    case Feature::DistanceToBox1: return nearest_box(s, a, 1);
    case Feature::DistanceToBox2: return nearest_box(s, a, 2);
    case Feature::DistanceToBox3: return nearest_box(s, a, 3);
    case Feature::TimeLeft: return std::clamp((domain_.config().match_s - after) / domain_.config().match_s, 0.0, 1.0);
    case Feature::TimeFromBeginning: return std::clamp(after / domain_.config().match_s, 0.0, 1.0);
    case Feature::DistanceToOpponent:
      return opponent ? std::min(1.0, distance(s.robot, opponent->start.position_mm) / span) : 1.0;
    case Feature::OpponentToTarget: return std::min(1.0, opp_to_target / span);
    case Feature::StaticThreat: return pick && opponent && opp_to_target <= kThreatDistanceMm ? 1.0 : 0.0;
    case Feature::DynamicThreat: return opponent ? std::min(opp_to_target, kDynamicThreatRangeMm) / kDynamicThreatRangeMm : 1.0;
  }
  return 0.0;
}

void FieldPolicyRater::extract(const WorldState& s, PlanAction a, double* out) const {
  for (int i = 0; i < features_.size(); ++i) out[i] = value(features_.features[static_cast<std::size_t>(i)], s, a);
}

double FieldPolicyRater::q(const WorldState& s, PlanAction a) const {
  if (!rated(a)) return std::numeric_limits<double>::quiet_NaN();
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  const Eigen::VectorXd& w = weights(a);
  double v = w[0];
  for (int i = 0; i < features_.size(); ++i) v += w[i + 1] * f[i];
  return v;
}

void FieldPolicyRater::terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const {
  out.clear();
  if (!rated(a)) {
    bias = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  const Eigen::VectorXd& w = weights(a);
  bias = w[0];
  for (int i = 0; i < features_.size(); ++i) {
    out.push_back({learn::to_string(features_.features[static_cast<std::size_t>(i)]), f[i], w[i + 1], w[i + 1] * f[i]});
  }
}

}  // namespace eurosim::goap
