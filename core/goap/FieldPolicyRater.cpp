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

grid::GridAction FieldPolicyRater::head_action(PlanAction a) {
  // Only the action's type selects the head of a per-action policy.
  return {a.kind == ActionKind::PickBox ? grid::GridAction::Kind::PickBox : grid::GridAction::Kind::Deliver, 0};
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
    case Feature::GreedyRollout: return rollout(s, a);
    case Feature::NearestGap: {
      // As on the grid: how much longer than the quickest rated action of the same kind, over the span.
      std::vector<PlanAction> c;
      domain_.candidates(s, c);
      double quickest = std::numeric_limits<double>::infinity();
      for (const PlanAction x : c) {
        if (rated(x) && (x.kind == ActionKind::PickBox) == pick) quickest = std::min(quickest, domain_.duration(s, x));
      }
      const double extra = std::isfinite(quickest) ? domain_.duration(s, a) - quickest : 0.0;
      return std::clamp(extra * domain_.robot().max_speed_mm_s / span, 0.0, 1.0);
    }
    case Feature::BoxesNearTarget: {
      int near = 0;
      for (int b = 0; b < domain_.box_count(); ++b) {
        if (!s.box_available[static_cast<std::size_t>(b)] || (pick && b == a.target)) continue;
        if (distance(t, domain_.box_position(b)) <= span / 10.0) ++near;
      }
      return std::min(1.0, static_cast<double>(near) / capacity);
    }
    case Feature::DistanceToStand: {
      double best = span;
      for (int d = 0; d < domain_.building_depots(); ++d) {
        if (!s.depot_open[static_cast<std::size_t>(d)] || (!pick && d == a.target)) continue;
        best = std::min(best, distance(t, domain_.target_point({ActionKind::DeliverGoods, d})));
      }
      return std::min(1.0, best / span);
    }
  }
  return 0.0;
}

double FieldPolicyRater::rollout(const WorldState& s, PlanAction a) const {
  // As on the grid: the action, then the nearest-first greedy completion (the quickest box while there is
  // room and a box, else the quickest building area), within the match; its points over what the stands
  // still on the table and carried could score at most (2 each).
  WorldState t = s;
  double points = domain_.apply(t, a).reward;
  const int capacity = domain_.config().stand_capacity;
  std::vector<PlanAction> c;
  for (int guard = 0; guard < 2 * (domain_.box_count() + domain_.building_depots()) + 2; ++guard) {
    domain_.candidates(t, c);
    const bool boxes = std::any_of(c.begin(), c.end(), [](PlanAction x) { return x.kind == ActionKind::PickBox; });
    const bool deliver = t.carried > 0 && (t.carried >= capacity || !boxes);
    PlanAction best{};
    double best_d = std::numeric_limits<double>::infinity();
    for (const PlanAction x : c) {
      const bool wanted = deliver ? x.kind == ActionKind::DeliverGoods && x.target < domain_.building_depots()
                                  : x.kind == ActionKind::PickBox;
      const double d = wanted ? domain_.duration(t, x) : best_d;
      if (d < best_d) {
        best = x;
        best_d = d;
      }
    }
    if (!std::isfinite(best_d) || t.time + best_d > domain_.config().match_s) break;
    points += domain_.apply(t, best).reward;
  }
  const double on_table = static_cast<double>(std::count(s.box_available.begin(), s.box_available.end(), std::uint8_t{1}));
  return std::clamp(points / std::max(1.0, 2.0 * (on_table + s.carried)), 0.0, 1.0);
}

void FieldPolicyRater::extract(const WorldState& s, PlanAction a, double* out) const {
  for (int i = 0; i < features_.size(); ++i) out[i] = value(features_.features[static_cast<std::size_t>(i)], s, a);
}

double FieldPolicyRater::q(const WorldState& s, PlanAction a) const {
  if (!rated(a)) return std::numeric_limits<double>::quiet_NaN();
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  return q_.value(head_action(a), f);
}

void FieldPolicyRater::terms(const WorldState& s, PlanAction a, double& bias, std::vector<Term>& out) const {
  out.clear();
  if (!rated(a)) {
    bias = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  double f[learn::kMaxFeatures];
  extract(s, a, f);
  double w[learn::kMaxFeatures];
  bias = q_.attribution(head_action(a), f, w);
  for (int i = 0; i < features_.size(); ++i) {
    out.push_back({learn::to_string(features_.features[static_cast<std::size_t>(i)]), f[i], w[i], w[i] * f[i]});
  }
}

}  // namespace eurosim::goap
