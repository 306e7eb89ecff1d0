#include "core/experiment/Runner.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/common/JsonReader.h"
#include "core/common/Random.h"
#include "core/grid/MapGenerator.h"

namespace eurosim::experiment {
namespace fs = std::filesystem;
namespace {

/// The parts of a variant that decide what training does: runs of equal keys are the same runs.
std::string config_key(const Variant& v) {
  std::string key = v.features + "|" + learn::to_string(v.weights) + "|" + v.params + "|" +
                    format_number(v.full_stand_bonus) + "|" + std::to_string(v.thesis_episodes);
  for (const std::string& m : v.train_maps) key += "|" + m;
  // Only what differs from the thesis's linear SARSA, so the thesis experiments keep their seeds.
  if (v.approximator != learn::Approximator::Linear) {
    key += "|neural";
    for (int h : v.hidden) key += ":" + std::to_string(h);
  }
  if (v.select_every > 0) {
    key += "|select:" + std::to_string(v.select_every);
    for (const std::string& m : v.select_maps) key += ":" + m;
  }
  if (!v.initial_weights.empty()) {
    key += "|init";
    for (double w : v.initial_weights) key += ":" + format_number(w);
  }
  return key;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

learn::TrainConfig train_config(const Variant& v, const JobSpec& job) {
  learn::TrainConfig c;
  std::string error;
  const auto features = learn::parse_feature_set(v.features, error);
  const auto params = learn::find_params_preset(v.params);
  assert(features && params && "experiment specs name valid features and presets");
  c.features = *features;
  c.weights = v.weights;
  c.params = *params;
  c.params_name = v.params;
  c.rewards.full_stand_bonus = v.full_stand_bonus;
  c.episodes = job.episodes;
  c.seed = job.seed;
  c.approximator = v.approximator;
  c.hidden = v.hidden;
  c.select_every = v.select_every;
  c.initial_weights = v.initial_weights;
  return c;
}

/// A generated map "gen-PRESET-SEED", or nullopt when the name does not parse.
std::optional<learn::TrainMap> generated_map(const std::string& name) {
  const std::size_t dash = name.rfind('-');
  if (dash == std::string::npos || dash <= 4) return std::nullopt;
  const auto preset = grid::find_preset(name.substr(4, dash - 4));
  const std::string seed = name.substr(dash + 1);
  if (!preset || seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos || seed.size() > 18) {
    return std::nullopt;
  }
  Map m = grid::generate_grid_map({*preset, std::stoull(seed), std::nullopt, false, 0});
  m.name = name;
  return learn::to_train_map(m);
}

MapResult evaluate(const learn::QFunction& q, const learn::FeatureSet& features, const learn::TrainMap& m,
                   const grid::GridRewardConfig& rewards) {
  const grid::GridEnv env(m.grid, rewards);
  std::vector<grid::GridAction> actions;
  const grid::GridState end = learn::play_greedy(q, env, features, &actions);
  MapResult r;
  r.map = m.name;
  r.pf = performance(end.outcome);
  r.gs = game_score(end.outcome);
  r.updates = end.outcome.updates;
  r.picked = end.outcome.picked;
  r.delivered = end.outcome.delivered;
  r.crashed = end.crashed;
  r.timed_out = end.timed_out;
  r.choice = choice_label(actions);
  return r;
}

// Job files ----------------------------------------------------------------------------------------------------

Json settings_json(const Settings& s) {
  return Json{{"runs", s.runs}, {"episodes", s.episodes}, {"seed", s.seed}, {"fast", s.fast}};
}

Json map_result_json(const MapResult& m) {
  return Json{{"map", m.map},         {"pf", m.pf},           {"gs", m.gs},
              {"updates", m.updates}, {"picked", m.picked},   {"delivered", m.delivered},
              {"crashed", m.crashed}, {"timed_out", m.timed_out}, {"choice", m.choice}};
}

class JobParser {
 public:
  explicit JobParser(JsonReader& r) : r_(r) {}

  std::optional<JobResult> parse(const Json& root) {
    if (!r_.object(root, "", {"format", "version", "experiment", "settings", "job", "decisions", "train_seconds",
                              "maps", "policy"})) {
      return std::nullopt;
    }
    if (!r_.header(root, kJobFormat, kJobVersion, "experiment job")) return std::nullopt;
    JobResult out;
    if (auto e = r_.required_string(root, "", "experiment")) out.experiment = *e;
    settings(root, out.settings);
    job(root, out.job);
    if (const Json* d = r_.required(root, "", "decisions")) out.decisions = u64(*d, "decisions");
    if (auto t = r_.required_number(root, "", "train_seconds", 0.0, 1e9)) out.train_seconds = *t;
    maps(root, out.maps);
    policy(root, out.policy);
    if (!r_.diagnostics().empty()) return std::nullopt;
    return out;
  }

 private:
  std::uint64_t u64(const Json& j, const std::string& path) {
    if (j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0)) return j.get<std::uint64_t>();
    r_.error(path, "expected a non-negative integer, got " + describe_json(j));
    return 0;
  }

  void settings(const Json& root, Settings& s) {
    const Json* j = r_.required(root, "", "settings");
    if (!j || !r_.object(*j, "settings", {"runs", "episodes", "seed", "fast"})) return;
    if (auto v = r_.required_integer(*j, "settings", "runs", 1, 10000)) s.runs = *v;
    if (auto v = r_.required_integer(*j, "settings", "episodes", 1, 100'000'000)) s.episodes = *v;
    if (const Json* v = r_.required(*j, "settings", "seed")) s.seed = u64(*v, "settings.seed");
    if (const Json* v = r_.required(*j, "settings", "fast")) {
      if (auto b = r_.boolean(*v, "settings.fast")) s.fast = *b;
    }
  }

  void job(const Json& root, JobSpec& job) {
    const Json* j = r_.required(root, "", "job");
    if (!j || !r_.object(*j, "job", {"index", "variant", "run", "seed", "episodes"})) return;
    if (auto v = r_.required_integer(*j, "job", "index", 0, 100'000'000)) job.index = *v;
    if (auto v = r_.required_string(*j, "job", "variant")) job.variant = *v;
    if (auto v = r_.required_integer(*j, "job", "run", 0, 10000)) job.run = *v;
    if (const Json* v = r_.required(*j, "job", "seed")) job.seed = u64(*v, "job.seed");
    if (auto v = r_.required_integer(*j, "job", "episodes", 0, 1'000'000'000)) job.episodes = *v;
  }

  void maps(const Json& root, std::vector<MapResult>& out) {
    const Json* a = r_.required(root, "", "maps");
    if (!a || !r_.array(*a, "maps")) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Json& m = (*a)[i];
      const std::string p = index_path("maps", i);
      if (!r_.object(m, p, {"map", "pf", "gs", "updates", "picked", "delivered", "crashed", "timed_out", "choice"})) {
        continue;
      }
      MapResult r;
      if (auto v = r_.required_string(m, p, "map")) r.map = *v;
      if (auto v = r_.required_number(m, p, "pf", -1e9, 1e9)) r.pf = *v;
      if (auto v = r_.required_number(m, p, "gs", 0, 1e9)) r.gs = *v;
      if (auto v = r_.required_integer(m, p, "updates", 0, 1'000'000'000)) r.updates = *v;
      if (auto v = r_.required_integer(m, p, "picked", 0, 1'000'000)) r.picked = *v;
      if (auto v = r_.required_integer(m, p, "delivered", 0, 1'000'000)) r.delivered = *v;
      r.crashed = flag(m, p, "crashed");
      r.timed_out = flag(m, p, "timed_out");
      if (auto v = r_.required(m, p, "choice")) {
        if (auto s = r_.string(*v, join_path(p, "choice"))) r.choice = *s;
      }
      out.push_back(std::move(r));
    }
  }

  bool flag(const Json& obj, const std::string& path, const char* key) {
    const Json* v = r_.required(obj, path, key);
    if (!v) return false;
    return r_.boolean(*v, join_path(path, key)).value_or(false);
  }

  void policy(const Json& root, learn::Policy& out) {
    const Json* p = r_.required(root, "", "policy");
    if (!p) return;
    learn::PolicyLoadResult r = learn::parse_policy(p->dump());
    for (const Diagnostic& d : r.problems.items()) r_.error(join_path("policy", d.where), d.what);
    if (r.ok()) out = std::move(*r.policy);
  }

  JsonReader& r_;
};

std::string results_text(JobResult r) {
  r.train_seconds = 0.0;
  r.policy.program_version.clear();
  return serialize_job(r);
}

std::string join_errors(const std::vector<std::string>& lines, std::size_t max_lines = 12) {
  std::string out;
  for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i) out += (i ? "\n" : "") + lines[i];
  if (lines.size() > max_lines) out += "\n... and " + std::to_string(lines.size() - max_lines) + " more";
  return out;
}

}  // namespace

Settings resolve(const ExperimentSpec& e, Settings s) {
  if (s.runs <= 0) s.runs = s.fast ? 3 : e.default_runs;
  if (s.episodes <= 0) s.episodes = s.fast ? 300 : kThesisEpisodes;
  return s;
}

std::vector<JobSpec> plan_jobs(const ExperimentSpec& e, const Settings& s) {
  std::vector<JobSpec> jobs;
  for (const Variant& v : e.variants) {
    std::string seed_key = config_key(v);
    if (e.shared_seeds) {
      seed_key = "maps";
      for (const std::string& m : v.train_maps) seed_key += "|" + m;
    }
    const std::uint64_t base = Rng::derive(s.seed, fnv1a(seed_key));
    const double scaled = std::round(static_cast<double>(s.episodes) * v.thesis_episodes / kThesisEpisodes);
    const int episodes = v.thesis_episodes == 0 ? 0 : static_cast<int>(std::clamp(scaled, 1.0, 1e9));
    for (int r = 0; r < s.runs; ++r) {
      jobs.push_back({static_cast<int>(jobs.size()), v.id, r, learn::run_seed(base, r), episodes});
    }
  }
  return jobs;
}

Loaded<MapSet> load_maps(const ExperimentSpec& e, const std::string& maps_dir) {
  Loaded<MapSet> out;
  MapSet maps;
  std::vector<std::string> errors;
  for (const std::string& name : maps_of(e)) {
    if (is_generated_map(name)) {
      if (std::optional<learn::TrainMap> g = generated_map(name)) {
        maps.emplace(name, std::move(*g));
      } else {
        errors.push_back(name + ": expected a generated map gen-PRESET-SEED (presets small, medium, large)");
      }
      continue;
    }
    Loaded<learn::TrainMap> m = learn::load_train_map((fs::path(maps_dir) / (name + ".json")).string());
    if (m.ok()) {
      maps.emplace(name, std::move(*m.value));
    } else {
      errors.push_back(m.error);
    }
  }
  if (errors.empty()) {
    out.value = std::move(maps);
  } else {
    out.error = join_errors(errors);
  }
  return out;
}

const MapResult* JobResult::on(const std::string& map) const {
  for (const MapResult& m : maps) {
    if (m.map == map) return &m;
  }
  return nullptr;
}

JobResult run_job(const ExperimentSpec& e, const Settings& s, const JobSpec& job, const MapSet& maps,
                  const std::atomic<bool>* cancel) {
  const Variant* v = e.find_variant(job.variant);
  assert(v && "jobs come from plan_jobs of the same experiment");
  std::vector<learn::TrainMap> train;
  for (const std::string& name : v->train_maps) train.push_back(maps.at(name));
  learn::TrainConfig config = train_config(*v, job);
  for (const std::string& name : v->select_maps) config.select_maps.push_back(maps.at(name));

  // 1. Train (timed: the only non-deterministic figure of a job, reported apart).
  learn::TrainProgress progress;
  progress.cancel = cancel;
  const auto start = std::chrono::steady_clock::now();
  const learn::TrainResult trained = learn::train_sarsa(train, config, progress);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;

  // 2. Play the greedy policy once on every evaluation map.
  JobResult r;
  r.experiment = e.name;
  r.settings = s;
  r.job = job;
  r.policy = learn::make_policy(learn::grid_recipe(config, train), trained);
  r.decisions = trained.decisions;
  r.train_seconds = took.count();
  for (const std::string& name : v->eval_maps) {
    r.maps.push_back(evaluate(trained.q, config.features, maps.at(name), config.rewards));
  }
  return r;
}

std::vector<JobResult> run_jobs(const ExperimentSpec& e, const Settings& s, const std::vector<JobSpec>& jobs,
                                const MapSet& maps, int threads, const RunCallbacks& callbacks,
                                const std::atomic<bool>* cancel) {
  std::vector<std::optional<JobResult>> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  // Each worker takes the next job; a job's result depends only on its spec, not on the thread running it.
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size() || (cancel && cancel->load())) return;
      try {
        JobResult r = run_job(e, s, jobs[i], maps, cancel);
        const std::lock_guard<std::mutex> lock(mutex);
        if (cancel && cancel->load()) return;  // a run cut short by cancel is not a result
        if (callbacks.on_job) callbacks.on_job(r);
        results[i] = std::move(r);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  const int n = std::clamp(threads, 1, std::max(1, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  std::vector<JobResult> out;
  for (std::optional<JobResult>& r : results) {
    if (r) out.push_back(std::move(*r));
  }
  return out;
}

std::string job_file_name(const JobSpec& job) {
  char run[16];
  std::snprintf(run, sizeof run, "%04d", job.run);
  return "jobs/" + job.variant + ".run" + run + ".json";
}

std::string serialize_job(const JobResult& r) {
  Json j;
  j["format"] = kJobFormat;
  j["version"] = kJobVersion;
  j["experiment"] = r.experiment;
  j["settings"] = settings_json(r.settings);
  j["job"] = Json{{"index", r.job.index}, {"variant", r.job.variant}, {"run", r.job.run},
                  {"seed", r.job.seed},   {"episodes", r.job.episodes}};
  j["decisions"] = r.decisions;
  j["train_seconds"] = r.train_seconds;
  Json maps = Json::array();
  for (const MapResult& m : r.maps) maps.push_back(map_result_json(m));
  j["maps"] = std::move(maps);
  j["policy"] = Json::parse(learn::serialize_policy(r.policy));
  return j.dump(1) + "\n";
}

Loaded<JobResult> parse_job(const std::string& text, const std::string& source) {
  Loaded<JobResult> out;
  Diagnostics diag;
  if (std::optional<Json> root = parse_json_strict(text, diag)) {
    JsonReader reader(diag);
    out.value = JobParser(reader).parse(*root);
    if (!diag.empty()) out.value.reset();
  }
  if (!out.ok()) {
    if (diag.empty()) diag.add("", "not a valid experiment job file");
    out.error = join_errors(diag.format(source));
  }
  return out;
}

WriteResult write_job_file(const std::string& out_dir, const JobResult& r) {
  const fs::path path = fs::path(out_dir) / job_file_name(r.job);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) return {false, path.parent_path().string() + ": cannot create the folder: " + ec.message()};
  return write_file_atomically(path.string(), serialize_job(r));
}

Loaded<std::vector<JobResult>> load_job_dirs(const std::vector<std::string>& dirs) {
  Loaded<std::vector<JobResult>> out;
  std::vector<std::string> errors;
  std::vector<std::pair<std::string, JobResult>> found;  // file, job
  for (const std::string& dir : dirs) {
    const fs::path jobs = fs::path(dir) / "jobs";
    std::error_code ec;
    if (!fs::is_directory(jobs, ec)) {
      errors.push_back(jobs.string() + ": no such folder (expected the job files of `eurosim experiment run`)");
      continue;
    }
    std::vector<fs::path> files;
    for (const fs::directory_entry& f : fs::directory_iterator(jobs, ec)) {
      if (f.path().extension() == ".json") files.push_back(f.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::string text, why;
      if (!read_whole_file(f.string(), text, why, kMaxJobFileBytes)) {
        errors.push_back(f.string() + ": " + why);
        continue;
      }
      Loaded<JobResult> j = parse_job(text, f.string());
      if (j.ok()) {
        found.emplace_back(f.string(), std::move(*j.value));
      } else {
        errors.push_back(j.error);
      }
    }
  }
  if (errors.empty() && found.empty()) {
    std::string list;
    for (const std::string& d : dirs) list += (list.empty() ? "" : ", ") + d;
    errors.push_back(list + ": no job files (expected DIR/jobs/*.json)");
  }
  if (!errors.empty()) {
    out.error = join_errors(errors);
    return out;
  }

  // One experiment, one set of settings, every planned job exactly once.
  const std::string experiment = found.front().second.experiment;  // copies: the jobs are moved below
  const Settings settings = found.front().second.settings;
  const ExperimentSpec* e = find_experiment(experiment);
  if (!e) {
    out.error = found.front().first + ": experiment: unknown experiment \"" + experiment + "\"";
    return out;
  }
  const std::vector<JobSpec> plan = plan_jobs(*e, settings);
  std::vector<std::optional<JobResult>> by_index(plan.size());
  std::vector<std::string> by_file(plan.size());
  for (auto& [file, j] : found) {
    if (j.experiment != experiment || settings_json(j.settings) != settings_json(settings)) {
      errors.push_back(file + ": belongs to another run (experiment \"" + j.experiment + "\", settings " +
                       settings_json(j.settings).dump() + "; the first file has \"" + experiment + "\", " +
                       settings_json(settings).dump() + ")");
      continue;
    }
    const int i = j.job.index;
    if (i < 0 || static_cast<std::size_t>(i) >= plan.size() || plan[i].variant != j.job.variant ||
        plan[i].run != j.job.run || plan[i].seed != j.job.seed || plan[i].episodes != j.job.episodes) {
      errors.push_back(file + ": job: does not match job " + std::to_string(i) + " of the plan");
      continue;
    }
    if (by_index[i]) {
      if (results_text(*by_index[i]) != results_text(j)) {
        errors.push_back(file + ": job " + std::to_string(i) + " is also in " + by_file[i] + " with other results");
      }
      continue;
    }
    by_file[i] = file;
    by_index[i] = std::move(j);
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!by_index[i]) missing.push_back("job " + std::to_string(i) + " (" + plan[i].variant + " run " +
                                        std::to_string(plan[i].run) + ")");
  }
  if (!missing.empty()) {
    errors.push_back(std::to_string(missing.size()) + " of " + std::to_string(plan.size()) +
                     " jobs are missing: " + missing.front() + (missing.size() > 1 ? ", ..." : ""));
  }
  if (!errors.empty()) {
    out.error = join_errors(errors);
    return out;
  }
  std::vector<JobResult> all;
  for (std::optional<JobResult>& j : by_index) all.push_back(std::move(*j));
  out.value = std::move(all);
  return out;
}

}  // namespace eurosim::experiment
