#pragma once
/// Running an experiment as independent jobs: one job trains one run of one variant (its own seed) and plays
/// the greedy policy on the variant's evaluation maps. Jobs are deterministic, so they can run on any number
/// of threads here or on other machines (`eurosim experiment plan`), and their job files be merged later;
/// the report is always built from job files, so `run` and `plan` + `merge` give the same report.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/experiment/Experiments.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/Evaluation.h"
#include "core/learn/Training.h"

namespace eurosim::experiment {

inline constexpr const char* kJobFormat = "eurosim-experiment-job";
inline constexpr int kJobVersion = 1;
inline constexpr int kThesisEpisodes = 30000;

/// How much to run. Zero fields take the experiment's defaults: its run count and 30,000 episodes, or in
/// fast mode 3 runs of 300 episodes (seconds per experiment, for tests and a first look).
struct Settings {
  int runs = 0;             ///< runs per variant [Limit: 0..10000; 0: default]
  int episodes = 0;         ///< episodes of a variant the thesis trained for 30,000 [Limit: 0..10^8; 0: default]
  std::uint64_t seed = 1;   ///< base seed; each job's seed derives from it, the variant and the run
  bool fast = false;
};

/// `s` with its defaults filled in for experiment `e`.
Settings resolve(const ExperimentSpec& e, Settings s);

struct JobSpec {
  int index = 0;            ///< position in plan_jobs' list
  std::string variant;      ///< Variant::id
  int run = 0;
  std::uint64_t seed = 0;
  int episodes = 0;         ///< Settings::episodes scaled by the variant's thesis episodes / 30,000
};

/// Every job of experiment `e` under resolved settings `s`, variant by variant, run by run. A job's seed
/// depends only on the base seed, the variant's training configuration and the run, so the same
/// configuration in two experiments (SMSF on Medium 1 in multi-map and in variants) gives the same runs.
std::vector<JobSpec> plan_jobs(const ExperimentSpec& e, const Settings& s);

/// The grid maps an experiment uses, by name.
using MapSet = std::map<std::string, learn::TrainMap>;

/// Loads every map of `e` from `maps_dir`/NAME.json; the error names each file that fails.
Loaded<MapSet> load_maps(const ExperimentSpec& e, const std::string& maps_dir);

/// One greedy episode of a job's policy on one evaluation map.
struct MapResult {
  std::string map;
  double pf = 0.0;
  double gs = 0.0;
  int updates = 0;
  int picked = 0;
  int delivered = 0;
  bool crashed = false;
  bool timed_out = false;
  std::string choice;       ///< the first decision (choice_label)

  double score(Scoring s) const { return s == Scoring::Performance ? pf : gs; }
};

struct JobResult {
  std::string experiment;
  Settings settings;        ///< resolved
  JobSpec job;
  learn::Policy policy;     ///< weights, learning curve, status ("diverged" when it stopped early)
  std::uint64_t decisions = 0;   ///< SARSA updates made in training (a deterministic measure of work)
  std::vector<MapResult> maps;   ///< in the variant's evaluation-map order
  double train_seconds = 0.0;    ///< wall-clock training time; kept out of every deterministic output

  const MapResult* on(const std::string& map) const;
};

/// Trains and evaluates one job. Deterministic except `train_seconds`. `maps` must hold the experiment's maps.
JobResult run_job(const ExperimentSpec& e, const Settings& s, const JobSpec& job, const MapSet& maps,
                  const std::atomic<bool>* cancel = nullptr);

struct RunCallbacks {
  /// After each finished job, from a worker thread (calls are serialised): write its file, advance a bar.
  std::function<void(const JobResult&)> on_job;
};

/// Runs `jobs` on up to `threads` threads (taken in list order as threads free up); returns the results in
/// list order. Results do not depend on `threads`. With `cancel` set, jobs not yet started are skipped (the
/// returned list then holds only the finished ones).
std::vector<JobResult> run_jobs(const ExperimentSpec& e, const Settings& s, const std::vector<JobSpec>& jobs,
                                const MapSet& maps, int threads, const RunCallbacks& callbacks = {},
                                const std::atomic<bool>* cancel = nullptr);

// ---------------------------------------------------------------------------------------------------------
// Job files: DIR/jobs/VARIANT.runNNNN.json, versioned JSON holding the policy and the evaluation.

/// Relative path of a job's file inside an output folder.
std::string job_file_name(const JobSpec& job);
std::string serialize_job(const JobResult& r);
/// Parses and validates a job file's text; problems name the JSON path.
Loaded<JobResult> parse_job(const std::string& text, const std::string& source);
WriteResult write_job_file(const std::string& out_dir, const JobResult& r);

/// Reads the job files of every folder in `dirs` (each folder's `jobs/` subfolder), checks that they belong
/// to one experiment with one set of settings, and returns them in job order. Every planned job must be
/// present; a job found twice must have the same results. Errors name the files and the missing jobs.
Loaded<std::vector<JobResult>> load_job_dirs(const std::vector<std::string>& dirs);

}  // namespace eurosim::experiment
