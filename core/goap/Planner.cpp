#include "core/goap/Planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace eurosim::goap {
namespace {

struct Node {
  WorldState state;
  double g = 0.0;
  int parent = -1;
  PlanAction action;
  int depth = 0;
};

struct OpenEntry {
  double key1;
  double key2;
  int node;
  bool operator>(const OpenEntry& o) const {
    if (key1 != o.key1) return key1 > o.key1;
    if (key2 != o.key2) return key2 > o.key2;
    return node > o.node;  // first generated first: deterministic order
  }
};

/// The end-of-match goal maximises the domain's objective (cost = the domain's cost, −reward on the grid);
/// every other goal is reached as fast as possible (cost = duration).
double step_cost(const Goal& goal, const ActionOutcome& o) {
  return goal.kind == Goal::Kind::EndOfMatch ? o.cost : o.duration;
}

class Search {
 public:
  Search(const Domain& d, const WorldState& start, const PlanRequest& r) : d_(d), start_(start), r_(r) {}

  PlanResult run() {
    if (r_.heuristic == HeuristicKind::Policy) return run_policy();
    nodes_.push_back({start_, 0.0, -1, {}, 0});
    push(0, 0.0);
    best_g_[configuration_hash(start_)] = 0.0;
    std::vector<PlanAction> actions;
    while (!open_.empty()) {
      // Step 1. Budget: node count, and the caller's clock every 256 expansions.
      if (stats_.expanded >= r_.budget.max_expanded || out_of_time()) return finish_out_of_budget();
      const OpenEntry top = open_.top();
      open_.pop();
      const Node& node = nodes_[static_cast<std::size_t>(top.node)];
      if (node.g > best_g_[configuration_hash(node.state)]) continue;  // a better way here was found since
      // Step 2. Goal test on expansion: under an admissible heuristic the first goal expanded is optimal.
      if (r_.goal.satisfied(d_, start_, node.state)) return finish(top.node, PlanStatus::Found);
      ++stats_.expanded;
      track_most_promising(top);
      // Step 3. Generate the children whose preconditions hold.
      d_.candidates(node.state, actions);
      for (PlanAction a : actions) expand_child(top.node, a);
    }
    if (best_complete_ >= 0) return finish(best_complete_, PlanStatus::Found);
    return finish(-1, PlanStatus::NoPlan);
  }

 private:
  void expand_child(int parent, PlanAction a) {
    Node child = nodes_[static_cast<std::size_t>(parent)];
    child.parent = parent;
    child.action = a;
    child.depth += 1;
    const ActionOutcome o = d_.apply(child.state, a);
    child.g += step_cost(r_.goal, o);
    ++stats_.generated;
    const std::uint64_t key = configuration_hash(child.state);
    auto it = best_g_.find(key);
    if (it != best_g_.end() && it->second <= child.g) return;
    best_g_[key] = child.g;
    const double q = r_.heuristic == HeuristicKind::Policy ? r_.rater->q(nodes_[static_cast<std::size_t>(parent)].state, a) : 0.0;
    nodes_.push_back(std::move(child));
    const int id = static_cast<int>(nodes_.size()) - 1;
    const Node& n = nodes_.back();
    // The policy search goes deepest first, so a child is goal-tested when it is expanded, which comes
    // next; testing every child here as well would cost a goal test per candidate (on the field, whether
    // any action still applies).
    if (r_.heuristic != HeuristicKind::Policy && r_.goal.satisfied(d_, start_, n.state) &&
        (best_complete_ < 0 || n.g < nodes_[static_cast<std::size_t>(best_complete_)].g)) {
      best_complete_ = id;
    }
    push(id, q);
  }

  /// The policy search: depth first along the highest Q, backtracking on dead ends. The same order as the
  /// best-first loop with the key (−depth, −Q, generation order), but a child is only made (its state
  /// copied, the action applied) when it is its turn: along a plan to the end, one child per decision.
  PlanResult run_policy() {
    struct Pending {
      double depth_key;  // −depth: deepest first
      double q_key;      // −Q: the highest Q first; NaN (cannot rate) last
      std::uint64_t seq; // generation order
      int parent;
      PlanAction action;
      bool operator>(const Pending& o) const {
        if (depth_key != o.depth_key) return depth_key > o.depth_key;
        if (q_key != o.q_key) return q_key > o.q_key;
        return seq > o.seq;
      }
    };
    std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending;
    std::uint64_t seq = 0;
    nodes_.push_back({start_, 0.0, -1, {}, 0});
    best_g_[configuration_hash(start_)] = 0.0;
    std::vector<PlanAction> actions;
    int current = 0;
    while (current >= 0) {
      if (stats_.expanded >= r_.budget.max_expanded || out_of_time()) return finish_out_of_budget();
      const Node& node = nodes_[static_cast<std::size_t>(current)];
      if (r_.goal.satisfied(d_, start_, node.state)) return finish(current, PlanStatus::Found);
      ++stats_.expanded;
      if (most_promising_ < 0 || node.depth > nodes_[static_cast<std::size_t>(most_promising_)].depth) most_promising_ = current;
      d_.candidates(node.state, actions);
      for (PlanAction a : actions) {
        const double q = r_.rater->q(node.state, a);
        pending.push({-static_cast<double>(node.depth + 1), std::isnan(q) ? std::numeric_limits<double>::infinity() : -q, seq++, current, a});
        ++stats_.generated;
      }
      // Step 2. Make the next child whose configuration was not reached as cheaply before.
      current = -1;
      while (!pending.empty() && current < 0) {
        const Pending next = pending.top();
        pending.pop();
        Node child = nodes_[static_cast<std::size_t>(next.parent)];
        child.parent = next.parent;
        child.action = next.action;
        child.depth += 1;
        const ActionOutcome o = d_.apply(child.state, next.action);
        child.g += step_cost(r_.goal, o);
        const std::uint64_t key = configuration_hash(child.state);
        const auto it = best_g_.find(key);
        if (it != best_g_.end() && it->second <= child.g) continue;
        best_g_[key] = child.g;
        nodes_.push_back(std::move(child));
        current = static_cast<int>(nodes_.size()) - 1;
      }
    }
    return finish(-1, PlanStatus::NoPlan);
  }

  void push(int id, double q) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    if (r_.heuristic == HeuristicKind::Policy) {
      // Deepest first, then the highest Q; actions the policy cannot rate (NaN) come last.
      open_.push({-static_cast<double>(n.depth), std::isnan(q) ? std::numeric_limits<double>::infinity() : -q, id});
    } else {
      open_.push({n.g + d_.cost_lower_bound(n.state, r_.goal, start_), -static_cast<double>(n.depth), id});
    }
  }

  bool out_of_time() const {
    return r_.budget.out_of_time != nullptr && stats_.expanded % 256 == 255 && r_.budget.out_of_time(r_.budget.user);
  }

  void track_most_promising(const OpenEntry& e) {
    if (most_promising_ < 0 || e.key1 < promising_key_.first ||
        (e.key1 == promising_key_.first && e.key2 < promising_key_.second)) {
      most_promising_ = e.node;
      promising_key_ = {e.key1, e.key2};
    }
  }

  PlanResult finish_out_of_budget() {
    if (best_complete_ >= 0) return finish(best_complete_, PlanStatus::Partial);
    return finish(most_promising_ >= 0 ? most_promising_ : 0, PlanStatus::BudgetExhausted);
  }

  /// Rebuilds the step list by replaying the actions from the start, which also re-checks every
  /// precondition and records times, rewards and (with a rater) Q-values.
  PlanResult finish(int id, PlanStatus status) {
    PlanResult result;
    result.status = status;
    result.stats = stats_;
    std::vector<PlanAction> actions;
    for (int n = id; n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
      actions.push_back(nodes_[static_cast<std::size_t>(n)].action);
    }
    std::reverse(actions.begin(), actions.end());
    WorldState s = start_;
    for (PlanAction a : actions) {
      PlanStep step;
      step.action = a;
      step.target = d_.target_name(a);
      step.start_time = s.time;
      if (r_.rater) step.q = r_.rater->q(s, a);
      const ActionOutcome o = d_.apply(s, a);
      step.duration = o.duration;
      step.reward = o.reward;
      result.cost += step_cost(r_.goal, o);
      result.reward += o.reward;
      result.steps.push_back(step);
    }
    return result;
  }

  const Domain& d_;
  const WorldState& start_;
  const PlanRequest& r_;
  std::vector<Node> nodes_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
  std::unordered_map<std::uint64_t, double> best_g_;
  SearchStats stats_;
  int best_complete_ = -1;
  int most_promising_ = -1;
  std::pair<double, double> promising_key_{0.0, 0.0};
};

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Found: return "found";
    case PlanStatus::Partial: return "partial";
    case PlanStatus::NoPlan: return "no plan";
    case PlanStatus::BudgetExhausted: return "budget exhausted";
  }
  return "?";
}

namespace {

/// The policy's plan with a look-ahead at the first decision (PlanRequest::lookahead).
PlanResult plan_with_lookahead(const Domain& domain, const WorldState& start, const PlanRequest& request) {
  PlanRequest rest = request;
  rest.lookahead = 0;
  if (request.goal.satisfied(domain, start, start)) return Search(domain, start, rest).run();
  std::vector<PlanAction> actions;
  domain.candidates(start, actions);
  std::vector<std::pair<double, PlanAction>> ranked;  // (Q, action), highest first; unrated last
  for (PlanAction a : actions) {
    const double q = request.rater->q(start, a);
    ranked.push_back({std::isnan(q) ? -std::numeric_limits<double>::infinity() : q, a});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  if (ranked.size() > static_cast<std::size_t>(request.lookahead)) ranked.resize(static_cast<std::size_t>(request.lookahead));
  PlanResult best;
  best.status = PlanStatus::NoPlan;
  double best_reward = -std::numeric_limits<double>::infinity();
  SearchStats stats;
  for (const auto& [q, a] : ranked) {
    WorldState after = start;
    const ActionOutcome o = domain.apply(after, a);
    PlanResult tail = Search(domain, after, rest).run();
    stats.expanded += tail.stats.expanded + 1;
    stats.generated += tail.stats.generated + actions.size();
    if (tail.status != PlanStatus::Found && !(tail.status == PlanStatus::NoPlan && rest.goal.satisfied(domain, start, after))) continue;
    const double reward = o.reward + tail.reward;
    if (reward <= best_reward) continue;
    best_reward = reward;
    PlanStep first;
    first.action = a;
    first.target = domain.target_name(a);
    first.start_time = start.time;
    first.q = request.rater->q(start, a);
    first.duration = o.duration;
    first.reward = o.reward;
    best = std::move(tail);
    best.status = PlanStatus::Found;
    best.steps.insert(best.steps.begin(), first);
    best.cost += step_cost(request.goal, o);
    best.reward += o.reward;
  }
  if (best.steps.empty()) return Search(domain, start, rest).run();
  best.stats = stats;
  return best;
}

}  // namespace

PlanResult plan(const Domain& domain, const WorldState& start, const PlanRequest& request) {
  if (request.heuristic == HeuristicKind::Policy && request.rater == nullptr) {
    PlanResult r;
    r.status = PlanStatus::NoPlan;
    return r;
  }
  if (request.heuristic == HeuristicKind::Policy && request.lookahead > 1) return plan_with_lookahead(domain, start, request);
  return Search(domain, start, request).run();
}

int first_invalid_step(const Domain& domain, const WorldState& s, const std::vector<PlanStep>& steps) {
  WorldState state = s;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!domain.applicable(state, steps[i].action)) return static_cast<int>(i);
    domain.apply(state, steps[i].action);
  }
  return -1;
}

PlanResult replan(const Domain& domain, const WorldState& s, const PlanResult& previous, std::size_t next_step,
                  const PlanRequest& request) {
  if (previous.status == PlanStatus::Found && next_step <= previous.steps.size()) {
    PlanResult kept;
    kept.status = PlanStatus::Found;
    kept.steps.assign(previous.steps.begin() + static_cast<std::ptrdiff_t>(next_step), previous.steps.end());
    WorldState end = s;
    bool valid = true;
    for (PlanStep& step : kept.steps) {
      if (!domain.applicable(end, step.action)) {
        valid = false;
        break;
      }
      step.start_time = end.time;
      const ActionOutcome o = domain.apply(end, step.action);
      step.duration = o.duration;
      step.reward = o.reward;
      kept.cost += step_cost(request.goal, o);
      kept.reward += o.reward;
    }
    if (valid && request.goal.satisfied(domain, s, end)) {
      kept.stats.reused = true;
      return kept;
    }
  }
  return plan(domain, s, request);
}

const Goal& choose_goal(const std::vector<Goal>& goals, bool by_value) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < goals.size(); ++i) {
    const bool better = by_value ? goals[i].value > goals[best].value : goals[i].priority > goals[best].priority;
    if (better) best = i;
  }
  return goals.at(best);
}

}  // namespace eurosim::goap
