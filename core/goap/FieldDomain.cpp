#include "goap/FieldDomain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eurosim::goap {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

}  // namespace

FieldDomain::FieldDomain(const Map& map, std::size_t robot, FieldPlanningConfig config)
    : FieldDomain(map, map.robots.at(robot), config, nullptr) {}

FieldDomain::FieldDomain(const Map& map, const RobotSpec& robot, FieldPlanningConfig config, const TravelModel* travel)
    : map_(map), robot_(robot), config_(config), travel_(travel) {
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const ElementId id{static_cast<std::uint32_t>(i)};
    if (!e.held_by.empty()) continue;
    if (e.type == ElementType::Stand && e.team == robot_.team) stands_.push_back(id);
    if (e.type == ElementType::Cup) cups_.push_back(id);
    if (e.type == ElementType::Clapperboard && e.team == robot_.team) clappers_.push_back(id);
  }
  for (const Zone& z : map.zones) {
    const bool ours = z.team == robot_.team || z.team == Team::Common;
    if (ours && z.has_role(ZoneRole::BuildingArea)) building_.push_back(&z);
    if (z.team == robot_.team && z.has_role(ZoneRole::Cinema)) cinemas_.push_back(&z);
  }
  const auto approach = [&](Vec2 p) { return travel_ ? travel_->approach(p) : p; };
  for (const Zone* z : building_) depot_points_.push_back(approach(zone_point(*z, map.field, robot_.radius_mm)));
  for (const Zone* z : cinemas_) depot_points_.push_back(approach(zone_point(*z, map.field, robot_.radius_mm)));
  for (ElementId id : stands_) {
    const Vec2 c = map.element(id).position_mm;
    stand_points_.push_back(approach(c));
    stand_finish_.push_back(grasp_point(stand_points_.back(), c));
  }
  for (ElementId id : cups_) {
    const Vec2 c = map.element(id).position_mm;
    cup_points_.push_back(approach(c));
    cup_finish_.push_back(grasp_point(cup_points_.back(), c));
  }
  // Clapperboards: the sweep runs past the board towards the nearer side border, the arm reaching back.
  for (std::size_t k = 0; k < clappers_.size(); ++k) {
    const Vec2 mid = raw_point({ActionKind::FlipClapper, static_cast<int>(k)});
    const double outward = mid.x < map.field.width_mm / 2.0 ? -1.0 : 1.0;
    const double half = config_.clapper_sweep_mm / 2.0;
    clapper_points_.push_back(approach({mid.x - outward * half, mid.y}));
    clapper_finish_.push_back(approach({mid.x + outward * half, mid.y}));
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
  for (std::size_t b = 0; b < stands_.size(); ++b) s.box_available[b] = free_on_table(stands_[b]) ? 1 : 0;
  for (std::size_t c = 0; c < cups_.size(); ++c) s.cup_available[c] = free_on_table(cups_[c]) ? 1 : 0;
  for (std::size_t k = 0; k < clappers_.size(); ++k) s.clapper_open[k] = board.elements.at(clappers_[k].index).closed ? 0 : 1;
}

WorldState FieldDomain::initial_state() const {
  WorldState s;
  s.robot = robot_.start.position_mm;
  s.heading_rad = robot_.start.theta_rad;
  s.box_available.assign(stands_.size(), 1);
  s.depot_open.assign(depot_points_.size(), 1);
  s.cup_available.assign(cups_.size(), 1);
  s.clapper_open.assign(clappers_.size(), 1);
  return s;
}

Vec2 FieldDomain::box_position(int b) const { return map_.element(stands_.at(static_cast<std::size_t>(b))).position_mm; }

Vec2 FieldDomain::target_point(PlanAction a) const {
  const auto t = static_cast<std::size_t>(a.target);
  switch (a.kind) {
    case ActionKind::PickBox: return stand_points_.at(t);
    case ActionKind::PickPopcorn: return cup_points_.at(t);
    case ActionKind::DeliverGoods: return depot_points_.at(t);
    case ActionKind::FlipClapper: return clapper_points_.at(t);
  }
  return {};
}

Vec2 FieldDomain::finish_point(PlanAction a) const {
  const auto t = static_cast<std::size_t>(a.target);
  switch (a.kind) {
    case ActionKind::PickBox: return stand_finish_.at(t);
    case ActionKind::PickPopcorn: return cup_finish_.at(t);
    case ActionKind::DeliverGoods: return depot_points_.at(t);
    case ActionKind::FlipClapper: return clapper_finish_.at(t);
  }
  return {};
}

double FieldDomain::final_drive_s(PlanAction a, double heading_rad) const {
  return straight_time(target_point(a), heading_rad, finish_point(a));  // one straight drive, no path
}

double FieldDomain::straight_time(Vec2 from, double heading_rad, Vec2 to) const {
  const double d = distance(from, to);
  if (d < 1e-9) return 0.0;
  const double turn = std::abs(wrap_angle(std::atan2(to.y - from.y, to.x - from.x) - heading_rad));
  return profile_time(turn, robot_.max_turn_rad_s, robot_.max_turn_accel_rad_s2) +
         profile_time(d, robot_.max_speed_mm_s, robot_.max_accel_mm_s2);
}

double FieldDomain::arrival_heading(const WorldState& s, Vec2 to) const {
  if (travel_ != nullptr) return travel_->arrival_heading(s.robot, s.heading_rad, to);
  return distance(s.robot, to) > 1e-9 ? std::atan2(to.y - s.robot.y, to.x - s.robot.x) : s.heading_rad;
}

Vec2 FieldDomain::raw_point(PlanAction a) const {
  const auto t = static_cast<std::size_t>(a.target);
  switch (a.kind) {
    case ActionKind::PickBox: return map_.element(stands_.at(t)).position_mm;
    case ActionKind::PickPopcorn: return map_.element(cups_.at(t)).position_mm;
    case ActionKind::DeliverGoods: return depot_points_.at(t);
    case ActionKind::FlipClapper: {
      const Vec2 c = map_.element(clappers_.at(t)).position_mm;
      return {c.x, map_.field.height_mm - config_.clapper_offset_mm};
    }
  }
  return {};
}

double FieldDomain::travel_time(Vec2 from, double heading_rad, Vec2 to) const {
  if (travel_ != nullptr) return travel_->travel_time(from, heading_rad, to);
  return straight_time(from, heading_rad, to);
}

double FieldDomain::duration(const WorldState& s, PlanAction a) const {
  double handling = config_.deliver_s;
  if (a.kind == ActionKind::PickBox) handling = config_.pick_stand_s;
  if (a.kind == ActionKind::PickPopcorn) handling = config_.pick_cup_s;
  if (a.kind == ActionKind::FlipClapper) handling = config_.flip_clapper_s;
  const Vec2 to = target_point(a);
  return travel_time(s.robot, s.heading_rad, to) + final_drive_s(a, arrival_heading(s, to)) + handling;
}

double FieldDomain::points(const WorldState& s, PlanAction a) const {
  if (a.kind == ActionKind::FlipClapper) return 5.0;
  if (a.kind != ActionKind::DeliverGoods) return 0.0;
  return is_cinema(a.target) ? static_cast<double>(s.carried_popcorn) : 2.0 * s.carried;
}

bool FieldDomain::applicable(const WorldState& s, PlanAction a) const {
  const auto t = static_cast<std::size_t>(a.target);
  bool pre = false;
  switch (a.kind) {
    case ActionKind::PickBox: pre = t < stands_.size() && s.box_available[t] && s.carried < config_.stand_capacity; break;
    case ActionKind::PickPopcorn: pre = t < cups_.size() && s.cup_available[t] && s.carried_cups == 0; break;
    case ActionKind::DeliverGoods:
      pre = t < depot_points_.size() &&
            (is_cinema(a.target) ? s.carried_cups > 0 && s.depot_open[t] : s.carried > 0);
      break;
    case ActionKind::FlipClapper: pre = t < clappers_.size() && s.clapper_open[t]; break;
  }
  // Nothing may still be moving when the match ends.
  return pre && a.target >= 0 && s.time + duration(s, a) <= config_.match_s;
}

void FieldDomain::candidates(const WorldState& s, std::vector<PlanAction>& out) const {
  out.clear();
  const auto add_all = [&](ActionKind k, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const PlanAction a{k, static_cast<int>(i)};
      if (applicable(s, a)) out.push_back(a);
    }
  };
  add_all(ActionKind::PickBox, stands_.size());
  add_all(ActionKind::PickPopcorn, cups_.size());
  add_all(ActionKind::DeliverGoods, depot_points_.size());
  add_all(ActionKind::FlipClapper, clappers_.size());
}

bool FieldDomain::terminal(const WorldState& s) const {
  std::vector<PlanAction> c;
  candidates(s, c);
  return c.empty();
}

ActionOutcome FieldDomain::apply(WorldState& s, PlanAction a) const {
  ActionOutcome o;
  o.duration = duration(s, a);
  o.reward = points(s, a);
  o.cost = -o.reward;
  const Vec2 to = target_point(a);
  const Vec2 end = finish_point(a);
  s.heading_rad = distance(to, end) > 1e-9 ? std::atan2(end.y - to.y, end.x - to.x) : arrival_heading(s, to);
  s.robot = end;
  s.time += o.duration;
  const auto t = static_cast<std::size_t>(a.target);
  switch (a.kind) {
    case ActionKind::PickBox:
      s.box_available[t] = 0;
      ++s.carried;
      ++s.picked;
      s.location = a.target;
      break;
    case ActionKind::PickPopcorn:
      s.cup_available[t] = 0;
      s.carried_cups = 1;
      s.carried_popcorn = map_.element(cups_[t]).popcorn;
      break;
    case ActionKind::DeliverGoods:
      if (is_cinema(a.target)) {
        s.depot_open[t] = 0;  // only the fullest cup of a cinema counts: one per cinema
        s.carried_cups = 0;
        s.carried_popcorn = 0;
      } else {
        s.delivered += s.carried;
        s.carried = 0;
      }
      break;
    case ActionKind::FlipClapper: s.clapper_open[t] = 0; break;
  }
  s.score += o.reward;
  o.ended = s.time >= config_.match_s;  // cheap: the planner never asks; see WorldState.h
  return o;
}

double FieldDomain::cost_lower_bound(const WorldState& s, const Goal& goal, const WorldState&) const {
  const double v = robot_.max_speed_mm_s;
  switch (goal.kind) {
    case Goal::Kind::EndOfMatch: {
      // Every point still on offer: stands (2 each), cups (their popcorn, one per open cinema), clapperboards.
      double cups = s.carried_popcorn;
      for (std::size_t c = 0; c < cups_.size(); ++c) cups += s.cup_available[c] ? map_.element(cups_[c]).popcorn : 0;
      const double open_cinemas = static_cast<double>(count_set(s.depot_open)) - building_depots();
      return -(2.0 * (s.carried + static_cast<double>(count_set(s.box_available))) +
               (open_cinemas > 0 ? cups : 0.0) + 5.0 * static_cast<double>(count_set(s.clapper_open)));
    }
    case Goal::Kind::BuildTower: {
      // Straight lines at top speed: never longer than the real legs (admissible) and no path queries.
      double best = std::numeric_limits<double>::infinity();
      for (int d = 0; d < building_depots(); ++d) {
        const Vec2 depot = depot_points_[static_cast<std::size_t>(d)];
        if (s.carried > 0) best = std::min(best, distance(s.robot, depot) / v + config_.deliver_s);
        for (std::size_t b = 0; s.carried == 0 && b < stands_.size(); ++b) {
          if (!s.box_available[b]) continue;
          const Vec2 p = stand_points_[b];
          best = std::min(best, (distance(s.robot, p) + distance(p, depot)) / v + config_.pick_stand_s + config_.deliver_s);
        }
      }
      return std::isfinite(best) ? best : 0.0;
    }
    case Goal::Kind::DeliverPopcorn: {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t d = static_cast<std::size_t>(building_depots()); d < depot_points_.size(); ++d) {
        if (!s.depot_open[d]) continue;
        if (s.carried_cups > 0) best = std::min(best, distance(s.robot, depot_points_[d]) / v + config_.deliver_s);
        for (std::size_t c = 0; s.carried_cups == 0 && c < cups_.size(); ++c) {
          if (!s.cup_available[c]) continue;
          const Vec2 p = cup_points_[c];
          best = std::min(best, (distance(s.robot, p) + distance(p, depot_points_[d])) / v + config_.pick_cup_s + config_.deliver_s);
        }
      }
      return std::isfinite(best) ? best : 0.0;
    }
    case Goal::Kind::FlipClapperboards: {
      double farthest = 0.0;  // every open clapperboard must be visited, so at least the farthest one
      for (std::size_t k = 0; k < clappers_.size(); ++k) {
        if (s.clapper_open[k]) farthest = std::max(farthest, distance(s.robot, clapper_points_[k]) / v + config_.flip_clapper_s);
      }
      return farthest;
    }
  }
  return 0.0;
}

std::string FieldDomain::target_name(PlanAction a) const {
  const auto t = static_cast<std::size_t>(a.target);
  switch (a.kind) {
    case ActionKind::PickBox: return map_.element(stands_.at(t)).name;
    case ActionKind::PickPopcorn: return map_.element(cups_.at(t)).name;
    case ActionKind::DeliverGoods: return is_cinema(a.target) ? cinemas_.at(t - building_.size())->name : building_.at(t)->name;
    case ActionKind::FlipClapper: return map_.element(clappers_.at(t)).name;
  }
  return "?";
}

}  // namespace eurosim::goap
