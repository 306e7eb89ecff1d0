// `eurosim experiment list|run|plan|merge`: the thesis's chapter 5 experiments as independent jobs, their
// CSV, Markdown report and figures.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "app/Cli.h"
#include "app/ClusterScripts.h"
#include "app/DataPaths.h"
#include "app/ExitCodes.h"
#include "app/ExperimentFigures.h"
#include "app/StopSignal.h"
#include "core/common/AtomicFile.h"
#include "core/common/InputLimits.h"
#include "core/experiment/Report.h"

namespace eurosim::app {
namespace {
namespace fs = std::filesystem;
using experiment::ExperimentSpec;
using experiment::JobResult;
using experiment::JobSpec;
using experiment::Settings;

/// The experiment maps shipped with the program (maps/thesis of its data folder).
std::string default_maps() { return data_dirs().file("maps/thesis"); }

struct ExperimentArgs {
  std::string name;
  int runs = 0;
  int episodes = 0;
  std::uint64_t seed = 1;
  bool fast = false;
  int jobs = 0;
  std::string out;
  std::string maps = default_maps();
  std::string scheduler;  // plan: "slurm" or "parallel" writes that scheduler's scripts into --out
  std::vector<int> only;     // --job K: run just these jobs (cluster mode)
  bool resume = false;
  std::vector<std::string> dirs;  // merge
};

std::string names_list() {
  std::string out;
  for (const ExperimentSpec& e : experiment::experiments()) out += (out.empty() ? "" : ", ") + e.name;
  return out + ", all";
}

/// The experiments NAME selects ("all": every one), or an error on stderr.
bool select(const std::string& name, std::vector<const ExperimentSpec*>& out) {
  if (name == "all") {
    for (const ExperimentSpec& e : experiment::experiments()) out.push_back(&e);
    return true;
  }
  if (const ExperimentSpec* e = experiment::find_experiment(name)) {
    out.push_back(e);
    return true;
  }
  std::cerr << "eurosim experiment: unknown experiment \"" << name << "\"; expected one of " << names_list() << "\n";
  return false;
}

Settings settings_of(const ExperimentArgs& a, const ExperimentSpec& e) {
  Settings s;
  s.runs = a.runs;
  s.episodes = a.episodes;
  s.seed = a.seed;
  s.fast = a.fast;
  return experiment::resolve(e, s);
}

/// Output folder of experiment `e`: --out itself for one experiment, --out/NAME for `all`.
std::string out_dir(const ExperimentArgs& a, const ExperimentSpec& e, bool several) {
  const std::string base = a.out.empty() ? "experiments" : a.out;
  return several || a.out.empty() ? (fs::path(base) / e.name).string() : base;
}

int thread_count(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw ? static_cast<int>(hw) : 1;
}

/// Jobs done / total with elapsed time and an estimate of what is left, redrawn in place on stderr.
class JobProgress {
 public:
  JobProgress(std::string name, std::size_t total)
      : name_(std::move(name)), total_(total), start_(std::chrono::steady_clock::now()) {}
  void advance() {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // In a terminal the bar is redrawn in place; in a log (CI, a cluster job) one line per tenth.
    const std::size_t tenth = done_ * 10 / std::max<std::size_t>(total_, 1);
    if (!tty_ && tenth == last_tenth_ && done_ != total_) return;
    last_tenth_ = tenth;
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    const double left = done_ ? secs / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    std::cerr << (tty_ ? "\r" : "") << name_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done_ << "/" << total_
              << " jobs  " << std::fixed << std::setprecision(0) << secs << " s, ~" << left << " s left"
              << std::defaultfloat << (tty_ ? "   " : "\n") << std::flush;
  }
  void finish() {
    if (tty_ && total_ > 0) std::cerr << "\n";
  }

 private:
  std::string name_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t last_tenth_ = 0;
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

bool load_maps(const ExperimentArgs& a, const ExperimentSpec& e, experiment::MapSet& maps) {
  Loaded<experiment::MapSet> m = experiment::load_maps(e, a.maps);
  if (!m.ok()) {
    std::cerr << m.error << "\n";
    return false;
  }
  maps = std::move(*m.value);
  return true;
}

/// Builds the report from the job files in `dirs` and writes it, with its figures, into `out`.
int write_report(const ExperimentArgs& a, const std::vector<std::string>& dirs, const std::string& out) {
  Loaded<std::vector<JobResult>> jobs = experiment::load_job_dirs(dirs);
  if (!jobs.ok()) {
    std::cerr << jobs.error << "\n";
    return kExitBadInput;
  }
  const JobResult& first = jobs.value->front();
  const ExperimentSpec& e = *experiment::find_experiment(first.experiment);
  experiment::MapSet maps;
  if (!load_maps(a, e, maps)) return kExitBadInput;
  const std::string mismatch = experiment::check_training_maps(*jobs.value, maps);
  if (!mismatch.empty()) {
    std::cerr << a.maps << ": " << mismatch << "\n";
    return kExitBadInput;
  }
  const experiment::Report report =
      experiment::build_report(e, first.settings, *jobs.value,
                               experiment::solve_optima(e, maps, experiment::report_search(first.settings)));
  const WriteResult w = experiment::write_report_files(out, report);
  if (!w.ok) {
    std::cerr << w.error << "\n";
    return kExitFailure;
  }
  for (const experiment::FigureData& f : report.figures) {
    const std::string error = draw_figure(f, (fs::path(out) / f.file).string());
    if (!error.empty()) {
      std::cerr << error << "\n";
      return kExitFailure;
    }
  }
  std::cout << "wrote " << (fs::path(out) / "report.md").string() << ", results.csv, timing.csv and "
            << report.figures.size() << " figures (" << jobs.value->size() << " jobs)\n";
  return kExitOk;
}

/// The jobs to run: all, or the --job indices; with --resume, those without a valid job file in `dir`.
/// `selected` gets the jobs this process is responsible for (all, or the --job ones), done or not.
bool jobs_to_run(const ExperimentArgs& a, const ExperimentSpec& e, const Settings& s, const std::string& dir,
                 std::vector<JobSpec>& out, std::vector<JobSpec>& selected) {
  const std::vector<JobSpec> plan = experiment::plan_jobs(e, s);
  if (a.only.empty()) {
    out = plan;
  } else {
    for (const int k : a.only) {
      if (k < 0 || static_cast<std::size_t>(k) >= plan.size()) {
        std::cerr << "eurosim experiment run: --job " << k << ": " << e.name << " has jobs 0.." << plan.size() - 1
                  << " with these settings\n";
        return false;
      }
      out.push_back(plan[static_cast<std::size_t>(k)]);
    }
  }
  selected = out;
  if (!a.resume) return true;
  std::vector<JobSpec> left;
  for (const JobSpec& j : out) {
    std::string text, why;
    const std::string file = (fs::path(dir) / experiment::job_file_name(j)).string();
    bool done = false;
    if (read_whole_file(file, text, why, kMaxJobFileBytes)) {
      Loaded<JobResult> r = experiment::parse_job(text, file);
      done = r.ok() && r.value->job.seed == j.seed && r.value->job.index == j.index &&
             r.value->job.episodes == j.episodes && r.value->experiment == e.name;
    }
    if (!done) left.push_back(j);
  }
  std::cerr << e.name << ": " << out.size() - left.size() << " of " << out.size() << " jobs already done in " << dir
            << "\n";
  out = std::move(left);
  return true;
}

/// A job file's writer killed between creating its temporary file and renaming it leaves `*.tmp-XXXXXX` in
/// DIR/jobs: the next run removes those of the jobs it owns, and says so. Only its own: the workers of a
/// scheduler (`--job K`, one process per job) share DIR/jobs, and another worker's temporary file may be one
/// that is being written right now.
void remove_leftover_temporaries(const std::string& dir, const std::vector<JobSpec>& owned) {
  std::set<std::string> mine;
  for (const JobSpec& j : owned) mine.insert(fs::path(experiment::job_file_name(j)).filename().string());
  std::vector<std::string> left;
  for (const std::string& f : leftover_temporary_files((fs::path(dir) / "jobs").string())) {
    const std::string name = fs::path(f).filename().string();
    if (mine.count(name.substr(0, name.rfind(".tmp-"))) > 0) left.push_back(f);
  }
  std::size_t removed = 0;
  for (const std::string& f : left) {
    std::error_code ec;
    if (fs::remove(f, ec)) ++removed;
    else std::cerr << f << ": cannot remove this temporary file: " << ec.message() << "\n";
  }
  if (removed > 0) {
    std::cerr << dir << "/jobs: removed " << removed << " temporary file" << (removed == 1 ? "" : "s")
              << " left by an interrupted run (" << fs::path(left.front()).filename().string()
              << (removed > 1 ? ", ..." : "") << ")\n";
  }
}

int run_one(const ExperimentArgs& a, const ExperimentSpec& e, const std::string& dir) {
  const Settings s = settings_of(a, e);
  experiment::MapSet maps;
  if (!load_maps(a, e, maps)) return kExitBadInput;
  std::vector<JobSpec> jobs, selected;
  if (!jobs_to_run(a, e, s, dir, jobs, selected)) return kExitBadInput;
  remove_leftover_temporaries(dir, selected);

  // Every finished job is written at once, so an interrupted run keeps its work (continue with --resume).
  JobProgress progress(e.name, jobs.size());
  std::string write_error;  // written under run_jobs' callback lock, read after the workers joined
  std::atomic<bool> write_failed{false};
  experiment::RunCallbacks callbacks;
  callbacks.on_job = [&](const JobResult& r) {
    const WriteResult w = experiment::write_job_file(dir, r);
    if (!w.ok && !write_failed.exchange(true)) write_error = w.error;
    progress.advance();
  };
  std::atomic<bool> cancel{false};
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    while (!finished.load()) {
      if (stop_requested() || write_failed.load()) cancel = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const std::vector<JobResult> done = experiment::run_jobs(e, s, jobs, maps, thread_count(a.jobs), callbacks, &cancel);
  finished = true;
  watcher.join();
  progress.finish();
  if (!write_error.empty()) {
    std::cerr << write_error << "\n";
    return kExitFailure;
  }
  if (done.size() < jobs.size()) {
    std::cerr << e.name << ": stopped after " << done.size() << " of " << jobs.size() << " jobs; their files are in "
              << dir << "/jobs (continue with --resume)\n";
    return kExitFailure;
  }
  if (!a.only.empty()) {
    std::cout << "wrote " << done.size() << " job file(s) to " << (fs::path(dir) / "jobs").string()
              << "; when every job has run: eurosim experiment merge DIR... --out REPORT_DIR\n";
    return kExitOk;
  }
  return write_report(a, {dir}, dir);
}

int run(const ExperimentArgs& a) {
  std::vector<const ExperimentSpec*> selected;
  if (!select(a.name, selected)) return kExitBadInput;
  if (!a.only.empty() && selected.size() != 1) {
    std::cerr << "eurosim experiment run: --job needs one experiment, not \"all\"\n";
    return kExitBadInput;
  }
  install_stop_signals();
  for (const ExperimentSpec* e : selected) {
    const int rc = run_one(a, *e, out_dir(a, *e, selected.size() > 1));
    if (rc != kExitOk) return rc;
  }
  return kExitOk;
}

/// The arguments of `experiment run` that run the jobs of `e` as planned, without the program and --job;
/// --maps only when not the shipped maps (the machine that runs the job finds its own).
std::string run_arguments(const ExperimentArgs& a, const ExperimentSpec& e, const Settings& s, const std::string& dir,
                          const std::string& maps) {
  std::ostringstream common;
  common << "experiment run " << e.name << " --runs " << s.runs << " --episodes " << s.episodes << " --seed " << s.seed
         << (s.fast ? " --fast" : "") << " --jobs 1";
  if (a.maps != default_maps()) common << " --maps " << shell_quote(maps);
  common << " --out " << shell_quote(dir);
  return common.str();
}

/// `plan --scheduler slurm|parallel`: the scripts that run every job on that scheduler, then the merge.
int write_scheduler_scripts(const ExperimentArgs& a, const std::vector<const ExperimentSpec*>& selected) {
  if (a.out.empty()) {
    std::cerr << "eurosim experiment plan: --scheduler needs --out (the folder for the scripts and results)\n";
    return kExitBadInput;
  }
  // Absolute paths: a scheduler runs the scripts from its own folder, possibly on another node.
  ExperimentArgs absolute = a;
  absolute.out = fs::absolute(a.out).lexically_normal().string();
  const std::string maps = fs::absolute(a.maps).lexically_normal().string();
  std::vector<ClusterJobs> experiments;
  for (const ExperimentSpec* e : selected) {
    const Settings s = settings_of(a, *e);
    ClusterJobs c;
    c.name = e->name;
    c.out_dir = out_dir(absolute, *e, selected.size() > 1);
    c.jobs = experiment::plan_jobs(*e, s).size();
    c.run_arguments = run_arguments(a, *e, s, c.out_dir, maps) + " --resume";
    c.merge_arguments = "experiment merge " + shell_quote(c.out_dir) + " --out " + shell_quote(c.out_dir);
    if (a.maps != default_maps()) c.merge_arguments += " --maps " + shell_quote(maps);
    experiments.push_back(std::move(c));
  }
  const ScriptsWritten w = a.scheduler == "slurm" ? write_slurm_scripts(absolute.out, experiments)
                                                  : write_parallel_scripts(absolute.out, experiments);
  if (!w.error.empty()) {
    std::cerr << w.error << "\n";
    return kExitFailure;
  }
  for (const std::string& f : w.files) std::cout << "wrote " << f << "\n";
  std::cout << w.how_to_run << "\n";
  return kExitOk;
}

int plan(const ExperimentArgs& a, const std::string& program) {
  std::vector<const ExperimentSpec*> selected;
  if (!select(a.name, selected)) return kExitBadInput;
  if (!a.scheduler.empty()) return write_scheduler_scripts(a, selected);
  for (const ExperimentSpec* e : selected) {
    const Settings s = settings_of(a, *e);
    const std::string dir = out_dir(a, *e, selected.size() > 1);
    const std::vector<JobSpec> jobs = experiment::plan_jobs(*e, s);
    std::cout << "# " << e->name << ": " << jobs.size() << " jobs (" << e->variants.size() << " variants x " << s.runs
              << " runs, " << s.episodes << " episodes). Run each line anywhere, in any order (each writes one file "
              << "into DIR/jobs), then: " << program << " experiment merge DIR... --out " << shell_quote(dir) << "\n";
    const std::string common = program + " " + run_arguments(a, *e, s, dir, a.maps);
    for (const JobSpec& j : jobs) std::cout << common << " --job " << j.index << "\n";
  }
  return kExitOk;
}

int merge(const ExperimentArgs& a) {
  if (a.out.empty()) {
    std::cerr << "eurosim experiment merge: --out is required (the folder for the report)\n";
    return kExitBadInput;
  }
  return write_report(a, a.dirs, a.out);
}

int list() {
  std::cout << std::left << std::setw(20) << "experiment" << std::setw(8) << "thesis" << std::setw(10) << "variants"
            << std::setw(7) << "runs" << std::setw(7) << "jobs" << "title\n";
  for (const ExperimentSpec& e : experiment::experiments()) {
    const Settings s = experiment::resolve(e, {});
    std::cout << std::left << std::setw(20) << e.name << std::setw(8) << e.section << std::setw(10)
              << e.variants.size() << std::setw(7) << s.runs << std::setw(7) << e.variants.size() * s.runs << e.title
              << "\n";
  }
  std::cout << "\nRun one: eurosim experiment run NAME [--fast] (or `all`); see eurosim experiment run --help\n";
  return kExitOk;
}

void add_settings_options(CLI::App* cmd, ExperimentArgs& a) {
  cmd->add_option("--runs", a.runs, "Runs per variant (default: the experiment's, see `list`; --fast: 3)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--episodes", a.episodes,
                  "Training episodes where the thesis used 30,000, scaled for its 20k/60k variants (default 30000; "
                  "--fast: 300)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", a.seed, "Base seed; every job's seed derives from it")->capture_default_str();
  cmd->add_flag("--fast", a.fast, "A smoke test in seconds: 3 runs of 300 episodes unless given");
  cmd->add_option("--maps", a.maps, "Folder with the experiment maps")->capture_default_str();
}

}  // namespace

void add_experiment_commands(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("experiment", "The thesis's chapter 5 experiments and EuroSim's stability and generalisation ones: tables and figures");
  cmd->require_subcommand(1);
  CLI::App* list_cmd = cmd->add_subcommand("list", "The experiments, with their variants and default run counts");
  list_cmd->callback([&action] { action = [] { return list(); }; });

  auto r = std::make_shared<ExperimentArgs>();
  CLI::App* run_cmd = cmd->add_subcommand(
      "run", "Train and evaluate every job of an experiment; write results.csv, report.md and PNG figures");
  run_cmd->add_option("name", r->name, "Experiment (" + names_list() + ")")->required();
  add_settings_options(run_cmd, *r);
  run_cmd->add_option("--jobs,-j", r->jobs, "Jobs in parallel (default: every core)")->check(CLI::Range(1, 256));
  run_cmd->add_option("--out,-o", r->out, "Output folder (default experiments/NAME; with `all`: OUT/NAME)");
  run_cmd->add_option("--job", r->only, "Run only job K of the plan (repeatable; see `plan`); no report")
      ->check(CLI::Range(0, 100000000));
  run_cmd->add_flag("--resume", r->resume,
                    "Skip jobs whose file is already in the output folder (every run removes, and lists, the temporary "
                    "files an interrupted run left in OUT/jobs)");
  run_cmd->callback([&action, r] { action = [r] { return run(*r); }; });

  auto p = std::make_shared<ExperimentArgs>();
  CLI::App* plan_cmd = cmd->add_subcommand(
      "plan", "Print every job of an experiment as one command line, for a cluster scheduler or GNU parallel");
  plan_cmd->add_option("name", p->name, "Experiment (" + names_list() + ")")->required();
  add_settings_options(plan_cmd, *p);
  plan_cmd->add_option("--out,-o", p->out,
                       "Output folder the printed commands write to (with --scheduler: the scripts too)");
  plan_cmd->add_option("--scheduler", p->scheduler,
                       "Instead of printing the commands, write a Slurm array job (DIR/slurm/submit.sh: one task per "
                       "job, resumable, the merge as a dependent job) or a GNU parallel job file (DIR/parallel/run.sh)")
      ->check(CLI::IsMember({"slurm", "parallel"}));
  plan_cmd->callback([&action, p] { action = [p] { return plan(*p, "eurosim"); }; });

  auto m = std::make_shared<ExperimentArgs>();
  CLI::App* merge_cmd = cmd->add_subcommand("merge", "Combine the job files of separate runs into one report");
  merge_cmd->add_option("dirs", m->dirs, "Folders holding jobs/*.json")->required();
  merge_cmd->add_option("--out,-o", m->out, "Folder for the report and figures")->required();
  merge_cmd->add_option("--maps", m->maps, "Folder with the experiment maps")->capture_default_str();
  merge_cmd->callback([&action, m] { action = [m] { return merge(*m); }; });
}

}  // namespace eurosim::app
