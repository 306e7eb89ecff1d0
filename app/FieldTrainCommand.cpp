// `eurosim train` on a field map: SARSA(lambda) on the real field, with the match engine as the environment
// (core/field/FieldTrainer.h), one or more runs in parallel, the best run by its greedy match score saved as
// a field policy.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>

#include "app/Cli.h"
#include "app/ExitCodes.h"
#include "core/Version.h"
#include "core/common/Random.h"
#include "core/field/FieldTrainer.h"
#include "core/learn/PolicyFile.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"

namespace eurosim::app {
namespace {

struct Run {
  std::uint64_t seed = 0;
  field::FieldTrainResult result;
  double greedy = 0.0;  ///< mean greedy match score over the training opponents
};

class Bar {
 public:
  explicit Bar(std::uint64_t total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  void add(std::uint64_t episodes, double recent) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += episodes;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(width - filled), '.')
              << "] " << done_ << "/" << total_ << "  " << std::fixed << std::setprecision(0)
              << (secs > 0 ? static_cast<double>(done_) / secs : 0.0) << " matches/s  avg score " << std::setprecision(1) << recent
              << std::defaultfloat << "   " << std::flush;
  }

 private:
  std::uint64_t total_;
  std::uint64_t done_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

void on_progress(void* user, int, int, double recent) { static_cast<std::pair<Bar*, int>*>(user)->first->add(static_cast<std::uint64_t>(static_cast<std::pair<Bar*, int>*>(user)->second), recent); }

}  // namespace

int train_field_command(const FieldTrainRequest& r) {
  Map file_map;  // the map as the file has it: the policy names it by its hash
  const std::optional<Map> table = load_map_for_team(r.map, r.team, &file_map);
  if (!table) return kExitBadInput;
  // The learner plays our robot as yellow: green learns on the mirror image (world/TeamFrame.h), which is the
  // same as learning green in the team's own frame.
  const std::optional<Map> map = own_frame(*table).map;
  if (map->robots.empty()) {
    std::cerr << r.map << ": robots: training on the field needs a robot\n";
    return kExitBadInput;
  }
  std::string error;
  const auto features = learn::parse_feature_set(r.features, error);
  if (!features || !learn::is_field_set(*features)) {
    std::cerr << "eurosim train: --features: " << (features ? "\"" + r.features + "\" are grid features; on the field use Field or Field+Opponent" : error) << "\n";
    return kExitBadInput;
  }
  field::FieldTrainConfig c;
  c.features = *features;
  c.weights = r.weights == "single" ? learn::WeightsMode::Single : learn::WeightsMode::PerAction;
  c.params = r.params;
  c.params_name = r.params_name;
  c.approximator = r.approximator == "neural" ? learn::Approximator::Neural : learn::Approximator::Linear;
  c.hidden = r.hidden;
  c.output_scale = r.output_scale;
  c.durations = r.durations;
  c.episodes = r.episodes;
  c.select_every = r.select_every;
  c.opponents.clear();
  for (const std::string& o : r.opponents) {
    c.opponents.push_back(*match::parse_opponent_kind(o));
    if (o == "patrol" && (!map->opponent || map->opponent->waypoints_mm.empty())) {
      std::cerr << r.map << ": opponent.waypoints_mm: training against a patrolling opponent needs waypoints in the map\n";
      return kExitBadInput;
    }
  }
  // Each run has its own seed derived from --seed: the results do not depend on --jobs.
  std::vector<Run> runs(static_cast<std::size_t>(r.runs));
  for (int i = 0; i < r.runs; ++i) runs[static_cast<std::size_t>(i)].seed = r.runs == 1 ? r.seed : Rng::derive(r.seed, static_cast<std::uint64_t>(i));
  const int jobs = std::max(1, std::min(r.runs, r.jobs > 0 ? r.jobs : static_cast<int>(std::thread::hardware_concurrency())));
  Bar bar(static_cast<std::uint64_t>(r.runs) * static_cast<std::uint64_t>(r.episodes));
  std::atomic<int> next{0};
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (int i = next++; i < r.runs; i = next++) {
      Run& run = runs[static_cast<std::size_t>(i)];
      field::FieldTrainConfig mine = c;
      mine.seed = run.seed;
      std::pair<Bar*, int> user{&bar, std::max(1, r.episodes / 50)};
      learn::TrainProgress progress;
      progress.every = user.second;
      progress.callback = on_progress;
      progress.user = &user;
      run.result = field::train_field(*map, mine, progress);
      double sum = 0.0;
      for (match::OpponentKind o : mine.opponents) {
        for (double d : mine.durations) sum += field::mean_field_score(*map, run.result.q, c.features, o, 5, 1, d);
      }
      run.greedy = sum / static_cast<double>(mine.opponents.size() * mine.durations.size());
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  std::cerr << "\n";
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "run  seed                   episodes  decisions  greedy score  status\n";
  std::size_t best = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    std::cout << std::setw(3) << i << "  " << std::setw(20) << run.seed << "  " << std::setw(8) << run.result.episodes_run << "  "
              << std::setw(9) << run.result.decisions << "  " << std::setw(12) << std::fixed << std::setprecision(1) << run.greedy
              << std::defaultfloat << "  " << (run.result.diverged ? "diverged: " + run.result.message : std::string("ok")) << "\n";
    if (run.greedy > runs[best].greedy) best = i;
  }
  std::cout << "trained " << r.runs << " run(s) x " << r.episodes << " matches on " << map->name << " in " << std::fixed << std::setprecision(1)
            << secs << " s with " << jobs << " job(s); greedy score: mean over 5 matches per opponent and match length (seeds 1-5)\n" << std::defaultfloat;
  const auto policy = [&](const Run& run) {
    field::FieldTrainConfig mine = c;
    mine.seed = run.seed;
    return learn::make_policy(field::field_recipe(mine, file_map), run.result);
  };
  const auto save = [](const std::string& path, const learn::Policy& p) {
    const WriteResult w = learn::save_policy_file(path, p);
    if (!w.ok) std::cerr << w.error << "\n";
    return w.ok;
  };
  bool ok = save(r.out, policy(runs[best]));
  if (r.runs > 1) {
    const std::string stem = r.out.size() > 5 && r.out.substr(r.out.size() - 5) == ".json" ? r.out.substr(0, r.out.size() - 5) : r.out;
    for (std::size_t i = 0; i < runs.size(); ++i) ok = save(stem + ".run" + std::to_string(i) + ".json", policy(runs[i])) && ok;
    std::cout << "wrote " << r.out << " (best: run " << best << ") and " << stem << ".runN.json for every run\n";
  } else {
    std::cout << "wrote " << r.out << "\n";
  }
  if (!ok) return kExitFailure;
  return runs[best].result.diverged ? kExitFailure : kExitOk;
}

}  // namespace eurosim::app
