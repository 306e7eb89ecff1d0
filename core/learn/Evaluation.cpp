#include "core/learn/Evaluation.h"

#include "core/learn/Training.h"

namespace eurosim::learn {
namespace {

/// The optimum of one map under the given rewards (the search's bound counts the full-stand bonus), solved
/// once and shared by every policy with those rewards; beyond the exact solver the policies' own episodes
/// (`starts`) start the local search too, so the best known is never below a policy evaluated beside it.
class OptimumCache {
 public:
  OptimumCache(grid::Objective objective, grid::ExactSolverLimits limits) : objective_(objective), limits_(limits) {}

  const grid::Solution& get(const grid::GridEnv& env, const std::vector<std::vector<grid::GridAction>>& starts) {
    for (const Entry& e : entries_) {
      if (e.rewards.crash_penalty == env.rewards().crash_penalty &&
          e.rewards.full_stand_bonus == env.rewards().full_stand_bonus) {
        return e.solution;
      }
    }
    grid::SearchOptions search;
    search.starts = starts;
    entries_.push_back({env.rewards(), grid::solve_best(env, objective_, limits_, search)});
    return entries_.back().solution;
  }

 private:
  struct Entry {
    grid::GridRewardConfig rewards;
    grid::Solution solution;
  };
  grid::Objective objective_;
  grid::ExactSolverLimits limits_;
  std::vector<Entry> entries_;
};

}  // namespace

Evaluation evaluate_policies(const std::vector<Policy>& policies, const std::vector<TrainMap>& maps,
                             grid::Objective objective, grid::ExactSolverLimits limits) {
  Evaluation out;
  out.objective = objective;
  for (const TrainMap& m : maps) out.map_names.push_back(m.name);
  out.policies.resize(policies.size());
  // Step 1. Every (policy, map): the greedy episode and the map's optimum, solved once per map and rewards.
  for (std::size_t j = 0; j < maps.size(); ++j) {
    OptimumCache optima(objective, limits);
    std::vector<double> scores, gaps;
    std::vector<std::vector<grid::GridAction>> episodes(policies.size());
    std::vector<grid::GridState> ends;
    for (std::size_t i = 0; i < policies.size(); ++i) {
      const grid::GridEnv env(maps[j].grid, policies[i].rewards);
      ends.push_back(play_greedy(policies[i].q, env, policies[i].features, &episodes[i]));
    }
    for (std::size_t i = 0; i < policies.size(); ++i) {
      const Policy& p = policies[i];
      const grid::GridEnv env(maps[j].grid, p.rewards);
      std::vector<std::vector<grid::GridAction>> starts;
      for (std::size_t k = 0; k < policies.size(); ++k) {
        if (policies[k].rewards.crash_penalty == p.rewards.crash_penalty &&
            policies[k].rewards.full_stand_bonus == p.rewards.full_stand_bonus) {
          starts.push_back(episodes[k]);
        }
      }
      PolicyOnMap cell;
      cell.final_state = ends[i];
      cell.score = grid::objective_value(cell.final_state.outcome, objective);
      cell.optimum = optima.get(env, starts);
      cell.gap = cell.optimum.score - cell.score;
      scores.push_back(cell.score);
      gaps.push_back(cell.gap);
      out.policies[i].maps.push_back(std::move(cell));
    }
    // Step 2. Per map, across policies: the boxes of a box plot over runs.
    out.score_per_map.push_back(five_number_summary(scores));
    out.gap_per_map.push_back(five_number_summary(gaps));
  }
  // Step 3. Per policy, across maps.
  for (PolicyEvaluation& e : out.policies) {
    std::vector<double> scores, gaps;
    for (const PolicyOnMap& c : e.maps) {
      scores.push_back(c.score);
      gaps.push_back(c.gap);
    }
    e.score = five_number_summary(scores);
    e.gap = five_number_summary(gaps);
  }
  return out;
}

Loaded<Evaluation> evaluate_policy_files(const std::vector<std::string>& policy_paths,
                                         const std::vector<std::string>& map_paths, grid::Objective objective,
                                         grid::ExactSolverLimits limits) {
  Loaded<Evaluation> out;
  std::vector<Policy> policies;
  for (const std::string& path : policy_paths) {
    Loaded<Policy> p = load_policy(path);
    if (!p.ok()) return {std::nullopt, p.error};
    policies.push_back(std::move(*p.value));
  }
  std::vector<TrainMap> maps;
  for (const std::string& path : map_paths) {
    Loaded<TrainMap> m = load_train_map(path);
    if (!m.ok()) return {std::nullopt, m.error};
    maps.push_back(std::move(*m.value));
  }
  out.value = evaluate_policies(policies, maps, objective, limits);
  return out;
}

}  // namespace eurosim::learn
