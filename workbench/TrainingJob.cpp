#include "workbench/TrainingJob.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <exception>

namespace eurosim::workbench {
namespace {

/// The trailing mean that ends at v.back(): the newest moving_average point.
double trailing_mean(const std::vector<double>& v, int window) {
  const std::size_t w = std::min(v.size(), static_cast<std::size_t>(window));
  return mean_of(v, v.size() - w, v.size());
}

RunStatus status_of(const learn::TrainResult& r) {
  if (r.cancelled) return RunStatus::Cancelled;
  return r.diverged ? RunStatus::Diverged : RunStatus::Finished;
}

}  // namespace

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
    v.seed = learn::run_seed(spec_.config.seed, r);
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
    Loaded<learn::TrainMap> m = learn::load_train_map(path);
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
    learn::RunCallbacks callbacks;
    callbacks.every = 1;
    callbacks.on_progress = [this](int r, int done, double pf) { on_progress(r, done, pf); };
    callbacks.on_finished = [this, &maps](const learn::RunResult& r) { on_finished(r, maps); };
    const std::vector<learn::RunResult> results =
        learn::train_runs(maps, spec_.config, spec_.runs, std::min(spec_.threads, 2), callbacks, &cancel_);
    // Step 3. Cancelled only when a run was actually cut short: a cancel after the last episode changes nothing.
    const bool cut = std::any_of(results.begin(), results.end(), [](const learn::RunResult& r) { return r.result.cancelled; });
    if (!cut) return end(JobState::Finished, "");
    std::int64_t done = 0;
    for (const learn::RunResult& r : results) done += r.result.episodes_run;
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

void TrainingJob::on_finished(const learn::RunResult& r, const std::vector<learn::TrainMap>& maps) {
  // Built outside the lock: copying the weights and the curve takes a moment.
  learn::TrainConfig config = spec_.config;
  config.seed = r.seed;
  std::optional<learn::Policy> policy;
  if (!r.result.cancelled) policy = learn::make_policy(learn::grid_recipe(config, maps), r.result);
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
      state_.weights = learn::weight_matrix(state_.policies, std::move(columns));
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

}  // namespace eurosim::workbench
