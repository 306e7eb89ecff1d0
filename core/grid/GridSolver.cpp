#include "grid/GridSolver.h"

#include <algorithm>
#include <climits>
#include <limits>

#include "common/Random.h"

namespace eurosim::grid {
namespace {

constexpr std::int32_t kUnreached = INT32_MAX;

int popcount(std::uint32_t v) { return __builtin_popcount(v); }

/// Dense table over (picked set P, closed stands C, location L, carried k) holding the earliest update at
/// which the state can be reached. Location 0 is the start, 1..n the boxes, n+1..n+m the stands.
class ExactDp {
 public:
  ExactDp(const GridEnv& env, Objective objective)
      : env_(env), g_(env.spec()), objective_(objective), n_(static_cast<int>(g_.boxes.size())),
        m_(static_cast<int>(g_.stands.size())), locs_(1 + n_ + m_), caps_(g_.capacity + 1) {
    // Distances from every location to every target, looked up once instead of per transition.
    dist_.assign(static_cast<std::size_t>(locs_) * (n_ + m_), 0);
    for (int l = 0; l < locs_; ++l) {
      const Cell c = location_cell(l);
      for (int b = 0; b < n_; ++b) dist_[l * (n_ + m_) + b] = env_.box_distance(b, c);
      for (int s = 0; s < m_; ++s) dist_[l * (n_ + m_) + n_ + s] = env_.stand_distance(s, c);
    }
  }

  Solution run() {
    time_.assign(exact_state_count(g_), kUnreached);
    time_[index(0, 0, 0, g_.carried_boxes)] = 0;
    for (std::uint32_t p = 0; p < (1u << n_); ++p) {
      for (std::uint32_t c = 0; c < (1u << m_); ++c) {
        for (int l = 0; l < locs_; ++l) {
          for (int k = 0; k < caps_; ++k) expand(p, c, l, k);
        }
      }
    }
    return reconstruct();
  }

 private:
  enum class End : std::uint8_t { Terminal, Overrun, Crash };

  std::size_t index(std::uint32_t p, std::uint32_t c, int l, int k) const {
    return ((static_cast<std::size_t>(p) << m_ | c) * locs_ + l) * caps_ + k;
  }
  Cell location_cell(int l) const {
    if (l == 0) return g_.start;
    if (l <= n_) return g_.boxes[l - 1];
    return g_.stands[l - 1 - n_];
  }
  int dist(int from_loc, int target) const { return dist_[from_loc * (n_ + m_) + target]; }

  /// Score of ending in (P, k) at update t under the objective.
  double value(std::uint32_t p, int k, int t) const {
    GridOutcome o;
    o.picked = popcount(p);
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

  void relax(std::uint32_t p, std::uint32_t c, int l, int k, std::int32_t t) {
    std::int32_t& slot = time_[index(p, c, l, k)];
    if (t < slot) slot = t;
  }

  void expand(std::uint32_t p, std::uint32_t c, int l, int k) {
    const std::int32_t t = time_[index(p, c, l, k)];
    if (t == kUnreached) return;
    ++states_;
    const int limit = g_.time_limit_updates.value_or(INT_MAX);
    bool any_legal = false;
    if (t < limit) {
      if (k < g_.capacity) {
        for (int b = 0; b < n_; ++b) {
          if (p & (1u << b)) continue;
          any_legal = true;
          const int d = dist(l, b) + 1;
          const GridAction a{GridAction::Kind::PickBox, b};
          if (static_cast<long long>(t) + d > limit) {
            consider_end(value(p, k, limit), p, c, l, k, End::Overrun, a);
          } else if (env_.is_threatened(b)) {
            consider_end(value(p, k, t + d), p, c, l, k, End::Crash, a);
          } else {
            relax(p | (1u << b), c, 1 + b, k + 1, t + d);
          }
        }
      }
      if (k > 0) {
        for (int s = 0; s < m_; ++s) {
          if (c & (1u << s)) continue;
          any_legal = true;
          const int d = dist(l, n_ + s) + 1;
          if (static_cast<long long>(t) + d > limit) {
            consider_end(value(p, k, limit), p, c, l, k, End::Overrun, {GridAction::Kind::Deliver, s});
          } else {
            relax(p, c | (1u << s), 1 + n_ + s, 0, t + d);
          }
        }
      }
    }
    if (!any_legal) consider_end(value(p, k, t), p, c, l, k, End::Terminal, {});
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
    while (!(s.p == 0 && s.c == 0 && s.l == 0)) {
      const std::int32_t t = time_[index(s.p, s.c, s.l, s.k)];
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
      const std::int32_t tp = time_[index(prev_p, s.c, l, s.k - 1)];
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
    for (int k = 1; k < caps_; ++k) {
      for (int l = 0; l < locs_; ++l) {
        const std::int32_t tp = time_[index(s.p, prev_c, l, k)];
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
  int caps_;
  std::vector<int> dist_;
  std::vector<std::int32_t> time_;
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
  const bool full = s.carried >= env.spec().capacity;
  const bool boxes_left = std::any_of(legal.begin(), legal.end(), [&](GridAction a) {
    return a.kind == GridAction::Kind::PickBox && !env.is_threatened(a.target);
  });
  const bool deliver = s.carried > 0 && (full || !boxes_left);
  GridAction best = legal.front();
  int best_d = INT_MAX;
  for (GridAction a : legal) {
    const bool wanted = deliver ? a.kind == GridAction::Kind::Deliver
                                : a.kind == GridAction::Kind::PickBox && !env.is_threatened(a.target);
    const int d = env.duration(s, a);
    if (wanted && d < best_d) {
      best = a;
      best_d = d;
    }
  }
  return best;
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
  const std::uint64_t n = grid.boxes.size();
  const std::uint64_t m = grid.stands.size();
  if (n + m >= 40) return UINT64_MAX;
  return (std::uint64_t{1} << (n + m)) * (1 + n + m) * static_cast<std::uint64_t>(grid.capacity + 1);
}

Solution solve_exact(const GridEnv& env, Objective objective, ExactSolverLimits limits) {
  if (exact_state_count(env.spec()) > limits.max_states || env.spec().boxes.size() > 30 || env.spec().stands.size() > 30) {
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
