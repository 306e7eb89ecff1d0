#include "core/goap/FieldDomain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::goap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kStandPoints = 2;
constexpr int kSpotlightPointsPerStand = 3;
constexpr int kClapperboardPoints = 5;
constexpr int kCarpetPoints = 4 * 2 + 4;  // 4 steps of 2, and the bonus for a fully covered walkway
constexpr int kClimbPoints = 15;
constexpr double kSlotSpacingMm = 120.0;  // between two loads set down in one zone (a stand is 60 mm wide)
constexpr double kSlotMarginMm = 35.0;    // a load's centre stays this far inside its zone
constexpr std::size_t kMaxSlots = 6;
constexpr double kFootClearanceMm = 20.0;  // between the robot and the stairs when it lays a carpet

/// Time to cover `d` from rest to rest with speed limit `v` and acceleration `a` (trapezoid or triangle).
double profile_time(double d, double v, double a) {
  if (d <= 0.0) return 0.0;
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

double wrap_angle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

Vec2 zone_point(const Zone& z, const FieldSpec& f, double margin) {
  const Rect b = bounds(z.shapes.front());
  const Vec2 c{(b.min.x + b.max.x) / 2.0, (b.min.y + b.max.y) / 2.0};
  return {std::clamp(c.x, margin, f.width_mm - margin), std::clamp(c.y, margin, f.height_mm - margin)};
}

std::size_t count_set(const std::vector<std::uint8_t>& v) {
  return static_cast<std::size_t>(std::count(v.begin(), v.end(), std::uint8_t{1}));
}

bool sets_down(ActionKind k) {
  return k == ActionKind::BuildSpotlight || k == ActionKind::DeliverCup || k == ActionKind::EmptyPopcorn;
}

}  // namespace

double FieldPlanningConfig::handling_s(ActionKind k) const {
  switch (k) {
    case ActionKind::PickStand: return pick_stand_s;
    case ActionKind::PickBulb: return pick_bulb_s;
    case ActionKind::BuildSpotlight: return build_s;
    case ActionKind::PickCup: return pick_cup_s;
    case ActionKind::CollectPopcorn: return collect_popcorn_s;
    case ActionKind::DeliverCup: return deliver_cup_s;
    case ActionKind::EmptyPopcorn: return empty_popcorn_s;
    case ActionKind::FlipClapper: return flip_clapper_s;
    case ActionKind::LayCarpet: return lay_carpet_s;
    case ActionKind::Climb: return climb_s;
    case ActionKind::PickBox:
    case ActionKind::DeliverGoods: break;
  }
  return 0.0;
}

FieldDomain::FieldDomain(const Map& map, std::size_t robot, FieldPlanningConfig config)
    : FieldDomain(map, map.robots.at(robot), config, nullptr) {}

FieldDomain::FieldDomain(const Map& map, const RobotSpec& robot, FieldPlanningConfig config, const TravelModel* travel)
    : map_(map), robot_(robot), config_(config), travel_(travel) {
  const Team team = robot_.team;
  const RobotCapabilities& caps = robot_.capabilities;
  const double mid = map.field.width_mm / 2.0;
  const auto own_half = [&](Vec2 p) { return team == Team::Yellow ? p.x < mid : p.x > mid; };
  const auto in_own_start = [&](Vec2 p) {
    return std::any_of(map.zones.begin(), map.zones.end(), [&](const Zone& z) {
      return z.team == team && z.has_role(ZoneRole::StartingArea) && z.contains(p);
    });
  };
  // Step 1. What the robot may act on, by action type.
  std::vector<ElementId> stands, bulbs, cups, machines, clappers;
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const ElementId id{static_cast<std::uint32_t>(i)};
    if (!e.held_by.empty()) continue;
    if (e.type == ElementType::Stand && e.team == team) stands.push_back(id);
    if (e.type == ElementType::Bulb && caps.bulb && in_own_start(e.position_mm)) bulbs.push_back(id);
    if (e.type == ElementType::Cup && caps.cups > 0) cups.push_back(id);
    if (e.type == ElementType::PopcornMachine && caps.popcorn && caps.cups > 0 &&
        (e.team == team || (e.team == Team::Common && own_half(e.position_mm)))) {
      machines.push_back(id);
    }
    if (e.type == ElementType::Clapperboard && e.team == team && caps.clapper_arm) clappers.push_back(id);
  }
  std::vector<int> building, cinemas, baskets, walkways;
  for (std::size_t i = 0; i < map.zones.size(); ++i) {
    const Zone& z = map.zones[i];
    const int zi = static_cast<int>(i);
    if (z.has_role(ZoneRole::Stairway)) stairways_.push_back(zi);
    const bool ours = z.team == team;
    if ((ours || z.team == Team::Common) && z.has_role(ZoneRole::BuildingArea)) building.push_back(zi);
    if (ours && z.has_role(ZoneRole::Cinema) && caps.cups > 0) cinemas.push_back(zi);
    if (ours && z.has_role(ZoneRole::Basket) && caps.popcorn && caps.cups > 0) baskets.push_back(zi);
    if (ours && z.has_role(ZoneRole::Stairway)) walkways.push_back(zi);
  }
  // Step 2. Approach and finish points (static obstacles do not move, so once).
  add_element_targets(ActionKind::PickStand, stands);
  add_element_targets(ActionKind::PickBulb, bulbs);
  add_element_targets(ActionKind::PickCup, cups);
  add_element_targets(ActionKind::CollectPopcorn, machines);
  add_clapperboards(clappers);
  add_zone_targets(ActionKind::EmptyPopcorn, baskets);  // first: the other zones keep clear of its slots
  add_zone_targets(ActionKind::BuildSpotlight, building);
  add_zone_targets(ActionKind::DeliverCup, cinemas);
  if (caps.carpets > 0) add_walkways(ActionKind::LayCarpet, walkways);
  if (caps.climb) {
    add_walkways(ActionKind::Climb, walkways);
    for (FieldTarget& t : targets_[static_cast<std::size_t>(field_kind_index(ActionKind::Climb))]) {
      const Rect b = bounds(map.zones[static_cast<std::size_t>(t.zone)].shapes.front());
      t.finish = {{(b.min.x + b.max.x) / 2.0, (b.min.y + b.max.y) / 2.0}};
    }
  }
  for (ElementId id : cups) popcorn_total_ += map.element(id).popcorn;
  // Step 3. Time that always suffices to set two loads down, one after the other: twice the way from corner
  // to corner and back at top speed plus rests, half turns and the handling. With more left, can_set_down
  // needs no look.
  const double way = 2.0 * (map.field.width_mm + map.field.height_mm);
  const double one = profile_time(way, robot_.max_speed_mm_s, robot_.max_accel_mm_s2) + 8.0 * (kPi / robot_.max_turn_rad_s + 1.0) +
                     std::max(config_.build_s, std::max(config_.deliver_cup_s, config_.empty_popcorn_s));
  setdown_slack_s_ = 2.0 * one;
  for (ElementId id : machines) popcorn_total_ += map.element(id).popcorn;
}

const std::vector<FieldTarget>& FieldDomain::targets(ActionKind k) const {
  return targets_.at(static_cast<std::size_t>(field_kind_index(k)));
}

void FieldDomain::add_element_targets(ActionKind k, const std::vector<ElementId>& ids) {
  auto& out = targets_[static_cast<std::size_t>(field_kind_index(k))];
  for (ElementId id : ids) {
    const Element& e = map_.element(id);
    const Vec2 approach = travel_ ? travel_->approach(e.position_mm) : e.position_mm;
    out.push_back({e.name, id, -1, {approach}, {grasp_point(approach, e.position_mm)}, {}});
  }
}

void FieldDomain::add_clapperboards(const std::vector<ElementId>& ids) {
  // The sweep runs past the board towards the nearer side border, the arm reaching back.
  auto& out = targets_[static_cast<std::size_t>(field_kind_index(ActionKind::FlipClapper))];
  const auto approach = [&](Vec2 p) { return travel_ ? travel_->approach(p) : p; };
  for (ElementId id : ids) {
    const Element& e = map_.element(id);
    const Vec2 mid{e.position_mm.x, map_.field.height_mm - config_.clapper_offset_mm};
    const double outward = mid.x < map_.field.width_mm / 2.0 ? -1.0 : 1.0;
    const double half = config_.clapper_sweep_mm / 2.0;
    out.push_back({e.name, id, -1, {approach({mid.x - outward * half, mid.y})}, {approach({mid.x + outward * half, mid.y})}, {}});
  }
}

void FieldDomain::add_zone_targets(ActionKind k, const std::vector<int>& zones) {
  auto& out = targets_[static_cast<std::size_t>(field_kind_index(k))];
  std::vector<Vec2> reserved;
  for (const FieldTarget& t : targets(ActionKind::EmptyPopcorn)) reserved.insert(reserved.end(), t.slots.begin(), t.slots.end());
  for (int zi : zones) {
    const Zone& z = map_.zones[static_cast<std::size_t>(zi)];
    FieldTarget t{z.name, {}, zi, {}, {}, {}};
    // A zone already given slots by another action type (a starting area is building area and cinema)
    // shares them, so that stacks and cups set down there never stand on each other.
    for (const auto& kind : targets_) {
      for (const FieldTarget& other : kind) {
        if (other.zone == zi && !other.slots.empty()) {
          t.slots = other.slots;
          t.approach = other.approach;
        }
      }
    }
    if (t.slots.empty()) {
      t.slots = drop_slots(z, reserved);
      for (const Vec2& p : t.slots) t.approach.push_back(travel_ ? travel_->approach(p) : p);
    }
    t.finish = t.approach;
    reserved.insert(reserved.end(), t.slots.begin(), t.slots.end());
    out.push_back(std::move(t));
  }
}

std::vector<Vec2> FieldDomain::drop_slots(const Zone& z, const std::vector<Vec2>& reserved) const {
  const FieldSpec& f = map_.field;
  const double r = robot_.radius_mm;
  const Vec2 base = zone_point(z, f, r);
  const bool basket = z.has_role(ZoneRole::Basket);
  // Candidate offsets nearest first; a slot must lie inside the zone (a basket is a trough behind the
  // border: the cup is left in front of it), keep the robot on the table and stay clear of other slots.
  std::vector<Vec2> offsets;
  for (int dx = basket ? 0 : -2; dx <= (basket ? 0 : 2); ++dx) {  // a basket's cups stand in a row along it
    for (int dy = -2; dy <= 2; ++dy) offsets.push_back({dx * kSlotSpacingMm, dy * kSlotSpacingMm});
  }
  std::stable_sort(offsets.begin(), offsets.end(), [](Vec2 a, Vec2 b) {
    return a.x * a.x + a.y * a.y < b.x * b.x + b.y * b.y;
  });
  const auto inside = [&](Vec2 p) {
    if (basket) return true;
    for (Vec2 d : {Vec2{0, 0}, Vec2{kSlotMarginMm, 0}, Vec2{-kSlotMarginMm, 0}, Vec2{0, kSlotMarginMm}, Vec2{0, -kSlotMarginMm}}) {
      if (!z.contains({p.x + d.x, p.y + d.y})) return false;
    }
    return true;
  };
  std::vector<Vec2> slots;
  for (const Vec2& o : offsets) {
    const Vec2 p{base.x + o.x, base.y + o.y};
    if (p.x < r || p.y < r || p.x > f.width_mm - r || p.y > f.height_mm - r || !inside(p)) continue;
    const auto near = [&](const Vec2& q) { return distance(p, q) < kSlotSpacingMm - 1e-6; };
    if (std::any_of(reserved.begin(), reserved.end(), near) || std::any_of(slots.begin(), slots.end(), near)) continue;
    if (travel_ && distance(travel_->approach(p), p) > 1.0) continue;  // the robot could not stand there
    slots.push_back(p);
    if (slots.size() == kMaxSlots) break;
  }
  if (slots.empty()) slots.push_back(base);
  return slots;
}

void FieldDomain::add_walkways(ActionKind k, const std::vector<int>& zones) {
  // The robot stands at the foot of the walkway, facing the stairs.
  auto& out = targets_[static_cast<std::size_t>(field_kind_index(k))];
  for (int zi : zones) {
    const Zone& z = map_.zones[static_cast<std::size_t>(zi)];
    const Rect b = bounds(z.shapes.front());
    const double cx = (b.min.x + b.max.x) / 2.0;
    const bool back = (b.min.y + b.max.y) / 2.0 < map_.field.height_mm / 2.0;
    const double foot = back ? b.max.y + robot_.radius_mm + kFootClearanceMm : b.min.y - robot_.radius_mm - kFootClearanceMm;
    const Vec2 p = travel_ ? travel_->approach({cx, foot}) : Vec2{cx, foot};
    out.push_back({z.name, {}, zi, {p}, {p}, {}});
  }
}

bool FieldDomain::footprint_clear(Vec2 p) const {
  const double r = robot_.radius_mm;
  if (p.x < r || p.y < r || p.x > map_.field.width_mm - r || p.y > map_.field.height_mm - r) return false;
  for (const Obstacle& o : map_.obstacles) {
    if (overlaps_disc(o.shape, p, r)) return false;
  }
  for (const Element& e : map_.elements) {
    if (e.type == ElementType::PopcornMachine && overlaps_disc(footprint(e), p, r)) return false;
  }
  return true;
}

Vec2 FieldDomain::grasp_point(Vec2 approach, Vec2 element) const {
  // Drive straight at the element until its centre is at the robot's front edge; stop short where the
  // footprint would touch the border or a fixed obstacle (the grippers reach the rest).
  const double d = distance(approach, element);
  const double reach = robot_.radius_mm;
  if (d <= reach) return approach;
  const Vec2 dir{(element.x - approach.x) / d, (element.y - approach.y) / d};
  for (double go = d - reach; go > 0.5; go -= std::max(1.0, go / 8.0)) {
    const Vec2 p{approach.x + dir.x * go, approach.y + dir.y * go};
    if (footprint_clear(p)) return p;
  }
  return approach;
}

void FieldDomain::sync(WorldState& s, const BoardState& board) const {
  const auto free_on_table = [&](ElementId id) {
    const ElementState& e = board.elements.at(id.index);
    return e.on_table() && e.stack < 0 && !e.placed;
  };
  const auto flags = [&](ActionKind k, std::vector<std::uint8_t>& out) {
    const auto& ts = targets(k);
    for (std::size_t i = 0; i < ts.size(); ++i) out[i] = free_on_table(ts[i].element) ? 1 : 0;
  };
  flags(ActionKind::PickStand, s.box_available);
  flags(ActionKind::PickBulb, s.bulb_available);
  flags(ActionKind::PickCup, s.cup_available);
  const auto& clappers = targets(ActionKind::FlipClapper);
  for (std::size_t k = 0; k < clappers.size(); ++k) s.clapper_open[k] = board.elements.at(clappers[k].element.index).closed ? 0 : 1;
  const auto& machines = targets(ActionKind::CollectPopcorn);
  for (std::size_t m = 0; m < machines.size(); ++m) s.machine_popcorn[m] = board.elements.at(machines[m].element.index).popcorn;
  // A walkway is taken once a carpet of the team lies on it; the carpets left are those still on board.
  const auto& walkways = targets(ActionKind::LayCarpet);
  int held = 0;
  for (std::size_t i = 0; i < map_.elements.size(); ++i) {
    const Element& e = map_.elements[i];
    const ElementState& st = board.elements[i];
    if (e.type != ElementType::Carpet || e.team != robot_.team) continue;
    if (st.held_by == robot_.name) ++held;
    for (std::size_t w = 0; w < walkways.size() && st.on_table(); ++w) {
      if (st.walkway == stairway_index({ActionKind::LayCarpet, static_cast<int>(w)})) s.walkway_open[w] = 0;
    }
  }
  s.carpets_left = std::min(held, robot_.capabilities.carpets);
}

WorldState FieldDomain::initial_state() const {
  WorldState s;
  s.robot = robot_.start.position_mm;
  s.heading_rad = robot_.start.theta_rad;
  s.box_available.assign(targets(ActionKind::PickStand).size(), 1);
  s.bulb_available.assign(targets(ActionKind::PickBulb).size(), 1);
  s.cup_available.assign(targets(ActionKind::PickCup).size(), 1);
  s.clapper_open.assign(targets(ActionKind::FlipClapper).size(), 1);
  s.depot_open.assign(targets(ActionKind::DeliverCup).size(), 1);
  for (const FieldTarget& m : targets(ActionKind::CollectPopcorn)) s.machine_popcorn.push_back(map_.element(m.element).popcorn);
  s.walkway_open.assign(targets(ActionKind::LayCarpet).size(), 1);
  s.drops.assign(map_.zones.size(), 0);
  s.spotlight_points.assign(map_.zones.size(), 0);
  int held = 0;
  for (const Element& e : map_.elements) held += e.type == ElementType::Carpet && e.held_by == robot_.name ? 1 : 0;
  s.carpets_left = std::min(held, robot_.capabilities.carpets);
  return s;
}

Vec2 FieldDomain::box_position(int b) const { return map_.element(element_of({ActionKind::PickStand, b})).position_mm; }

int FieldDomain::drop_index(PlanAction a) const { return sets_down(a.kind) ? target(a).zone : -1; }

int FieldDomain::stairway_index(PlanAction a) const {
  const int zone = target(a).zone;
  const auto it = std::find(stairways_.begin(), stairways_.end(), zone);
  return it == stairways_.end() ? -1 : static_cast<int>(it - stairways_.begin());
}

bool FieldDomain::is_start_area(int zone) const {
  return zone >= 0 && map_.zones.at(static_cast<std::size_t>(zone)).has_role(ZoneRole::StartingArea);
}

std::size_t FieldDomain::slot_of(const WorldState& s, PlanAction a) const {
  const FieldTarget& t = target(a);
  if (!sets_down(a.kind) || t.approach.size() <= 1) return 0;
  const int used = s.drops.empty() ? 0 : s.drops.at(static_cast<std::size_t>(t.zone));
  return std::min(static_cast<std::size_t>(used), t.approach.size() - 1);
}

Vec2 FieldDomain::target_point(const WorldState& s, PlanAction a) const { return target(a).approach.at(slot_of(s, a)); }

Vec2 FieldDomain::finish_point(const WorldState& s, PlanAction a) const {
  const FieldTarget& t = target(a);
  return t.finish.at(std::min(slot_of(s, a), t.finish.size() - 1));
}

Vec2 FieldDomain::drop_point(const WorldState& s, PlanAction a) const {
  const FieldTarget& t = target(a);
  return t.slots.empty() ? finish_point(s, a) : t.slots.at(std::min(slot_of(s, a), t.slots.size() - 1));
}

double FieldDomain::final_drive_s(const WorldState& s, PlanAction a, double heading_rad) const {
  return straight_time(target_point(s, a), heading_rad, finish_point(s, a));  // one straight drive, no path
}

double FieldDomain::straight_time(Vec2 from, double heading_rad, Vec2 to) const {
  const double d = distance(from, to);
  if (d < 1e-9) return 0.0;
  const double turn = std::abs(wrap_angle(std::atan2(to.y - from.y, to.x - from.x) - heading_rad));
  return profile_time(turn, robot_.max_turn_rad_s, robot_.max_turn_accel_rad_s2) +
         profile_time(d, robot_.max_speed_mm_s, robot_.max_accel_mm_s2);
}

double FieldDomain::arrival_heading(Vec2 from, double heading_rad, Vec2 to) const {
  if (travel_ != nullptr) return travel_->arrival_heading(from, heading_rad, to);
  return distance(from, to) > 1e-9 ? std::atan2(to.y - from.y, to.x - from.x) : heading_rad;
}

double FieldDomain::travel_time_no_turn(Vec2 from, Vec2 to) const {
  if (travel_ != nullptr) return travel_->travel_time_no_turn(from, to);
  return profile_time(distance(from, to), robot_.max_speed_mm_s, robot_.max_accel_mm_s2);
}

double FieldDomain::travel_time(Vec2 from, double heading_rad, Vec2 to) const {
  if (travel_ != nullptr) return travel_->travel_time(from, heading_rad, to);
  return straight_time(from, heading_rad, to);
}

double FieldDomain::duration(const WorldState& s, PlanAction a) const {
  const Vec2 to = target_point(s, a);
  return travel_time(s.robot, s.heading_rad, to) + final_drive_s(s, a, arrival_heading(s.robot, s.heading_rad, to)) +
         config_.handling_s(a.kind);
}

double FieldDomain::points(const WorldState& s, PlanAction a) const {
  switch (a.kind) {
    case ActionKind::BuildSpotlight: {
      double p = kStandPoints * s.carried;
      if (s.carried_bulb > 0 && s.carried > 0) {
        // One stand per level: every stand of the stack is one of ours. Only the best spotlight of a starting
        // area counts; every spotlight in the common zone does.
        const int bonus = kSpotlightPointsPerStand * s.carried;
        const int zone = target(a).zone;
        const int before = is_start_area(zone) ? s.spotlight_points.at(static_cast<std::size_t>(zone)) : 0;
        p += std::max(0, bonus - before);
      }
      return p;
    }
    case ActionKind::DeliverCup:
    case ActionKind::EmptyPopcorn: return static_cast<double>(s.carried_popcorn);
    case ActionKind::FlipClapper: return kClapperboardPoints;
    case ActionKind::LayCarpet: return kCarpetPoints;
    case ActionKind::Climb: return kClimbPoints;
    default: return 0.0;
  }
}

double FieldDomain::points_on_offer(const WorldState& s) const {
  const double stands = static_cast<double>(s.carried) + static_cast<double>(count_set(s.box_available));
  double p = kStandPoints * stands;
  if (s.carried_bulb > 0 || count_set(s.bulb_available) > 0) {
    p += kSpotlightPointsPerStand * std::min(stands, static_cast<double>(robot_.capabilities.stand_capacity));
  }
  const bool outlet = count_set(s.depot_open) > 0 || !targets(ActionKind::EmptyPopcorn).empty();
  if (outlet) {
    double popcorn = s.carried_popcorn;
    const auto& cups = targets(ActionKind::PickCup);
    for (std::size_t c = 0; c < cups.size(); ++c) popcorn += s.cup_available[c] ? map_.element(cups[c].element).popcorn : 0;
    for (int m : s.machine_popcorn) popcorn += m;
    p += popcorn;
  }
  p += kClapperboardPoints * static_cast<double>(count_set(s.clapper_open));
  p += kCarpetPoints * std::min(static_cast<double>(s.carpets_left), static_cast<double>(count_set(s.walkway_open)));
  if (robot_.capabilities.climb && !s.climbed) p += kClimbPoints;
  return p;
}

bool FieldDomain::preconditions(const WorldState& s, PlanAction a) const {
  if (s.climbed || a.target < 0 || a.kind < kFirstFieldKind || a.target >= target_count(a.kind)) return false;
  const auto t = static_cast<std::size_t>(a.target);
  const RobotCapabilities& caps = robot_.capabilities;
  switch (a.kind) {
    case ActionKind::PickStand: return s.box_available[t] && s.carried < caps.stand_capacity;
    case ActionKind::PickBulb:
      return s.bulb_available[t] && s.carried_bulb == 0 && (s.carried > 0 || count_set(s.box_available) > 0);
    case ActionKind::BuildSpotlight: return s.carried > 0;
    case ActionKind::PickCup: return s.cup_available[t] && s.carried_cups == 0;
    case ActionKind::CollectPopcorn:
      return s.carried_cups > 0 && s.machine_popcorn[t] > 0 && s.carried_popcorn < caps.cup_capacity_popcorn;
    case ActionKind::DeliverCup: return s.carried_cups > 0 && s.carried_popcorn > 0 && s.depot_open[t];
    case ActionKind::EmptyPopcorn: return s.carried_cups > 0 && s.carried_popcorn > 0;
    case ActionKind::FlipClapper: return s.clapper_open[t];
    case ActionKind::LayCarpet: return s.carpets_left > 0 && s.walkway_open[t];
    case ActionKind::Climb: return true;
    case ActionKind::PickBox:
    case ActionKind::DeliverGoods: return false;
  }
  return false;
}

bool FieldDomain::can_set_down(const WorldState& after) const {
  // Everything the robot holds must still be set down in time, one load after the other when it holds a
  // stack and a cup (the model's own times: straight lines without a travel model, the match's paths with).
  const bool stack = after.carried > 0;
  const bool cup = after.carried_cups > 0 && after.carried_popcorn > 0;
  if (!stack && !cup) return true;
  if (config_.match_s - after.time >= setdown_slack_s_) return true;  // plenty of time: no need to look
  std::vector<PlanAction> drops, outlets;
  for (int b = 0; stack && b < target_count(ActionKind::BuildSpotlight); ++b) drops.push_back({ActionKind::BuildSpotlight, b});
  for (std::size_t c = 0; cup && c < after.depot_open.size(); ++c) {
    if (after.depot_open[c]) outlets.push_back({ActionKind::DeliverCup, static_cast<int>(c)});
  }
  for (int b = 0; cup && b < target_count(ActionKind::EmptyPopcorn); ++b) outlets.push_back({ActionKind::EmptyPopcorn, b});
  const auto fits = [&](std::initializer_list<PlanAction> order) {
    WorldState s = after;
    for (const PlanAction a : order) {
      const double d = duration(s, a);
      if (s.time + d > config_.match_s + 1e-9) return false;
      advance(s, a, d);
    }
    return true;
  };
  if (!cup) return std::any_of(drops.begin(), drops.end(), [&](PlanAction b) { return fits({b}); });
  if (!stack) return std::any_of(outlets.begin(), outlets.end(), [&](PlanAction c) { return fits({c}); });
  for (const PlanAction b : drops) {
    for (const PlanAction c : outlets) {
      if (fits({b, c}) || fits({c, b})) return true;
    }
  }
  return false;
}

bool FieldDomain::applicable(const WorldState& s, PlanAction a) const {
  if (!preconditions(s, a)) return false;
  const double d = duration(s, a);
  // Nothing may still be moving when the match ends.
  if (s.time + d > config_.match_s + 1e-9) return false;
  // What the robot holds after the action must still be set down in time: a pick that could not be, and
  // anything else that would use up the time it needs, does not apply.
  const bool holds = s.carried > 0 || s.carried_bulb > 0 || s.carried_cups > 0;
  const bool pick = a.kind == ActionKind::PickStand || a.kind == ActionKind::PickBulb || a.kind == ActionKind::PickCup ||
                    a.kind == ActionKind::CollectPopcorn;
  if (!pick && !holds) return true;
  WorldState after = s;
  advance(after, a, d);
  return can_set_down(after);
}

void FieldDomain::candidates(const WorldState& s, std::vector<PlanAction>& out) const {
  out.clear();
  for (int k = 0; k < kFieldKindCount; ++k) {
    const ActionKind kind = field_kind(k);
    const int n = target_count(kind);
    for (int i = 0; i < n; ++i) {
      const PlanAction a{kind, i};
      if (applicable(s, a)) out.push_back(a);
    }
  }
}

bool FieldDomain::terminal(const WorldState& s) const {
  // Over as soon as nothing applies: stop at the first action that does.
  for (int k = 0; k < kFieldKindCount; ++k) {
    const ActionKind kind = field_kind(k);
    for (int i = 0, n = target_count(kind); i < n; ++i) {
      if (applicable(s, {kind, i})) return false;
    }
  }
  return true;
}

void FieldDomain::advance(WorldState& s, PlanAction a, double duration) const {
  const Vec2 to = target_point(s, a);
  const Vec2 end = finish_point(s, a);
  s.heading_rad = distance(to, end) > 1e-9 ? std::atan2(end.y - to.y, end.x - to.x) : arrival_heading(s.robot, s.heading_rad, to);
  s.robot = end;
  s.time += duration;
  const auto t = static_cast<std::size_t>(a.target);
  const FieldTarget& target = this->target(a);
  if (sets_down(a.kind)) ++s.drops.at(static_cast<std::size_t>(target.zone));
  switch (a.kind) {
    case ActionKind::PickStand:
      s.box_available[t] = 0;
      ++s.carried;
      ++s.picked;
      s.location = a.target;
      break;
    case ActionKind::PickBulb:
      s.bulb_available[t] = 0;
      s.carried_bulb = 1;
      break;
    case ActionKind::BuildSpotlight: {
      if (s.carried_bulb > 0 && is_start_area(target.zone)) {
        int& best = s.spotlight_points.at(static_cast<std::size_t>(target.zone));
        best = std::max(best, kSpotlightPointsPerStand * s.carried);
      }
      s.delivered += s.carried;
      s.carried = 0;
      s.carried_bulb = 0;
      break;
    }
    case ActionKind::PickCup:
      s.cup_available[t] = 0;
      s.carried_cups = 1;
      s.carried_popcorn = map_.element(target.element).popcorn;
      break;
    case ActionKind::CollectPopcorn: {
      const int room = robot_.capabilities.cup_capacity_popcorn - s.carried_popcorn;
      const int taken = std::min(room, s.machine_popcorn[t]);
      s.machine_popcorn[t] -= taken;
      s.carried_popcorn += taken;
      break;
    }
    case ActionKind::DeliverCup:
      s.depot_open[t] = 0;  // only the fullest cup of a cinema counts: one per cinema
      s.carried_cups = 0;
      s.carried_popcorn = 0;
      break;
    case ActionKind::EmptyPopcorn:
      s.carried_cups = 0;
      s.carried_popcorn = 0;
      break;
    case ActionKind::FlipClapper: s.clapper_open[t] = 0; break;
    case ActionKind::LayCarpet:
      s.walkway_open[t] = 0;
      --s.carpets_left;
      break;
    case ActionKind::Climb: s.climbed = true; break;
    case ActionKind::PickBox:
    case ActionKind::DeliverGoods: break;
  }
}

ActionOutcome FieldDomain::apply(WorldState& s, PlanAction a) const {
  ActionOutcome o;
  o.duration = duration(s, a);
  o.reward = points(s, a);
  o.cost = -o.reward;
  advance(s, a, o.duration);
  s.score += o.reward;
  o.ended = s.time >= config_.match_s || s.climbed;  // cheap: the planner never asks; see WorldState.h
  return o;
}

double FieldDomain::cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState&) const {
  const double v = robot_.max_speed_mm_s;
  const auto best_zone = [&](ActionKind k, const std::vector<std::uint8_t>* open) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < target_count(k); ++i) {
      if (open && !(*open)[static_cast<std::size_t>(i)]) continue;
      best = std::min(best, distance(s.robot, target_point(s, {k, i})) / v + config_.handling_s(k));
    }
    return best;
  };
  const auto via = [&](ActionKind pick, const std::vector<std::uint8_t>& available, ActionKind drop,
                       const std::vector<std::uint8_t>* open) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < target_count(pick); ++i) {
      if (!available[static_cast<std::size_t>(i)]) continue;
      const Vec2 p = target_point(s, {pick, i});
      for (int d = 0; d < target_count(drop); ++d) {
        if (open && !(*open)[static_cast<std::size_t>(d)]) continue;
        best = std::min(best, (distance(s.robot, p) + distance(p, target_point(s, {drop, d}))) / v +
                                  config_.handling_s(pick) + config_.handling_s(drop));
      }
    }
    return best;
  };
  double t = 0.0;
  switch (goal.kind) {
    case Goal::Kind::EndOfMatch:
      // Every point still on offer, at most; nothing once no action applies (the bound of a goal is 0).
      return terminal(s) ? 0.0 : -points_on_offer(s);
    case Goal::Kind::BuildTower:
      // Straight lines at top speed: never longer than the real legs (admissible) and no path queries.
      t = s.carried > 0 ? best_zone(ActionKind::BuildSpotlight, nullptr)
                        : via(ActionKind::PickStand, s.box_available, ActionKind::BuildSpotlight, nullptr);
      break;
    case Goal::Kind::DeliverPopcorn:
      t = s.carried_cups > 0 ? best_zone(ActionKind::DeliverCup, &s.depot_open)
                             : via(ActionKind::PickCup, s.cup_available, ActionKind::DeliverCup, &s.depot_open);
      break;
    case Goal::Kind::FlipClapperboards: {
      // Every open clapperboard must be visited, so at least the farthest one.
      for (std::size_t k = 0; k < s.clapper_open.size(); ++k) {
        if (!s.clapper_open[k]) continue;
        t = std::max(t, distance(s.robot, target_point(s, {ActionKind::FlipClapper, static_cast<int>(k)})) / v +
                            config_.flip_clapper_s);
      }
      break;
    }
    case Goal::Kind::LayCarpets:
      for (std::size_t w = 0; w < s.walkway_open.size() && s.carpets_left > 0; ++w) {
        if (!s.walkway_open[w]) continue;
        t = std::max(t, distance(s.robot, target_point(s, {ActionKind::LayCarpet, static_cast<int>(w)})) / v +
                            config_.lay_carpet_s);
      }
      break;
  }
  return std::isfinite(t) ? t : 0.0;
}

std::string FieldDomain::target_name(PlanAction a) const {
  if (a.kind < kFirstFieldKind || a.target < 0 || a.target >= target_count(a.kind)) return "?";
  return target(a).name;
}

}  // namespace eurosim::goap
