#include "core/learn/Training.h"

#include <algorithm>
#include <cassert>
#include <exception>
#include <mutex>
#include <thread>

#include "core/Version.h"
#include "core/common/Hash.h"
#include "core/common/Random.h"
#include "core/world/MapFile.h"

namespace eurosim::learn {
namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

/// Bridges TrainProgress's C callback to RunCallbacks::on_progress for one run.
struct ProgressBridge {
  const RunCallbacks* callbacks;
  int run;
};

RunResult train_run(const std::vector<TrainMap>& maps, const TrainConfig& config, int run,
                    const RunCallbacks& callbacks, const std::atomic<bool>* cancel) {
  RunResult out;
  out.run = run;
  out.seed = run_seed(config.seed, run);
  TrainConfig c = config;
  c.seed = out.seed;
  ProgressBridge bridge{&callbacks, run};
  TrainProgress p;
  p.cancel = cancel;
  if (callbacks.on_progress) {
    p.every = callbacks.every;
    p.user = &bridge;
    p.callback = [](void* user, int done, int, double recent_pf) {
      const auto* b = static_cast<const ProgressBridge*>(user);
      b->callbacks->on_progress(b->run, done, recent_pf);
    };
  }
  out.result = train_sarsa(maps, c, p);
  if (!out.result.cancelled) out.greedy_pf = greedy_pf(out.result.q, config.features, maps);
  if (callbacks.on_finished) callbacks.on_finished(out);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Files.

TrainMap to_train_map(const Map& map) {
  assert(map.kind == MapKind::Grid);
  return {map.name, content_hash(serialize_map(map)), map.grid};
}

Loaded<TrainMap> load_train_map(const std::string& path) {
  Loaded<TrainMap> out;
  MapLoadResult r = load_map_file(path);
  if (!r.ok()) {
    out.error = join_lines(r.problems.format(path));
  } else if (r.map->kind != MapKind::Grid) {
    out.error = path + ": kind: training and evaluation needs a grid map, got a field map";
  } else {
    out.value = to_train_map(*r.map);
  }
  return out;
}

Loaded<Policy> load_policy(const std::string& path) {
  PolicyLoadResult r = load_policy_file(path);
  Loaded<Policy> out;
  if (r.ok()) {
    out.value = std::move(r.policy);
  } else {
    out.error = join_lines(r.problems.format(path));
  }
  return out;
}

WriteResult save_policy(const std::string& path, const Policy& policy) {
  return save_policy_file(path, policy);
}

// ---------------------------------------------------------------------------------------------------------
// Policy files of runs.

PolicyRecipe grid_recipe(const TrainConfig& config, const std::vector<TrainMap>& maps) {
  PolicyRecipe r;
  r.features = config.features;
  r.params_name = config.params_name;
  r.params = config.params;
  r.rewards = config.rewards;
  r.seed = config.seed;
  r.select_every = config.select_every;
  for (const TrainMap& m : maps) r.maps.push_back({m.name, m.hash});
  return r;
}

Policy make_policy(const PolicyRecipe& recipe, const TrainResult& result) {
  Policy p;
  p.features = recipe.features;
  p.q = result.q;
  p.params_name = recipe.params_name;
  p.params = recipe.params;
  p.rewards = recipe.rewards;
  p.seed = recipe.seed;
  p.episodes = result.episodes_run;
  p.maps = recipe.maps;
  p.curve = result.curve;
  p.program_version = version_string();
  p.status = result.diverged ? "diverged" : "ok";
  p.message = result.message;
  p.select_every = recipe.select_every;
  p.selected_episode = result.selected_episode;
  p.selected_pf = result.selected_pf;
  p.opponents = recipe.opponents;
  p.match_s = recipe.match_s;
  return p;
}

// ---------------------------------------------------------------------------------------------------------
// Runs.

std::uint64_t run_seed(std::uint64_t base_seed, int run) {
  return Rng::derive(base_seed, static_cast<std::uint64_t>(run));
}

double greedy_pf(const QFunction& q, const FeatureSet& features, const std::vector<TrainMap>& maps) {
  double sum = 0.0;
  for (const TrainMap& m : maps) {
    const grid::GridEnv env(m.grid);
    sum += performance(play_greedy(q, env, features).outcome);
  }
  return sum / static_cast<double>(maps.size());
}

std::vector<RunResult> train_runs(const std::vector<TrainMap>& maps, const TrainConfig& config, int runs,
                                  int threads, const RunCallbacks& callbacks, const std::atomic<bool>* cancel) {
  assert(runs >= 1 && !maps.empty());
  std::vector<RunResult> results(static_cast<std::size_t>(runs));
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  // Each worker takes the next run number; a run's result depends only on its number, not on who trains it.
  const auto worker = [&] {
    try {
      for (int r = next++; r < runs; r = next++) {
        results[static_cast<std::size_t>(r)] = train_run(maps, config, r, callbacks, cancel);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  const int n = std::clamp(threads, 1, runs);
  std::vector<std::thread> pool;
  for (int j = 1; j < n; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

// ---------------------------------------------------------------------------------------------------------
// Weights.

WeightMatrix weight_matrix(const std::vector<Policy>& policies, std::vector<int> column_runs) {
  WeightMatrix m;
  if (column_runs.empty()) {
    for (int i = 0; i < static_cast<int>(policies.size()); ++i) column_runs.push_back(i);
  }
  assert(column_runs.size() == policies.size());
  m.column_runs = std::move(column_runs);
  if (policies.empty()) return m;
  // A network's parameters have no meaning per feature: neural policies have no weight table.
  for (const Policy& p : policies) {
    if (!p.q.linear()) return m;
  }
  const Policy& first = policies.front();
  const bool per_action = first.q.mode() == WeightsMode::PerAction;
  for (const char* type : per_action ? std::vector<const char*>{"PickBox: ", "Deliver: "} : std::vector<const char*>{""}) {
    m.row_names.push_back(std::string(type) + "w0");
    for (Feature f : first.features.features) m.row_names.push_back(std::string(type) + to_string(f));
  }
  m.values.resize(static_cast<Eigen::Index>(m.row_names.size()), static_cast<Eigen::Index>(policies.size()));
  for (std::size_t c = 0; c < policies.size(); ++c) {
    const std::vector<Eigen::VectorXd>& w = policies[c].q.parameters();
    assert(policies[c].q.mode() == first.q.mode() && policies[c].features.features == first.features.features);
    Eigen::Index row = 0;
    for (const Eigen::VectorXd& v : w) {
      m.values.block(row, static_cast<Eigen::Index>(c), v.size(), 1) = v;
      row += v.size();
    }
  }
  return m;
}

}  // namespace eurosim::learn
