#include "core/match/NavTravel.h"

#include <algorithm>
#include <cmath>

namespace eurosim::match {
namespace {

double segment_point_distance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab{b.x - a.x, b.y - a.y};
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double u = len2 > 0.0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
  return distance(p, {a.x + u * ab.x, a.y + u * ab.y});
}

}  // namespace

NavTravel::NavTravel(std::unique_ptr<Navigator> nav, const motion::MotionParams& motion)
    : nav_(std::move(nav)), motion_(motion) {}

double NavTravel::travel_time(Vec2 from, double heading, Vec2 to) const {
  const Leg& l = leg(from, to);
  if (!l.reachable) return 1e6;  // never fits in a match
  if (!l.moves) return 0.0;
  // Only the first rotation depends on the heading; the rest of the leg was timed once.
  const double turn = std::abs(motion::angle_between(heading, l.first_heading));
  return motion::profile_time(turn, motion_.max_turn_rad_s, motion_.max_turn_accel_rad_s2) + l.rest_s;
}

double NavTravel::travel_time_no_turn(Vec2 from, Vec2 to) const {
  const Leg& l = leg(from, to);
  if (!l.reachable) return 1e6;
  return l.moves ? l.rest_s : 0.0;
}

double NavTravel::arrival_heading(Vec2 from, double heading, Vec2 to) const {
  const Leg& l = leg(from, to);
  return l.moves ? l.last_heading : heading;
}

const NavTravel::Leg& NavTravel::leg(Vec2 from, Vec2 to) const {
  const auto q = [](double v) { return static_cast<std::uint64_t>(std::llround(v * 10.0)) & 0xFFFFu; };
  const std::uint64_t key = q(from.x) << 48 | q(from.y) << 32 | q(to.x) << 16 | q(to.y);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  Leg l;
  const NavPath p = nav_->path(from, to);
  l.from = from;
  l.waypoints = p.waypoints;
  l.reachable = p.found || distance(from, to) < 1e-6;
  if (p.found) {
    for (const Vec2& w : p.waypoints) {
      if (distance(from, w) < 1e-6) continue;
      l.moves = true;
      l.first_heading = std::atan2(w.y - from.y, w.x - from.x);
      break;
    }
    if (l.moves) {
      const motion::MotionPlan mp(motion_, {from, l.first_heading}, p.waypoints);
      l.rest_s = mp.duration_s();
      l.last_heading = mp.end_pose().theta_rad;
    }
  }
  return cache_.emplace(key, l).first->second;
}

void NavTravel::sync_elements(const BoardState& board) {
  const std::vector<Disc> freed = nav_->sync_elements(board);
  if (freed.empty()) return;
  const auto near = [&](const Leg& l) {
    Vec2 a = l.from;
    for (const Vec2& b : l.waypoints) {
      for (const Disc& d : freed) {
        if (segment_point_distance(a, b, d.center) < d.radius) return true;
      }
      a = b;
    }
    return false;
  };
  for (auto it = cache_.begin(); it != cache_.end();) it = near(it->second) ? cache_.erase(it) : std::next(it);
}

void NavTravel::set_opponent(std::optional<Disc> opponent) {
  nav_->set_opponent(opponent);
  cache_.clear();
}

}  // namespace eurosim::match
