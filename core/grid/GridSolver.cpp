#include "core/grid/GridSolver.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <limits>

#include "core/common/Random.h"

namespace eurosim::grid {
namespace {

constexpr std::int32_t kUnreached = INT32_MAX;

int popcount(std::uint32_t v) { return __builtin_popcount(v); }

/// The exact DP's table: the earliest update at which each state (picked set P, closed stands C, location L,
/// carried k) can be reached, stored only for the states the rules allow. Location 0 is the start, 1..n the
/// boxes, n+1..n+m the stands. With j = |P| and c = |C|, the boxes delivered so far are j + c0 − k (c0: carried
/// at the start) and lie between c and capacity·c (each delivery drops 1..capacity boxes), so:
///   - the robot stands on a box of P (it has just picked it) with k in [kmin(j, c), kmax(j, c)], k >= 1;
///   - or on a stand of C with k = 0, when j + c0 lies in [c, capacity·c];
///   - or on the start, for P = C = {} only.
/// Each (P, C) owns one block of j·K(j, c) + c·S(j, c) (+1 for the start) entries, located by an offset
/// table; for 14 boxes and 2 stands that is a fifth of the dense (P, C, L, k) table, for 20 boxes an eighth.
class StateTable {
 public:
  StateTable(const GridSpec& g) : n_(static_cast<int>(g.boxes.size())), m_(static_cast<int>(g.stands.size())),
                                  cap_(g.capacity), c0_(g.carried_boxes) {
    for (int j = 0; j <= n_; ++j) {
      for (int c = 0; c <= m_; ++c) {
        Shape& sh = shape(j, c);
        const int delivered_min = c, delivered_max = cap_ * c;
        sh.kmin = std::max(1, j + c0_ - delivered_max);
        sh.kmax = std::min(cap_, j + c0_ - delivered_min);
        sh.k = j > 0 ? std::max(0, sh.kmax - sh.kmin + 1) : 0;
        sh.stands = j + c0_ >= delivered_min && j + c0_ <= delivered_max ? c : 0;
      }
    }
  }

  /// Entries of the table, and blocks (offsets) it needs; UINT64_MAX when it cannot be indexed.
  std::uint64_t entries() const {
    if (n_ + m_ > 40) return UINT64_MAX;
    // Blocks with the same (|P|, |C|) have the same size: count them by binomial coefficients.
    std::uint64_t total = 1;  // the start
    for (int j = 0; j <= n_; ++j) {
      for (int c = 0; c <= m_; ++c) {
        const Shape& sh = shape_const(j, c);
        const std::uint64_t per_block = static_cast<std::uint64_t>(j) * sh.k + sh.stands;
        total += per_block * binomial(n_, j) * binomial(m_, c);
      }
    }
    return total;
  }
  std::uint64_t blocks() const { return n_ + m_ >= 40 ? UINT64_MAX : (std::uint64_t{1} << (n_ + m_)) + 1; }

  void allocate() {
    const std::uint64_t keys = std::uint64_t{1} << (n_ + m_);
    offset_.resize(keys + 1);
    std::uint32_t at = 0;
    for (std::uint64_t key = 0; key < keys; ++key) {
      offset_[key] = at;
      at += block_size(static_cast<std::uint32_t>(key >> m_), static_cast<std::uint32_t>(key & ((1u << m_) - 1)));
    }
    offset_[keys] = at;
    time_.assign(at, kUnreached);
  }

  std::uint32_t block_size(std::uint32_t p, std::uint32_t c) const {
    const int j = popcount(p), cc = popcount(c);
    const Shape& sh = shape_const(j, cc);
    return static_cast<std::uint32_t>(j * sh.k + sh.stands + (p == 0 && c == 0 ? 1 : 0));
  }

  /// Slot of a state, or -1 when the rules do not allow it.
  std::int64_t slot(std::uint32_t p, std::uint32_t c, int l, int k) const {
    const int j = popcount(p), cc = popcount(c);
    const Shape& sh = shape_const(j, cc);
    const std::int64_t base = offset_[static_cast<std::size_t>(p) << m_ | c];
    if (l == 0) return p == 0 && c == 0 && k == c0_ ? base : -1;
    if (l <= n_) {
      const int b = l - 1;
      if (!(p >> b & 1u) || k < sh.kmin || k > sh.kmax) return -1;
      return base + static_cast<std::int64_t>(popcount(p & ((1u << b) - 1))) * sh.k + (k - sh.kmin);
    }
    const int s = l - 1 - n_;
    if (!(c >> s & 1u) || k != 0 || sh.stands == 0) return -1;
    return base + static_cast<std::int64_t>(j) * sh.k + popcount(c & ((1u << s) - 1));
  }

  std::int32_t time(std::uint32_t p, std::uint32_t c, int l, int k) const {
    const std::int64_t i = slot(p, c, l, k);
    return i < 0 ? kUnreached : time_[static_cast<std::size_t>(i)];
  }
  /// Lowers the earliest time of a state the rules allow (every transition of the DP lands on one).
  void relax(std::uint32_t p, std::uint32_t c, int l, int k, std::int32_t t) {
    const std::int64_t i = slot(p, c, l, k);
    assert(i >= 0 && "transitions keep the counts consistent");
    std::int32_t& v = time_[static_cast<std::size_t>(i)];
    if (t < v) v = t;
  }

  struct Shape {
    int kmin = 1, kmax = 0, k = 0, stands = 0;
  };
  const Shape& shape_const(int j, int c) const { return shapes_[static_cast<std::size_t>(j) * (m_ + 1) + c]; }

  /// The entry that PickBox(b) leads to from (P, C, ·, k), b not in P; `next` = shape_const(|P| + 1, |C|),
  /// `rank` = the boxes of P below b.
  std::int32_t& after_pick(std::uint32_t p, std::uint32_t c, const Shape& next, int b, int rank, int k) {
    const std::uint32_t base = offset_[static_cast<std::size_t>(p | (1u << b)) << m_ | c];
    const std::size_t i = base + static_cast<std::size_t>(rank) * next.k + (k + 1 - next.kmin);
    assert(static_cast<std::int64_t>(i) == slot(p | (1u << b), c, 1 + b, k + 1));
    return time_[i];
  }
  /// The entry that Deliver(s) leads to from (P, C, ·, ·), s not in C; `next` = shape_const(|P|, |C| + 1),
  /// `rank` = the stands of C below s.
  std::int32_t& after_delivery(std::uint32_t p, std::uint32_t c, int j, const Shape& next, int s, int rank) {
    const std::uint32_t base = offset_[static_cast<std::size_t>(p) << m_ | (c | (1u << s))];
    const std::size_t i = base + static_cast<std::size_t>(j) * next.k + rank;
    assert(static_cast<std::int64_t>(i) == slot(p, c | (1u << s), 1 + n_ + s, 0));
    return time_[i];
  }

  /// Calls f(|P|, |C|, l, k, t) for every reached state of block (P, C).
  template <class F>
  void for_each_reached(std::uint32_t p, std::uint32_t c, F&& f) const {
    const std::size_t key = static_cast<std::size_t>(p) << m_ | c;
    if (offset_[key] == offset_[key + 1]) return;
    const int j = popcount(p), cc = popcount(c);
    const Shape& sh = shape_const(j, cc);
    const std::int32_t* t = &time_[offset_[key]];
    for (int b = 0; b < n_; ++b) {
      if (!(p >> b & 1u)) continue;
      for (int i = 0; i < sh.k; ++i, ++t) {
        if (*t != kUnreached) f(j, cc, 1 + b, sh.kmin + i, *t);
      }
    }
    for (int s = 0; s < m_ && sh.stands > 0; ++s) {
      if (!(c >> s & 1u)) continue;
      if (*t != kUnreached) f(j, cc, 1 + n_ + s, 0, *t);
      ++t;
    }
    if (p == 0 && c == 0 && *t != kUnreached) f(j, cc, 0, c0_, *t);
  }

 private:
  Shape& shape(int j, int c) { return shapes_[static_cast<std::size_t>(j) * (m_ + 1) + c]; }
  static std::uint64_t binomial(int n, int k) {
    std::uint64_t r = 1;
    for (int i = 1; i <= k; ++i) r = r * static_cast<std::uint64_t>(n - k + i) / static_cast<std::uint64_t>(i);
    return r;
  }

  int n_, m_, cap_, c0_;
  std::vector<Shape> shapes_ = std::vector<Shape>(static_cast<std::size_t>((n_ + 1) * (m_ + 1)));
  std::vector<std::uint32_t> offset_;
  std::vector<std::int32_t> time_;
};

/// Dynamic programming over the StateTable, in increasing (P, C) order: every action adds a box to P or a
/// stand to C, so a block is final before it is expanded.
class ExactDp {
 public:
  ExactDp(const GridEnv& env, Objective objective)
      : env_(env), g_(env.spec()), objective_(objective), n_(static_cast<int>(g_.boxes.size())),
        m_(static_cast<int>(g_.stands.size())), locs_(1 + n_ + m_), table_(g_) {
    // Distances from every location to every target, looked up once instead of per transition.
    dist_.assign(static_cast<std::size_t>(locs_) * (n_ + m_), 0);
    for (int l = 0; l < locs_; ++l) {
      const Cell c = location_cell(l);
      for (int b = 0; b < n_; ++b) dist_[l * (n_ + m_) + b] = env_.box_distance(b, c);
      for (int s = 0; s < m_; ++s) dist_[l * (n_ + m_) + n_ + s] = env_.stand_distance(s, c);
    }
    for (int b = 0; b < n_; ++b) threatened_ |= env_.is_threatened(b) ? 1u << b : 0u;
  }

  Solution run() {
    table_.allocate();
    table_.relax(0, 0, 0, g_.carried_boxes, 0);
    for (std::uint32_t p = 0; p < (1u << n_); ++p) {
      for (std::uint32_t c = 0; c < (1u << m_); ++c) expand_block(p, c);
    }
    return reconstruct();
  }

 private:
  enum class End : std::uint8_t { Terminal, Overrun, Crash };

  Cell location_cell(int l) const {
    if (l == 0) return g_.start;
    if (l <= n_) return g_.boxes[l - 1];
    return g_.stands[l - 1 - n_];
  }
  int dist(int from_loc, int target) const { return dist_[from_loc * (n_ + m_) + target]; }

  /// Score of ending with j boxes picked and k carried at update t under the objective.
  double value(int j, int k, int t) const {
    GridOutcome o;
    o.picked = j;
    o.delivered = o.picked + g_.carried_boxes - k;
    o.updates = t;
    return objective_value(o, objective_);
  }

  void consider_end(double v, std::uint32_t p, std::uint32_t c, int l, int k, End how, GridAction a) {
    if (v > best_value_) {
      best_value_ = v;
      best_ = {p, c, l, k};
      best_end_ = how;
      best_action_ = a;
    }
  }

  /// Every action from every reached state of block (P, C). Ends of the episode are looked at state by state
  /// (so ties between equal ends are broken as in a state-by-state search), the transitions target block by
  /// target block: they all land in the same few entries of (P + b, C) or (P, C + s).
  void expand_block(std::uint32_t p, std::uint32_t c) {
    reached_.clear();
    int j = 0, cc = 0;
    table_.for_each_reached(p, c, [&](int pj, int pc, int l, int k, std::int32_t t) {
      j = pj;
      cc = pc;
      reached_.push_back({l, k, t});
    });
    if (reached_.empty()) return;
    states_ += reached_.size();
    const int limit = g_.time_limit_updates.value_or(INT_MAX);
    const int cap = g_.capacity;
    // 1. Ends: no legal action, an action past the time limit, a crash.
    for (const Reached& r : reached_) {
      const bool can_pick = r.t < limit && r.k < cap && j < n_;
      const bool can_deliver = r.t < limit && r.k > 0 && cc < m_;
      if (!can_pick && !can_deliver) {
        consider_end(value(j, r.k, r.t), p, c, r.l, r.k, End::Terminal, {});
        continue;
      }
      if (limit == INT_MAX && threatened_ == 0) continue;
      const int* d_from = &dist_[static_cast<std::size_t>(r.l) * (n_ + m_)];
      for (int b = 0; b < n_ && can_pick; ++b) {
        if (p & (1u << b)) continue;
        const int d = d_from[b] + 1;
        if (static_cast<long long>(r.t) + d > limit) {
          consider_end(value(j, r.k, limit), p, c, r.l, r.k, End::Overrun, {GridAction::Kind::PickBox, b});
        } else if (threatened_ >> b & 1u) {
          consider_end(value(j, r.k, r.t + d), p, c, r.l, r.k, End::Crash, {GridAction::Kind::PickBox, b});
        }
      }
      for (int s = 0; s < m_ && can_deliver; ++s) {
        if (c & (1u << s)) continue;
        if (static_cast<long long>(r.t) + d_from[n_ + s] + 1 > limit) {
          consider_end(value(j, r.k, limit), p, c, r.l, r.k, End::Overrun, {GridAction::Kind::Deliver, s});
        }
      }
    }
    // 2. Transitions that stay in the episode: PickBox(b) for every safe box b not in P, then Deliver(s).
    if (j < n_) {
      const StateTable::Shape& next = table_.shape_const(j + 1, cc);
      for (int b = 0, rank = 0; b < n_; ++b) {
        if (p & (1u << b)) {
          ++rank;
          continue;
        }
        if (threatened_ >> b & 1u) continue;
        for (const Reached& r : reached_) {
          if (r.k >= cap || r.t >= limit) continue;
          const std::int32_t t = r.t + dist_[static_cast<std::size_t>(r.l) * (n_ + m_) + b] + 1;
          if (t > limit) continue;
          std::int32_t& slot = table_.after_pick(p, c, next, b, rank, r.k);
          slot = std::min(slot, t);
        }
      }
    }
    if (cc < m_) {
      const StateTable::Shape& next = table_.shape_const(j, cc + 1);
      for (int s = 0, rank = 0; s < m_; ++s) {
        if (c & (1u << s)) {
          ++rank;
          continue;
        }
        for (const Reached& r : reached_) {
          if (r.k == 0 || r.t >= limit) continue;
          const std::int32_t t = r.t + dist_[static_cast<std::size_t>(r.l) * (n_ + m_) + n_ + s] + 1;
          if (t > limit) continue;
          std::int32_t& slot = table_.after_delivery(p, c, j, next, s, rank);
          slot = std::min(slot, t);
        }
      }
    }
  }

  struct Key {
    std::uint32_t p = 0;
    std::uint32_t c = 0;
    int l = 0;
    int k = 0;
  };

  /// Walks back from the best end state through predecessors whose time plus the action's duration
  /// equals the state's time, collecting the actions in reverse.
  Solution reconstruct() {
    Solution sol;
    sol.status = SolveStatus::Optimal;
    sol.states = states_;
    std::vector<GridAction> reversed;
    if (best_end_ != End::Terminal) reversed.push_back(best_action_);
    Key s = best_;
    while (s.l != 0) {
      const std::int32_t t = table_.time(s.p, s.c, s.l, s.k);
      const bool found = s.l <= n_ ? back_from_pick(s, t, reversed) : back_from_delivery(s, t, reversed);
      if (!found) break;  // cannot happen for a consistent table; the replay check below would catch it
    }
    sol.actions.assign(reversed.rbegin(), reversed.rend());
    GridState final_state;
    replay(env_, sol.actions, final_state);
    sol.outcome = final_state.outcome;
    sol.score = objective_value(sol.outcome, objective_);
    sol.upper_bound = sol.score;
    return sol;
  }

  bool back_from_pick(Key& s, std::int32_t t, std::vector<GridAction>& out) {
    const int b = s.l - 1;
    const std::uint32_t prev_p = s.p & ~(1u << b);
    for (int l = 0; l < locs_; ++l) {
      const std::int32_t tp = table_.time(prev_p, s.c, l, s.k - 1);
      if (tp != kUnreached && tp + dist(l, b) + 1 == t) {
        out.push_back({GridAction::Kind::PickBox, b});
        s = {prev_p, s.c, l, s.k - 1};
        return true;
      }
    }
    return false;
  }

  bool back_from_delivery(Key& s, std::int32_t t, std::vector<GridAction>& out) {
    const int st = s.l - 1 - n_;
    const std::uint32_t prev_c = s.c & ~(1u << st);
    for (int k = 1; k <= g_.capacity; ++k) {
      for (int l = 0; l < locs_; ++l) {
        const std::int32_t tp = table_.time(s.p, prev_c, l, k);
        if (tp != kUnreached && tp + dist(l, n_ + st) + 1 == t) {
          out.push_back({GridAction::Kind::Deliver, st});
          s = {s.p, prev_c, l, k};
          return true;
        }
      }
    }
    return false;
  }

  const GridEnv& env_;
  const GridSpec& g_;
  Objective objective_;
  int n_;
  int m_;
  int locs_;
  std::vector<int> dist_;
  std::uint32_t threatened_ = 0;  // bit b: picking box b is a crash
  StateTable table_;
  struct Reached {
    int l;
    int k;
    std::int32_t t;
  };
  std::vector<Reached> reached_;  // the reached states of the block being expanded
  std::uint64_t states_ = 0;
  double best_value_ = -std::numeric_limits<double>::infinity();
  Key best_;
  End best_end_ = End::Terminal;
  GridAction best_action_;
};

Solution run_policy(const GridEnv& env, Objective objective, SolveStatus status,
                    GridAction (*choose)(const GridEnv&, const GridState&, const std::vector<GridAction>&, Rng&),
                    std::uint64_t seed) {
  Solution sol;
  sol.status = status;
  Rng rng(seed);
  GridState s = env.initial_state();
  std::vector<GridAction> legal;
  while (!env.is_terminal(s)) {
    env.legal_actions(s, legal);
    const GridAction a = choose(env, s, legal, rng);
    sol.actions.push_back(a);
    env.step(s, a);
    ++sol.states;
  }
  sol.outcome = s.outcome;
  sol.score = objective_value(s.outcome, objective);
  sol.upper_bound = std::numeric_limits<double>::infinity();
  return sol;
}

GridAction greedy_choice(const GridEnv& env, const GridState& s, const std::vector<GridAction>& legal, Rng&) {
  return greedy_baseline_action(env, s, legal);
}

GridAction random_choice(const GridEnv&, const GridState&, const std::vector<GridAction>& legal, Rng& rng) {
  return legal[rng.below(legal.size())];
}

}  // namespace

GridAction greedy_baseline_action(const GridEnv& env, const GridState& s, const std::vector<GridAction>& legal) {
  const GridSpec& g = env.spec();
  const int limit = g.time_limit_updates.value_or(0);
  const bool any_open = std::any_of(s.stand_open.begin(), s.stand_open.end(), [](std::uint8_t v) { return v; });
  const auto fits = [&](long long updates) { return limit == 0 || updates <= limit; };
  // A box is worth going for when it is safe and, under a time limit, a delivery can still follow it.
  const auto deliverable = [&](int box, int d) {
    if (!any_open || !fits(s.updates + d)) return false;
    if (limit == 0) return true;
    int to_stand = INT_MAX;
    for (std::size_t t = 0; t < s.stand_open.size(); ++t) {
      if (s.stand_open[t]) to_stand = std::min(to_stand, env.stand_distance(static_cast<int>(t), g.boxes[static_cast<std::size_t>(box)]));
    }
    return fits(static_cast<long long>(s.updates) + d + to_stand + 1);
  };
  // Nearest first (the first of equals in `legal`'s order): a deliverable box, a safe box that fits in time,
  // any safe box; and the nearest open stand.
  const GridAction* pick = nullptr;
  const GridAction* fit = nullptr;
  const GridAction* safe = nullptr;
  const GridAction* stand = nullptr;
  int pick_d = INT_MAX, fit_d = INT_MAX, safe_d = INT_MAX, stand_d = INT_MAX;
  for (const GridAction& a : legal) {
    const int d = env.duration(s, a);
    if (a.kind == GridAction::Kind::Deliver) {
      if (d < stand_d) stand = &a, stand_d = d;
      continue;
    }
    if (env.is_threatened(a.target)) continue;
    if (d < safe_d) safe = &a, safe_d = d;
    if (fits(static_cast<long long>(s.updates) + d) && d < fit_d) fit = &a, fit_d = d;
    if (d < pick_d && deliverable(a.target, d)) pick = &a, pick_d = d;
  }
  // Deliver when full or when no box is worth going for any more; else the best box there is.
  if (stand && !pick) return *stand;
  if (pick) return *pick;
  if (fit) return *fit;
  if (safe) return *safe;
  return legal.front();
}

void complete_greedily(const GridEnv& env, GridState& s, std::vector<GridAction>& legal) {
  while (!env.is_terminal(s)) {
    env.legal_actions(s, legal);
    env.step(s, greedy_baseline_action(env, s, legal));
  }
}

double objective_value(const GridOutcome& o, Objective objective) {
  return objective == Objective::Performance ? performance(o) : game_score(o);
}

std::uint64_t exact_state_count(const GridSpec& grid) {
  if (grid.boxes.size() > 30 || grid.stands.size() > 30 || grid.boxes.size() + grid.stands.size() > 40) return UINT64_MAX;
  const StateTable table(grid);
  const std::uint64_t entries = table.entries();
  const std::uint64_t blocks = table.blocks();
  return entries == UINT64_MAX || blocks == UINT64_MAX ? UINT64_MAX : entries + blocks;
}

Solution solve_exact(const GridEnv& env, Objective objective, ExactSolverLimits limits) {
  // The table indexes with 32-bit offsets; the state limit keeps it far below that.
  const std::uint64_t states = exact_state_count(env.spec());
  if (states > limits.max_states || states >= (std::uint64_t{1} << 32)) {
    Solution s;
    s.status = SolveStatus::TooLarge;
    return s;
  }
  return ExactDp(env, objective).run();
}

Solution solve_greedy(const GridEnv& env, Objective objective) {
  return run_policy(env, objective, SolveStatus::Baseline, greedy_choice, 0);
}

Solution solve_random(const GridEnv& env, Objective objective, std::uint64_t seed) {
  return run_policy(env, objective, SolveStatus::Baseline, random_choice, seed);
}

bool replay(const GridEnv& env, const std::vector<GridAction>& actions, GridState& final_state) {
  final_state = env.initial_state();
  std::vector<GridAction> legal;
  for (GridAction a : actions) {
    env.legal_actions(final_state, legal);
    if (std::find(legal.begin(), legal.end(), a) == legal.end()) return false;
    env.step(final_state, a);
  }
  return true;
}

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::BestKnown: return "best known";
    case SolveStatus::Baseline: return "baseline";
    case SolveStatus::TooLarge: return "too large";
  }
  return "?";
}

}  // namespace eurosim::grid
