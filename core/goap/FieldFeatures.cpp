#include "core/goap/FieldFeatures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::goap {
namespace {

constexpr double kPointScale = 30.0;      // a 4-stand spotlight scores 20, a full cup 14
constexpr double kDurationScale_s = 20.0;
constexpr double kRateScale = 5.0;        // points per second
constexpr double kNearRangeMm = 500.0;
constexpr double kRulesMatchS = 90.0;     // time left is measured against the rules' match: a 30 s match
                                          // starts where a full one has 30 s left

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

FieldFeatureExtractor::FieldFeatureExtractor(const FieldDomain& domain, learn::FeatureSet set)
    : domain_(domain), set_(std::move(set)) {
  const FieldSpec& f = domain.map().field;
  span_ = f.width_mm + f.height_mm;
  on_offer_ = std::max(1.0, domain.points_on_offer(domain.initial_state()));
}

double FieldFeatureExtractor::nearest(Vec2 from, ActionKind k, const std::vector<std::uint8_t>* open) const {
  double best = std::numeric_limits<double>::infinity();
  const auto& ts = domain_.targets(k);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (open != nullptr && !(*open)[i]) continue;
    for (const Vec2& p : ts[i].approach) best = std::min(best, distance(from, p));
  }
  return best;
}

void FieldFeatureExtractor::extract(const WorldState& s, PlanAction a, std::optional<Vec2> opponent, double* out) const {
  using learn::Feature;
  // Step 1. The afterstate: the features describe the situation right after the action.
  WorldState after = s;
  const ActionOutcome o = domain_.apply(after, a);
  const RobotCapabilities& caps = domain_.capabilities();
  const FieldSpec& field = domain_.map().field;
  const Vec2 target = domain_.target_point(s, a);
  const bool green = domain_.robot().team == Team::Green;
  const double held_value = 2.0 * after.carried + (after.carried_bulb ? 3.0 * after.carried : 0.0) + after.carried_popcorn;
  const double match_s = domain_.config().match_s;
  const double to_opponent = opponent ? distance(target, *opponent) : std::numeric_limits<double>::infinity();
  const auto dist = [&](double d) { return std::isfinite(d) ? clamp01(d / span_) : 1.0; };
  // Step 2. Each feature of the set.
  for (int i = 0; i < set_.size(); ++i) {
    double v = 0.0;
    switch (set_.features[static_cast<std::size_t>(i)]) {
      case Feature::FieldPoints: v = clamp01(o.reward / kPointScale); break;
      case Feature::FieldDuration: v = clamp01(o.duration / kDurationScale_s); break;
      case Feature::FieldPointRate: v = o.duration > 0 ? clamp01(o.reward / o.duration / kRateScale) : 0.0; break;
      case Feature::FieldTimeLeft: v = clamp01((match_s - after.time) / kRulesMatchS); break;
      case Feature::FieldHeldStands: v = clamp01(static_cast<double>(after.carried) / caps.stand_capacity); break;
      case Feature::FieldHeldBulb: v = after.carried_bulb > 0 ? 1.0 : 0.0; break;
      case Feature::FieldHeldPopcorn:
        v = after.carried_cups > 0 ? clamp01(static_cast<double>(after.carried_popcorn) / caps.cup_capacity_popcorn) : 0.0;
        break;
      case Feature::FieldHeldValue: v = clamp01(held_value / kPointScale); break;
      case Feature::FieldOnOffer: v = clamp01(domain_.points_on_offer(after) / on_offer_); break;
      case Feature::FieldNearestStand: v = dist(nearest(after.robot, ActionKind::PickStand, &after.box_available)); break;
      case Feature::FieldNearestBuild: v = dist(nearest(after.robot, ActionKind::BuildSpotlight, nullptr)); break;
      case Feature::FieldNearestOutlet:
        v = dist(std::min(nearest(after.robot, ActionKind::DeliverCup, &after.depot_open),
                          nearest(after.robot, ActionKind::EmptyPopcorn, nullptr)));
        break;
      case Feature::FieldTargetX: v = clamp01((green ? field.width_mm - target.x : target.x) / field.width_mm); break;
      case Feature::FieldTargetY: v = clamp01(target.y / field.height_mm); break;
      case Feature::FieldCupPotential: {
        if (after.carried_cups == 0) break;
        int popcorn = after.carried_popcorn;
        for (int m : after.machine_popcorn) popcorn += m;
        v = clamp01(std::min(popcorn, caps.cup_capacity_popcorn) / kPointScale);
        break;
      }
      case Feature::FieldStackPotential: {
        const bool bulb = after.carried_bulb > 0 || std::count(after.bulb_available.begin(), after.bulb_available.end(), 1) > 0;
        v = clamp01((bulb ? 5.0 : 2.0) * after.carried / kPointScale);
        break;
      }
      case Feature::FieldOpponentToTarget: v = dist(to_opponent); break;
      case Feature::FieldOpponentNear: v = std::isfinite(to_opponent) ? clamp01(to_opponent / kNearRangeMm) : 1.0; break;
      default: break;  // grid features are never in a field set
    }
    out[i] = v;
  }
}

}  // namespace eurosim::goap
