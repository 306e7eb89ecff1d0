#include "core/field/FieldSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace eurosim::field {
namespace {

using goap::ActionKind;
using goap::FieldDomain;
using goap::PlanAction;
using goap::WorldState;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxMemo = 6'000'000;  // dominance entries kept (about 200 MB)

/// Step 3's relaxation, with the legs between every pair of action points computed once.
class Relaxation {
 public:
  explicit Relaxation(const FieldDomain& d) : d_(d) {
    const WorldState s0 = d.initial_state();
    // Items: every (type, target) pair. Predecessor points: where an action leaves the robot (the finish
    // point, with its heading when the final drive fixes it; every slot of a zone).
    for (int k = 0; k < goap::kFieldKindCount; ++k) {
      const ActionKind kind = goap::field_kind(k);
      for (int t = 0; t < d.target_count(kind); ++t) {
        const PlanAction a{kind, t};
        items_.push_back(a);
        const goap::FieldTarget& target = d.target(a);
        for (std::size_t slot = 0; slot < target.finish.size(); ++slot) {
          const Vec2 from = target.approach[slot];
          const Vec2 to = target.finish[slot];
          const bool drive = distance(from, to) > 1e-9;
          preds_.push_back({static_cast<int>(items_.size()) - 1, to, drive ? std::atan2(to.y - from.y, to.x - from.x) : 0.0, drive});
        }
      }
    }
    cluster_items();
    // Step 3a. The cheapest way into every item from every predecessor point (any slot of a zone).
    in_.assign(items_.size() * preds_.size(), kInf);
    for (std::size_t j = 0; j < items_.size(); ++j) {
      const PlanAction a = items_[j];
      const goap::FieldTarget& target = d.target(a);
      const double handling = d.config().handling_s(a.kind);
      for (std::size_t p = 0; p < preds_.size(); ++p) {
        const Pred& from = preds_[p];
        // No action follows itself: an element is acted on once, a walkway or cinema takes one load, and
        // setting a load down again needs a pick in between.
        if (from.item == static_cast<int>(j)) continue;
        double best = kInf;
        for (std::size_t slot = 0; slot < target.approach.size(); ++slot) {
          const Vec2 to = target.approach[slot];
          const double travel = from.heading_known ? d.travel_time(from.point, from.heading, to) : d.travel_time_no_turn(from.point, to);
          WorldState at = s0;
          if (!at.drops.empty() && target.zone >= 0) at.drops[static_cast<std::size_t>(target.zone)] = static_cast<int>(slot);
          const double final_drive = d.final_drive_s(at, a, d.arrival_heading(from.point, from.heading, to));
          best = std::min(best, travel + final_drive + handling);
        }
        in_[j * preds_.size() + p] = best;
      }
    }
  }

  /// Step 3b. The points the remaining actions can add to `s` in the time left, at most.
  double bound(const WorldState& s) const {
    const double left = d_.config().match_s - s.time;
    if (left <= 0.0 || s.climbed) return 0.0;
    std::vector<std::uint8_t> open(items_.size(), 0);
    for (std::size_t j = 0; j < items_.size(); ++j) open[j] = still_open(s, items_[j]) ? 1 : 0;
    const int here = cluster_at(s.robot);
    // The cheapest way into each open item, from where the robot is or from any open item; and the cheapest
    // from outside the item's cluster (the first item of a cluster is entered from outside it).
    std::vector<double> cost(items_.size(), kInf);
    std::vector<double> outside(items_.size(), kInf);
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (!open[j]) continue;
      const double now = d_.duration(s, items_[j]);
      double best = now;
      double out = cluster_[j] == here ? kInf : now;
      const double* row = &in_[j * preds_.size()];
      for (std::size_t p = 0; p < preds_.size(); ++p) {
        const int pi = preds_[p].item;
        if (!open[static_cast<std::size_t>(pi)]) continue;
        best = std::min(best, row[p]);
        if (cluster_[static_cast<std::size_t>(pi)] != cluster_[j]) out = std::min(out, row[p]);
      }
      cost[j] = best;
      outside[j] = out;
    }
    // The extra time of entering each cluster (none for the robot's own).
    std::vector<double> entry(clusters_, kInf);
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (open[j]) entry[static_cast<std::size_t>(cluster_[j])] = std::min(entry[static_cast<std::size_t>(cluster_[j])], outside[j] - cost[j]);
    }
    if (here >= 0) entry[static_cast<std::size_t>(here)] = 0.0;
    for (double& e : entry) e = std::isfinite(e) ? std::max(0.0, e) : 0.0;
    return knapsack(s, open, cost, entry, left);
  }

 private:
  struct Pred {
    int item;
    Vec2 point;
    double heading;
    bool heading_known;
  };
  struct Unit {
    double points;
    double seconds;
    int cluster;  ///< -1: needs no visit of its own (what the robot holds); kSpotlightGroup: the spotlight
  };
  static constexpr int kSpotlightGroup = -2;

  /// Single-link clusters of the items whose points lie within kClusterMm of each other.
  void cluster_items() {
    constexpr double kClusterMm = 250.0;
    cluster_.assign(items_.size(), -1);
    const auto point = [&](std::size_t j) { return d_.target(items_[j]).approach.front(); };
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (cluster_[j] >= 0) continue;
      cluster_[j] = clusters_;
      std::vector<std::size_t> stack{j};
      while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        for (std::size_t k = 0; k < items_.size(); ++k) {
          if (cluster_[k] < 0 && distance(point(i), point(k)) <= kClusterMm) {
            cluster_[k] = clusters_;
            stack.push_back(k);
          }
        }
      }
      ++clusters_;
    }
  }

  /// The cluster of the item whose finish point the robot stands on, or -1 (the start).
  int cluster_at(Vec2 p) const {
    for (const Pred& q : preds_) {
      if (distance(q.point, p) < 1.0) return cluster_[static_cast<std::size_t>(q.item)];
    }
    return -1;
  }

  bool still_open(const WorldState& s, PlanAction a) const {
    const auto t = static_cast<std::size_t>(a.target);
    switch (a.kind) {
      case ActionKind::PickStand: return s.box_available[t] != 0;
      case ActionKind::PickBulb: return s.bulb_available[t] != 0;
      case ActionKind::PickCup: return s.cup_available[t] != 0;
      case ActionKind::CollectPopcorn: return s.machine_popcorn[t] > 0;
      case ActionKind::DeliverCup: return s.depot_open[t] != 0;
      case ActionKind::FlipClapper: return s.clapper_open[t] != 0;
      case ActionKind::LayCarpet: return s.walkway_open[t] != 0 && s.carpets_left > 0;
      default: return true;  // building areas, the basket, climbing
    }
  }

  double min_cost(const std::vector<double>& cost, ActionKind k) const {
    double best = kInf;
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (items_[j].kind == k) best = std::min(best, cost[j]);
    }
    return best;
  }

  /// The units of work still possible, each with its points, time and cluster.
  std::vector<Unit> units(const WorldState& s, const std::vector<std::uint8_t>& open, const std::vector<double>& cost,
                          double& spot_setup) const {
    const RobotCapabilities& caps = d_.capabilities();
    const double build = min_cost(cost, ActionKind::BuildSpotlight);
    const double outlet = std::min(min_cost(cost, ActionKind::DeliverCup), min_cost(cost, ActionKind::EmptyPopcorn));
    const bool cup = s.carried_cups > 0 || std::count(s.cup_available.begin(), s.cup_available.end(), 1) > 0;
    std::vector<Unit> out;
    int stands = s.carried;
    std::vector<std::pair<double, int>> carpets;
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (!open[j] || !std::isfinite(cost[j])) continue;
      const PlanAction a = items_[j];
      const double c = cost[j];
      const int k = cluster_[j];
      switch (a.kind) {
        case ActionKind::PickStand:  // its own pick and its share of a stack's delivery
          if (std::isfinite(build)) out.push_back({2.0, c + build / caps.stand_capacity, k});
          ++stands;
          break;
        case ActionKind::PickCup:
          if (std::isfinite(outlet)) out.push_back({static_cast<double>(d_.map().element(d_.element_of(a)).popcorn), c + outlet, k});
          break;
        case ActionKind::CollectPopcorn:
          if (std::isfinite(outlet) && cup) {
            out.push_back({static_cast<double>(std::min(s.machine_popcorn[static_cast<std::size_t>(a.target)], caps.cup_capacity_popcorn)), c, k});
          }
          break;
        case ActionKind::FlipClapper: out.push_back({5.0, c, k}); break;
        case ActionKind::LayCarpet: carpets.emplace_back(c, k); break;
        case ActionKind::Climb: out.push_back({15.0, c, k}); break;
        default: break;
      }
    }
    // Carpets: only as many as are left, the cheapest walkways.
    std::sort(carpets.begin(), carpets.end());
    for (std::size_t i = 0; i < carpets.size() && static_cast<int>(i) < s.carpets_left; ++i) out.push_back({12.0, carpets[i].first, carpets[i].second});
    // What the robot holds: the stack and the cup still have to be set down.
    if (s.carried > 0 && std::isfinite(build)) out.push_back({2.0 * s.carried, build, -1});
    if (s.carried_cups > 0 && s.carried_popcorn > 0 && std::isfinite(outlet)) out.push_back({static_cast<double>(s.carried_popcorn), outlet, -1});
    // The spotlight: 3 more per stand of one stack topped by the bulb. It is a group of its own, entered by
    // picking the bulb, whose units are the stands the stack still needs (the cheapest ones) at 3 + 2
    // points each: those stands may also count as plain ones above, which only loosens the bound.
    if (stands > 0 && std::isfinite(build)) {
      double bulb = s.carried_bulb > 0 ? 0.0 : kInf;
      for (std::size_t j = 0; j < items_.size(); ++j) {
        if (items_[j].kind == ActionKind::PickBulb && open[j]) bulb = std::min(bulb, cost[j]);
      }
      if (std::isfinite(bulb)) {
        spot_setup = bulb;
        std::vector<double> stand_costs;
        for (int i = 0; i < s.carried; ++i) stand_costs.push_back(0.0);
        for (std::size_t j = 0; j < items_.size(); ++j) {
          if (items_[j].kind == ActionKind::PickStand && open[j] && std::isfinite(cost[j])) stand_costs.push_back(cost[j] + build / caps.stand_capacity);
        }
        std::sort(stand_costs.begin(), stand_costs.end());
        for (std::size_t i = 0; i < stand_costs.size() && static_cast<int>(i) < caps.stand_capacity; ++i) {
          out.push_back({5.0, stand_costs[i], kSpotlightGroup});
        }
      }
    }
    return out;
  }

  /// The LP relaxation of a knapsack with a setup time per cluster (entering it): per cluster the upper
  /// concave hull of its bundles (best units first, setup included), then every hull segment by points per
  /// second, the last one fractionally.
  double knapsack(const WorldState& s, const std::vector<std::uint8_t>& open, const std::vector<double>& cost,
                  const std::vector<double>& entry, double left) const {
    std::vector<Unit> segments;  // points and seconds of each hull segment
    const auto by_ratio = [](const Unit& a, const Unit& b) { return a.points * b.seconds > b.points * a.seconds; };
    double spot_setup = 0.0;
    std::vector<Unit> all = units(s, open, cost, spot_setup);
    for (int k = kSpotlightGroup; k < clusters_; ++k) {
      std::vector<Unit> mine;
      for (const Unit& u : all) {
        if (u.cluster == k) mine.push_back(u);
      }
      if (mine.empty()) continue;
      std::sort(mine.begin(), mine.end(), by_ratio);
      const double setup = k == kSpotlightGroup ? spot_setup : k < 0 ? 0.0 : entry[static_cast<std::size_t>(k)];
      // Bundle n: the n best units with the setup. The hull from the origin through the bundles.
      std::vector<std::pair<double, double>> bundle{{0.0, 0.0}};
      for (const Unit& u : mine) bundle.push_back({bundle.back().first + u.seconds + (bundle.size() == 1 ? setup : 0.0), bundle.back().second + u.points});
      std::size_t at = 0;
      while (at + 1 < bundle.size()) {
        std::size_t best = at + 1;
        for (std::size_t n = at + 2; n < bundle.size(); ++n) {
          const double dn = bundle[n].first - bundle[at].first, pn = bundle[n].second - bundle[at].second;
          const double db = bundle[best].first - bundle[at].first, pb = bundle[best].second - bundle[at].second;
          if (pn * db > pb * dn) best = n;
        }
        segments.push_back({bundle[best].second - bundle[at].second, bundle[best].first - bundle[at].first, k});
        at = best;
      }
    }
    std::sort(segments.begin(), segments.end(), by_ratio);
    double points = 0.0;
    for (const Unit& u : segments) {
      if (u.seconds <= left) {
        points += u.points;
        left -= u.seconds;
      } else {
        points += u.points * left / u.seconds;
        break;
      }
    }
    return points;
  }

  const FieldDomain& d_;
  std::vector<PlanAction> items_;
  std::vector<Pred> preds_;
  std::vector<int> cluster_;  // per item
  int clusters_ = 0;
  std::vector<double> in_;  // items × predecessor points
};

/// What the load held in `s` scores when set down (without a spotlight's choice of area).
double held_value(const WorldState& s) {
  return 2.0 * s.carried + (s.carried_bulb > 0 ? 3.0 * s.carried : 0.0) + (s.carried_cups > 0 ? s.carried_popcorn : 0.0);
}

/// Step 1: beam search, the best complete plan it meets.
std::vector<PlanAction> beam(const FieldDomain& d, const WorldState& start, int width) {
  struct Entry {
    WorldState s;
    std::vector<PlanAction> plan;
    double key;
  };
  std::vector<Entry> layer{{start, {}, 0.0}};
  std::vector<PlanAction> best;
  double best_points = -1.0;
  std::vector<PlanAction> cand;
  while (!layer.empty()) {
    std::vector<Entry> next;
    std::unordered_map<std::uint64_t, std::size_t> seen;
    for (const Entry& e : layer) {
      d.candidates(e.s, cand);
      if (cand.empty() && e.s.score > best_points) {
        best_points = e.s.score;
        best = e.plan;
      }
      for (const PlanAction a : cand) {
        Entry n{e.s, e.plan, 0.0};
        d.apply(n.s, a);
        n.plan.push_back(a);
        // Points so far and what the held load will add, less a little for the time used.
        n.key = n.s.score + held_value(n.s) - 0.01 * n.s.time;
        const std::uint64_t h = goap::configuration_hash(n.s);
        auto it = seen.find(h);
        if (it != seen.end()) {
          if (next[it->second].key >= n.key) continue;
          next[it->second] = std::move(n);
          continue;
        }
        seen.emplace(h, next.size());
        next.push_back(std::move(n));
      }
    }
    std::stable_sort(next.begin(), next.end(), [](const Entry& a, const Entry& b) { return a.key > b.key; });
    if (static_cast<int>(next.size()) > width) next.resize(static_cast<std::size_t>(width));
    layer = std::move(next);
  }
  return best;
}

/// Step 2: depth-first branch and bound.
class BranchAndBound {
 public:
  BranchAndBound(const FieldDomain& d, const Relaxation& r, const FieldSolveConfig& c) : d_(d), r_(r), c_(c) {}

  void run(const WorldState& start, double root_bound, std::vector<PlanAction> incumbent, double incumbent_points) {
    best_ = std::move(incumbent);
    best_points_ = incumbent_points;
    open_bound_ = -kInf;
    std::vector<PlanAction> path;
    dfs(start, root_bound, path);
  }

  const std::vector<PlanAction>& best() const { return best_; }
  double best_points() const { return best_points_; }
  /// The largest bound of a subtree left unsearched (−inf when the search finished).
  double open_bound() const { return open_bound_; }
  std::uint64_t nodes = 0, pruned_bound = 0, pruned_dominance = 0;
  std::string stopped;

 private:
  struct Child {
    PlanAction action;
    WorldState state;
    double bound;
  };

  bool out_of_budget() {
    if (!stopped.empty()) return true;
    if (nodes >= c_.max_nodes) stopped = "node limit";
    if (c_.out_of_time && nodes % 1024 == 0 && c_.out_of_time(c_.user)) stopped = "time limit";
    if (c_.progress && nodes % 65536 == 0) c_.progress(c_.user, nodes, best_points_, std::max(best_points_, open_bound_));
    return !stopped.empty();
  }

  /// True when a state with this configuration was reached before as early and with as many points.
  bool dominated(const WorldState& s) {
    const std::uint64_t key = goap::configuration_hash(s);
    auto it = memo_.find(key);
    if (it == memo_.end()) {
      if (memo_.size() < kMaxMemo) memo_.emplace(key, std::make_pair(s.time, s.score));
      return false;
    }
    auto& [t, points] = it->second;
    if (t <= s.time + 1e-9 && points >= s.score - 1e-9) return true;
    if (s.time <= t && s.score >= points) it->second = {s.time, s.score};
    return false;
  }

  /// `limit`: the bound of `s`'s subtree (a parent's bound also holds for its children).
  void dfs(const WorldState& s, double limit, std::vector<PlanAction>& path) {
    ++nodes;
    if (s.score > best_points_ + 1e-9) {
      best_points_ = s.score;
      best_ = path;
    }
    std::vector<PlanAction> cand;
    d_.candidates(s, cand);
    std::vector<Child> children;
    children.reserve(cand.size());
    for (const PlanAction a : cand) {
      Child c{a, s, 0.0};
      d_.apply(c.state, a);
      c.bound = std::min(limit, c.state.score + r_.bound(c.state));
      children.push_back(std::move(c));
    }
    std::stable_sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.bound > b.bound; });
    for (std::size_t i = 0; i < children.size(); ++i) {
      const Child& c = children[i];
      // Points are whole numbers: a child must be able to beat the best plan by one.
      if (std::floor(c.bound + 1e-6) < best_points_ + 1.0) {
        pruned_bound += children.size() - i;
        return;  // sorted: the rest is no better
      }
      if (out_of_budget()) {
        open_bound_ = std::max(open_bound_, c.bound);
        return;
      }
      if (dominated(c.state)) {
        ++pruned_dominance;
        continue;
      }
      path.push_back(c.action);
      dfs(c.state, c.bound, path);
      path.pop_back();
    }
  }

  const FieldDomain& d_;
  const Relaxation& r_;
  const FieldSolveConfig& c_;
  std::vector<PlanAction> best_;
  double best_points_ = 0.0;
  double open_bound_ = -kInf;
  std::unordered_map<std::uint64_t, std::pair<double, double>> memo_;
};

}  // namespace

std::vector<goap::PlanStep> replay(const FieldDomain& domain, const WorldState& start, const std::vector<PlanAction>& actions,
                                   int* failed) {
  std::vector<goap::PlanStep> steps;
  WorldState s = start;
  if (failed) *failed = -1;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (!domain.applicable(s, actions[i])) {
      if (failed) *failed = static_cast<int>(i);
      break;
    }
    goap::PlanStep step;
    step.action = actions[i];
    step.target = domain.target_name(actions[i]);
    step.start_time = s.time;
    const goap::ActionOutcome o = domain.apply(s, actions[i]);
    step.duration = o.duration;
    step.reward = o.reward;
    steps.push_back(step);
  }
  return steps;
}

double remaining_points_bound(const FieldDomain& domain, const WorldState& s) { return Relaxation(domain).bound(s); }

FieldSolution solve_field(const FieldDomain& domain, const WorldState& start, const FieldSolveConfig& config) {
  FieldSolution out;
  const Relaxation relaxation(domain);
  out.root_bound = start.score + relaxation.bound(start);
  // Step 1. A first plan from the beam.
  const std::vector<PlanAction> first = beam(domain, start, std::max(1, config.beam_width));
  const std::vector<goap::PlanStep> first_steps = replay(domain, start, first);
  out.beam_points = start.score;
  for (const goap::PlanStep& s : first_steps) out.beam_points += s.reward;
  // Step 2. Branch and bound from it.
  BranchAndBound bnb(domain, relaxation, config);
  bnb.run(start, out.root_bound, first, out.beam_points);
  out.steps = replay(domain, start, bnb.best());
  out.points = bnb.best_points();
  out.nodes = bnb.nodes;
  out.pruned_by_bound = bnb.pruned_bound;
  out.pruned_by_dominance = bnb.pruned_dominance;
  out.stopped = bnb.stopped;
  out.optimal = bnb.stopped.empty();
  out.bound = out.optimal ? out.points : std::max(out.points, std::floor(std::min(out.root_bound, bnb.open_bound()) + 1e-6));
  return out;
}

}  // namespace eurosim::field
