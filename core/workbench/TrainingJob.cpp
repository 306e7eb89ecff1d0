#include "workbench/TrainingJob.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <exception>

#include "Version.h"
#include "common/Random.h"
#include "world/MapFile.h"

namespace eurosim::workbench {
namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

/// Mean of v[from, to).
double mean_of(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += v[i];
  return sum / static_cast<double>(to - from);
}

/// The trailing mean that ends at v.back(): the newest moving_average point.
double trailing_mean(const std::vector<double>& v, int window) {
  const std::size_t w = std::min(v.size(), static_cast<std::size_t>(window));
  return mean_of(v, v.size() - w, v.size());
}

/// Bridges learn::TrainProgress's C callback to RunCallbacks::on_progress for one run.
struct ProgressBridge {
  const RunCallbacks* callbacks;
  int run;
};

RunResult train_run(const std::vector<learn::TrainMap>& maps, const learn::TrainConfig& config, int run,
                    const RunCallbacks& callbacks, const std::atomic<bool>* cancel) {
  RunResult out;
  out.run = run;
  out.seed = run_seed(config.seed, run);
  learn::TrainConfig c = config;
  c.seed = out.seed;
  ProgressBridge bridge{&callbacks, run};
  learn::TrainProgress p;
  p.cancel = cancel;
  if (callbacks.on_progress) {
    p.every = callbacks.every;
    p.user = &bridge;
    p.callback = [](void* user, int done, int, double recent_pf) {
      const auto* b = static_cast<const ProgressBridge*>(user);
      b->callbacks->on_progress(b->run, done, recent_pf);
    };
  }
  out.result = learn::train_sarsa(maps, c, p);
  if (!out.result.cancelled) out.greedy_pf = greedy_pf(out.result.q, config.features, maps);
  if (callbacks.on_finished) callbacks.on_finished(out);
  return out;
}

RunStatus status_of(const learn::TrainResult& r) {
  if (r.cancelled) return RunStatus::Cancelled;
  return r.diverged ? RunStatus::Diverged : RunStatus::Finished;
}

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

// ---------------------------------------------------------------------------------------------------------
// Files.

learn::TrainMap to_train_map(const Map& map) {
  assert(map.kind == MapKind::Grid);
  return {map.name, learn::content_hash(serialize_map(map)), map.grid};
}

Loaded<learn::TrainMap> load_train_map(const std::string& path) {
  Loaded<learn::TrainMap> out;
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

Loaded<learn::Policy> load_policy(const std::string& path) {
  learn::PolicyLoadResult r = learn::load_policy_file(path);
  Loaded<learn::Policy> out;
  if (r.ok()) {
    out.value = std::move(r.policy);
  } else {
    out.error = join_lines(r.problems.format(path));
  }
  return out;
}

WriteResult save_policy(const std::string& path, const learn::Policy& policy) {
  return learn::save_policy_file(path, policy);
}

// ---------------------------------------------------------------------------------------------------------
// Runs.

std::uint64_t run_seed(std::uint64_t base_seed, int run) {
  return Rng::derive(base_seed, static_cast<std::uint64_t>(run));
}

double greedy_pf(const learn::QFunction& q, const learn::FeatureSet& features, const std::vector<learn::TrainMap>& maps) {
  double sum = 0.0;
  for (const learn::TrainMap& m : maps) {
    const grid::GridEnv env(m.grid);
    sum += performance(learn::play_greedy(q, env, features).outcome);
  }
  return sum / static_cast<double>(maps.size());
}

learn::Policy make_policy(const learn::TrainConfig& config, const std::vector<learn::TrainMap>& maps,
                          const learn::TrainResult& result) {
  learn::Policy p;
  p.features = config.features;
  p.q = result.q;
  p.params_name = config.params_name;
  p.params = config.params;
  p.rewards = config.rewards;
  p.seed = config.seed;
  p.episodes = result.episodes_run;
  for (const learn::TrainMap& m : maps) p.maps.push_back({m.name, m.hash});
  p.curve = result.curve;
  p.program_version = version_string();
  p.status = result.diverged ? "diverged" : "ok";
  p.message = result.message;
  p.select_every = config.select_every;
  p.selected_episode = result.selected_episode;
  p.selected_pf = result.selected_pf;
  return p;
}

std::vector<RunResult> train_runs(const std::vector<learn::TrainMap>& maps, const learn::TrainConfig& config, int runs,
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
// Statistics.

std::vector<double> moving_average(const std::vector<double>& v, int window) {
  assert(window >= 1);
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(mean_of(v, i + 1 - std::min(i + 1, static_cast<std::size_t>(window)), i + 1));
  }
  return out;
}

FiveNumberSummary five_number_summary(std::vector<double> values) {
  FiveNumberSummary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double p) {
    const double pos = p * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  s.min = values.front();
  s.q1 = quantile(0.25);
  s.median = quantile(0.5);
  s.q3 = quantile(0.75);
  s.max = values.back();
  s.count = static_cast<int>(values.size());
  return s;
}

WeightMatrix weight_matrix(const std::vector<learn::Policy>& policies, std::vector<int> column_runs) {
  WeightMatrix m;
  if (column_runs.empty()) {
    for (int i = 0; i < static_cast<int>(policies.size()); ++i) column_runs.push_back(i);
  }
  assert(column_runs.size() == policies.size());
  m.column_runs = std::move(column_runs);
  if (policies.empty()) return m;
  // A network's parameters have no meaning per feature: neural policies have no weight table.
  for (const learn::Policy& p : policies) {
    if (!p.q.linear()) return m;
  }
  const learn::Policy& first = policies.front();
  const bool per_action = first.q.mode() == learn::WeightsMode::PerAction;
  for (const char* type : per_action ? std::vector<const char*>{"PickBox: ", "Deliver: "} : std::vector<const char*>{""}) {
    m.row_names.push_back(std::string(type) + "w0");
    for (learn::Feature f : first.features.features) m.row_names.push_back(std::string(type) + learn::to_string(f));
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

// ---------------------------------------------------------------------------------------------------------
// Training job.

const char* to_string(JobState s) {
  switch (s) {
    case JobState::Running: return "running";
    case JobState::Finished: return "finished";
    case JobState::Cancelled: return "cancelled";
    case JobState::Failed: return "failed";
  }
  return "?";
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Waiting: return "waiting";
    case RunStatus::Training: return "training";
    case RunStatus::Finished: return "finished";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "?";
}

TrainingJob::TrainingJob(TrainingSpec spec)
    : spec_(std::move(spec)), bucket_episodes_(learn::curve_bucket_episodes(spec_.config)) {
  state_.episodes_total = static_cast<std::int64_t>(std::max(0, spec_.runs)) * std::max(0, spec_.config.episodes);
  for (int r = 0; r < spec_.runs; ++r) {
    RunView v;
    v.run = r;
    v.seed = run_seed(spec_.config.seed, r);
    state_.runs.push_back(std::move(v));
  }
  thread_ = std::thread([this] { run(); });
}

TrainingJob::~TrainingJob() {
  cancel();
  wait();
}

void TrainingJob::cancel() { cancel_.store(true, std::memory_order_relaxed); }

void TrainingJob::wait() {
  if (thread_.joinable()) thread_.join();
}

JobSnapshot TrainingJob::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  JobSnapshot s = state_;
  const auto training = std::find_if(s.runs.begin(), s.runs.end(),
                                     [](const RunView& r) { return r.status == RunStatus::Training; });
  s.current_run = training == s.runs.end() ? -1 : training->run;
  return s;
}

std::optional<std::string> TrainingJob::load_and_check(std::vector<learn::TrainMap>& maps) const {
  const learn::TrainConfig& c = spec_.config;
  if (spec_.runs < 1 || spec_.runs > 10000) return "runs: expected 1 to 10000, got " + std::to_string(spec_.runs);
  if (c.episodes < 1) return "episodes: expected at least 1, got " + std::to_string(c.episodes);
  if (c.curve_points < 1) return "curve points: expected at least 1, got " + std::to_string(c.curve_points);
  if (spec_.average_window < 1) return "average window: expected at least 1, got " + std::to_string(spec_.average_window);
  const learn::SarsaParams& p = c.params;
  if (!(p.alpha > 0) || !(p.gamma >= 0 && p.gamma <= 1) || !(p.rho >= 0 && p.rho <= 1) || !(p.alpha_decay >= 0)) {
    return "params: expected alpha > 0, gamma and rho in [0, 1], alpha_decay >= 0, got " + std::to_string(p.alpha) +
           ", " + std::to_string(p.gamma) + ", " + std::to_string(p.rho) + ", " + std::to_string(p.alpha_decay);
  }
  maps = spec_.maps;
  for (const std::string& path : spec_.map_paths) {
    Loaded<learn::TrainMap> m = load_train_map(path);
    if (!m.ok()) return m.error;
    maps.push_back(std::move(*m.value));
  }
  if (maps.empty()) return std::string("no maps to train on");
  return std::nullopt;
}

void TrainingJob::run() noexcept {
  try {
    // Step 1. Load the map files and check the spec; a problem ends the job as Failed.
    std::vector<learn::TrainMap> maps;
    if (std::optional<std::string> error = load_and_check(maps)) return end(JobState::Failed, *error);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (const learn::TrainMap& m : maps) state_.map_names.push_back(m.name);
    }
    // Step 2. Train; every episode publishes progress, every ended run its curve, policy and weights.
    RunCallbacks callbacks;
    callbacks.every = 1;
    callbacks.on_progress = [this](int r, int done, double pf) { on_progress(r, done, pf); };
    callbacks.on_finished = [this, &maps](const RunResult& r) { on_finished(r, maps); };
    const std::vector<RunResult> results =
        train_runs(maps, spec_.config, spec_.runs, std::min(spec_.threads, 2), callbacks, &cancel_);
    // Step 3. Cancelled only when a run was actually cut short: a cancel after the last episode changes nothing.
    const bool cut = std::any_of(results.begin(), results.end(), [](const RunResult& r) { return r.result.cancelled; });
    if (!cut) return end(JobState::Finished, "");
    std::int64_t done = 0;
    for (const RunResult& r : results) done += r.result.episodes_run;
    end(JobState::Cancelled, "cancelled after " + std::to_string(done) + " of " +
                                 std::to_string(static_cast<std::int64_t>(spec_.runs) * spec_.config.episodes) + " episodes");
  } catch (const std::exception& e) {
    end(JobState::Failed, std::string("training failed: ") + e.what());
  } catch (...) {
    end(JobState::Failed, "training failed: unknown error");
  }
}

void TrainingJob::on_progress(int run, int episodes_done, double recent_pf) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    RunView& v = state_.runs[static_cast<std::size_t>(run)];
    v.status = RunStatus::Training;
    state_.episodes_done += episodes_done - v.episodes_done;
    v.episodes_done = episodes_done;
    // A bucket completes exactly at multiples of its size, and recent_pf is then that bucket's mean.
    if (episodes_done % bucket_episodes_ == 0) {
      v.curve.push_back(recent_pf);
      v.curve_average.push_back(trailing_mean(v.curve, spec_.average_window));
    }
  }
  revision_.fetch_add(1, std::memory_order_release);
}

void TrainingJob::on_finished(const RunResult& r, const std::vector<learn::TrainMap>& maps) {
  // Built outside the lock: copying the weights and the curve takes a moment.
  learn::TrainConfig config = spec_.config;
  config.seed = r.seed;
  std::optional<learn::Policy> policy;
  if (!r.result.cancelled) policy = make_policy(config, maps, r.result);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    RunView& v = state_.runs[static_cast<std::size_t>(r.run)];
    v.status = status_of(r.result);
    state_.episodes_done += r.result.episodes_run - v.episodes_done;
    v.episodes_done = r.result.episodes_run;
    v.curve = r.result.curve;
    v.curve_average = moving_average(v.curve, spec_.average_window);
    v.message = r.result.message;
    v.greedy_pf = r.greedy_pf;
    if (policy) {
      // Runs may end out of order on two threads: keep policies (and matrix columns) in run order.
      std::vector<int>& runs = state_.weights.column_runs;
      const auto at = std::lower_bound(runs.begin(), runs.end(), r.run);
      const auto index = at - runs.begin();
      std::vector<int> columns = runs;
      columns.insert(columns.begin() + index, r.run);
      state_.policies.insert(state_.policies.begin() + index, std::move(*policy));
      state_.weights = weight_matrix(state_.policies, std::move(columns));
      ++state_.runs_finished;
    }
  }
  revision_.fetch_add(1, std::memory_order_release);
}

void TrainingJob::end(JobState state, std::string message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    state_.state = state;
    state_.message = std::move(message);
  }
  revision_.fetch_add(1, std::memory_order_release);
  done_.store(true, std::memory_order_release);
}

// ---------------------------------------------------------------------------------------------------------
// Evaluation.

Evaluation evaluate_policies(const std::vector<learn::Policy>& policies, const std::vector<learn::TrainMap>& maps,
                             grid::Objective objective, grid::ExactSolverLimits limits) {
  Evaluation out;
  out.objective = objective;
  for (const learn::TrainMap& m : maps) out.map_names.push_back(m.name);
  out.policies.resize(policies.size());
  // Step 1. Every (policy, map): the greedy episode and the map's optimum, solved once per map and rewards.
  for (std::size_t j = 0; j < maps.size(); ++j) {
    OptimumCache optima(objective, limits);
    std::vector<double> scores, gaps;
    std::vector<std::vector<grid::GridAction>> episodes(policies.size());
    std::vector<grid::GridState> ends;
    for (std::size_t i = 0; i < policies.size(); ++i) {
      const grid::GridEnv env(maps[j].grid, policies[i].rewards);
      ends.push_back(learn::play_greedy(policies[i].q, env, policies[i].features, &episodes[i]));
    }
    for (std::size_t i = 0; i < policies.size(); ++i) {
      const learn::Policy& p = policies[i];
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
  std::vector<learn::Policy> policies;
  for (const std::string& path : policy_paths) {
    Loaded<learn::Policy> p = load_policy(path);
    if (!p.ok()) return {std::nullopt, p.error};
    policies.push_back(std::move(*p.value));
  }
  std::vector<learn::TrainMap> maps;
  for (const std::string& path : map_paths) {
    Loaded<learn::TrainMap> m = load_train_map(path);
    if (!m.ok()) return {std::nullopt, m.error};
    maps.push_back(std::move(*m.value));
  }
  out.value = evaluate_policies(policies, maps, objective, limits);
  return out;
}

}  // namespace eurosim::workbench
