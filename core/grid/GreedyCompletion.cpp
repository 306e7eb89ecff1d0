#include "core/grid/GreedyCompletion.h"

#include <algorithm>
#include <climits>

#include "core/grid/GridSolver.h"

namespace eurosim::grid {
namespace {

std::uint64_t mix(const std::uint64_t key[3]) {
  std::uint64_t h = key[0] * 0x9E3779B97F4A7C15ULL ^ key[1] * 0xC2B2AE3D27D4EB4FULL ^ key[2] * 0x165667B19E3779F9ULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  return h ^ (h >> 29);
}

int lowest_bit(std::uint64_t v) { return __builtin_ctzll(v); }

}  // namespace

GreedyCompletion::GreedyCompletion(const GridEnv& env, std::size_t cache_entries) : env_(env) {
  const GridSpec& g = env.spec();
  n_ = static_cast<int>(g.boxes.size());
  m_ = static_cast<int>(g.stands.size());
  locs_ = 1 + n_ + m_;
  capacity_ = g.capacity;
  limit_ = g.time_limit_updates.value_or(0);
  fast_ = n_ <= 64 && m_ <= 32 && capacity_ <= 255;
  if (!fast_) return;
  if (cache_entries > 0) {
    cache_size_ = 1;
    while (cache_size_ < std::min<std::size_t>(cache_entries, std::size_t{1} << 24)) cache_size_ <<= 1;
  }
  cell_location_.assign(static_cast<std::size_t>(g.width_cells) * g.height_cells, -1);
  const auto cell_index = [&](Cell c) { return static_cast<std::size_t>(c.y) * g.width_cells + c.x; };
  const auto location_cell = [&](int l) { return l == 0 ? g.start : l <= n_ ? g.boxes[l - 1] : g.stands[l - 1 - n_]; };
  for (int l = 0; l < locs_; ++l) cell_location_[cell_index(location_cell(l))] = l;
  for (int b = 0; b < n_; ++b) {
    if (!env.is_threatened(b)) safe_ |= std::uint64_t{1} << b;
  }
  safe_count_ = __builtin_popcountll(safe_);
  dist_.resize(static_cast<std::size_t>(locs_) * (n_ + m_));
  safe_by_distance_.resize(static_cast<std::size_t>(locs_) * safe_count_);
  stands_by_distance_.resize(static_cast<std::size_t>(locs_) * m_);
  std::vector<std::pair<int, int>> order;
  for (int l = 0; l < locs_; ++l) {
    const Cell c = location_cell(l);
    int* d = &dist_[static_cast<std::size_t>(l) * (n_ + m_)];
    for (int b = 0; b < n_; ++b) d[b] = env.box_distance(b, c);
    for (int s = 0; s < m_; ++s) d[n_ + s] = env.stand_distance(s, c);
    // Sorted by (distance, index): the first candidate of a scan is the one the greedy rule's strict "<"
    // over actions in index order would choose.
    order.clear();
    for (int b = 0; b < n_; ++b) {
      if (safe_ >> b & 1u) order.emplace_back(d[b], b);
    }
    std::sort(order.begin(), order.end());
    for (int i = 0; i < safe_count_; ++i) safe_by_distance_[static_cast<std::size_t>(l) * safe_count_ + i] = order[i].second;
    order.clear();
    for (int s = 0; s < m_; ++s) order.emplace_back(d[n_ + s], s);
    std::sort(order.begin(), order.end());
    for (int i = 0; i < m_; ++i) stands_by_distance_[static_cast<std::size_t>(l) * m_ + i] = order[i].second;
  }
}

int GreedyCompletion::location_of(Cell c) const {
  const GridSpec& g = env_.spec();
  if (c.x < 0 || c.y < 0 || c.x >= g.width_cells || c.y >= g.height_cells) return -1;
  return cell_location_[static_cast<std::size_t>(c.y) * g.width_cells + c.x];
}

void GreedyCompletion::prepare(const GridState& s, Start& out) const {
  out = Start{};
  out.state = &s;
  if (!fast_) return;
  for (int b = 0; b < n_; ++b) {
    if (s.box_available[static_cast<std::size_t>(b)]) out.available |= std::uint64_t{1} << b;
  }
  for (int t = 0; t < m_; ++t) {
    if (s.stand_open[static_cast<std::size_t>(t)]) out.open |= 1u << t;
  }
  out.available_count = __builtin_popcountll(out.available);
  out.open_count = __builtin_popcount(out.open);
  out.location = location_of(s.robot);
  out.carried = s.carried;
  out.updates = s.updates;
  out.ended = s.crashed || s.timed_out;
}

void GreedyCompletion::apply(Start& r, GridAction a, int d) const {
  // As GridEnv::step: the time limit first (the action is cut short and the episode ends), then the effect.
  if (limit_ > 0 && r.updates + d > limit_) {
    r.gain.updates += limit_ - r.updates;
    r.updates = limit_;
    r.ended = true;
    return;
  }
  r.updates += d;
  r.gain.updates += d;
  if (a.kind == GridAction::Kind::PickBox) {
    r.location = 1 + a.target;
    if (!(safe_ >> a.target & 1u)) {
      r.ended = true;  // a crash: the box stays, nothing is picked
      return;
    }
    r.available &= ~(std::uint64_t{1} << a.target);
    --r.available_count;
    ++r.carried;
    ++r.gain.picked;
  } else {
    r.location = 1 + n_ + a.target;
    r.open &= ~(1u << a.target);
    --r.open_count;
    r.gain.delivered += r.carried;
    r.carried = 0;
  }
}

void GreedyCompletion::key_of(const Start& r, std::uint64_t key[3]) const {
  key[0] = r.available;
  key[1] = r.open | static_cast<std::uint64_t>(r.location) << 32 | static_cast<std::uint64_t>(r.carried) << 48;
  key[2] = limit_ > 0 ? static_cast<std::uint64_t>(r.updates) : 0;  // without a limit the future ignores the clock
}

const GreedyCompletion::Entry* GreedyCompletion::find(const std::uint64_t key[3]) const {
  if (cache_.empty()) return nullptr;
  const Entry& e = cache_[mix(key) & (cache_size_ - 1)];
  return e.used && e.key[0] == key[0] && e.key[1] == key[1] && e.key[2] == key[2] ? &e : nullptr;
}

void GreedyCompletion::remember(const std::uint64_t key[3], OutcomeGain gain) const {
  if (cache_.empty()) cache_.resize(cache_size_);
  Entry& e = cache_[mix(key) & (cache_size_ - 1)];
  e.key[0] = key[0];
  e.key[1] = key[1];
  e.key[2] = key[2];
  e.gain = gain;
  e.used = true;
}

bool GreedyCompletion::ended(const Start& r) const {
  if (r.ended || (limit_ > 0 && r.updates >= limit_)) return true;
  return !(r.carried < capacity_ && r.available_count > 0) && !(r.carried > 0 && r.open_count > 0);
}

void GreedyCompletion::play(Start& r, std::vector<GridAction>* record) const {
  ++completions_;
  // The states of this completion with the gain reached there: once it ends, each learns its own gain.
  struct Visited {
    std::uint64_t key[3];
    OutcomeGain at;
  };
  thread_local std::vector<Visited> path;
  path.clear();
  for (;;) {
    // Step 1. The end of the episode (GridEnv::is_terminal).
    if (ended(r)) break;
    const bool can_pick = r.carried < capacity_ && r.available_count > 0;
    const bool can_deliver = r.carried > 0 && r.open_count > 0;
    // Step 2. A state met before: its gain to the end is known.
    if (cache_size_ > 0 && !record) {
      Visited v;
      key_of(r, v.key);
      if (const Entry* e = find(v.key)) {
        ++hits_;
        r.gain.delivered += e->gain.delivered;
        r.gain.picked += e->gain.picked;
        r.gain.updates += e->gain.updates;
        break;
      }
      v.at = r.gain;
      path.push_back(v);
    }
    // Step 3. The greedy rule (greedy_baseline_action): the nearest safe box that can still be delivered in
    // time; failing that, deliver what is carried; failing that, the nearest safe box that fits in time,
    // the nearest safe box, the first box. Boxes come nearest first, so the first that is too far for the
    // time left ends the scan.
    const int* dist = &dist_[static_cast<std::size_t>(r.location) * (n_ + m_)];
    int pick = -1, first_fit = -1, first_safe = -1;
    if (can_pick && (r.available & safe_) != 0) {
      const int* order = &safe_by_distance_[static_cast<std::size_t>(r.location) * safe_count_];
      for (int i = 0; i < safe_count_; ++i) {
        const int b = order[i];
        if (!(r.available >> b & 1u)) continue;
        const int d = dist[b] + 1;
        if (first_safe < 0) first_safe = b;
        if (limit_ > 0 && r.updates + d > limit_) break;
        if (first_fit < 0) first_fit = b;
        if (r.open_count == 0) break;
        if (limit_ == 0) {
          pick = b;
          break;
        }
        const int* stands = &stands_by_distance_[static_cast<std::size_t>(1 + b) * m_];
        int k = 0;
        while (!(r.open >> stands[k] & 1u)) ++k;
        if (r.updates + d + dist_[static_cast<std::size_t>(1 + b) * (n_ + m_) + n_ + stands[k]] + 1 <= limit_) {
          pick = b;
          break;
        }
      }
    }
    GridAction a;
    if (can_deliver && pick < 0) {
      const int* stands = &stands_by_distance_[static_cast<std::size_t>(r.location) * m_];
      int k = 0;
      while (!(r.open >> stands[k] & 1u)) ++k;
      a = {GridAction::Kind::Deliver, stands[k]};
    } else {
      a = {GridAction::Kind::PickBox,
           pick >= 0 ? pick : first_fit >= 0 ? first_fit : first_safe >= 0 ? first_safe : lowest_bit(r.available)};
    }
    // Step 4. Apply it.
    if (record) record->push_back(a);
    apply(r, a, dist[a.kind == GridAction::Kind::PickBox ? a.target : n_ + a.target] + 1);
  }
  for (const Visited& v : path) {
    remember(v.key, {r.gain.delivered - v.at.delivered, r.gain.picked - v.at.picked, r.gain.updates - v.at.updates});
  }
}

OutcomeGain GreedyCompletion::reference_after(const GridState& s, GridAction a) const {
  GridState t = s;
  env_.step(t, a);
  std::vector<GridAction> legal;
  complete_greedily(env_, t, legal);
  return {t.outcome.delivered - s.outcome.delivered, t.outcome.picked - s.outcome.picked,
          t.outcome.updates - s.outcome.updates};
}

OutcomeGain GreedyCompletion::complete_after(const Start& s, GridAction a) const {
  if (!fast_) return reference_after(*s.state, a);
  Start r = s;
  // The first action may start from any cell (a mid-game state), so its duration comes from the map.
  apply(r, a, env_.duration(*s.state, a));
  play(r);
  return r.gain;
}

OutcomeGain GreedyCompletion::complete_plan(const Start& s, const std::vector<GridAction>& plan,
                                            std::vector<GridAction>* played) const {
  if (!fast_ || s.location < 0) {
    // The reference path: GridEnv for legality and steps, the reference greedy rule.
    GridState t = *s.state;
    std::vector<GridAction> legal;
    for (const GridAction a : plan) {
      if (env_.is_terminal(t)) break;
      env_.legal_actions(t, legal);
      if (std::find(legal.begin(), legal.end(), a) == legal.end()) continue;
      env_.step(t, a);
      if (played) played->push_back(a);
    }
    while (!env_.is_terminal(t)) {
      env_.legal_actions(t, legal);
      const GridAction a = greedy_baseline_action(env_, t, legal);
      env_.step(t, a);
      if (played) played->push_back(a);
    }
    return {t.outcome.delivered - s.state->outcome.delivered, t.outcome.picked - s.state->outcome.picked,
            t.outcome.updates - s.state->outcome.updates};
  }
  Start r = s;
  for (const GridAction a : plan) {
    if (ended(r)) break;
    const bool legal = a.kind == GridAction::Kind::PickBox
                           ? r.carried < capacity_ && (r.available >> a.target & 1u)
                           : r.carried > 0 && (r.open >> a.target & 1u);
    if (!legal) continue;
    if (played) played->push_back(a);
    apply(r, a, dist_[static_cast<std::size_t>(r.location) * (n_ + m_) + (a.kind == GridAction::Kind::PickBox ? 0 : n_) + a.target] + 1);
  }
  play(r, played);
  return r.gain;
}

OutcomeGain GreedyCompletion::complete_after(const GridState& s, GridAction a) const {
  Start start;
  prepare(s, start);
  return complete_after(start, a);
}

OutcomeGain GreedyCompletion::complete(const GridState& s) const {
  if (env_.is_terminal(s)) return {};
  if (!fast_ || location_of(s.robot) < 0) {
    // The reference rule for the first decision (a robot between locations: a mid-game state), then on.
    std::vector<GridAction> legal;
    env_.legal_actions(s, legal);
    return complete_after(s, greedy_baseline_action(env_, s, legal));
  }
  Start r;
  prepare(s, r);
  play(r);
  return r.gain;
}

}  // namespace eurosim::grid
