// `eurosim train` and `eurosim eval`: SARSA policies on grid maps, and how close they come to the optimum.
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "app/ExitCodes.h"
#include "core/field/FieldTrainer.h"
#include "core/grid/GridSolver.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/Recipes.h"
#include "core/learn/Evaluation.h"
#include "core/learn/Training.h"

namespace eurosim::app {
namespace {

struct TrainArgs {
  std::vector<std::string> maps;
  std::string team;  ///< field maps only
  // Set by the recipe (--params) unless given: only options the user gave override it (`given`).
  std::string features;
  std::string weights;
  std::string params = learn::kDefaultRecipe;
  double alpha = 0, gamma = 0, rho = 0, alpha_decay = 0;
  double lambda = 0.0;
  std::string traces = "replacing";
  std::string approximator = "linear";
  std::string hidden = "32x32";
  double output_scale = 100.0;
  double rho_decay = 0.0;
  bool normalised_step = false;
  double delta_clip = 0.0;
  int select_every = 0;
  std::vector<std::string> select_maps;
  double crash_penalty = -100.0;
  double full_stand_bonus = 0.0;
  int episodes = 30000;
  std::uint64_t seed = 1;
  int runs = 1;
  int jobs = 0;
  std::string out;
  std::vector<std::string> opponents = {"static"};  ///< field maps only
  std::vector<double> durations = {90.0};           ///< field maps only
  std::set<std::string> given;                      ///< the options on the command line
  bool has(const char* option) const { return given.count(option) > 0; }
};

/// The field trainer's request: the field's defaults (field features, per-action heads, the "field"
/// recipe, 3,000 matches), then what the command line gave.
FieldTrainRequest field_request(const TrainArgs& a) {
  FieldTrainRequest r;
  const auto given = [&](const char* o) { return a.given.count(o) > 0; };
  r.map = a.maps.front();
  if (given("--features")) r.features = a.features;
  if (given("--weights")) r.weights = a.weights;
  r.params = field::field_params();
  if (given("--params")) {
    r.params = learn::recipe_config(*learn::find_recipe(a.params)).params;
    r.params_name = a.params;
  }
  if (given("--alpha")) r.params.alpha = a.alpha;
  if (given("--gamma")) r.params.gamma = a.gamma;
  if (given("--rho")) r.params.rho = a.rho;
  if (given("--alpha-decay")) r.params.alpha_decay = a.alpha_decay;
  if (given("--lambda")) r.params.lambda = a.lambda;
  if (given("--traces")) r.params.traces = *learn::parse_traces(a.traces);
  if (given("--rho-decay")) r.params.rho_decay = a.rho_decay;
  if (given("--normalised-step")) r.params.normalised_step = a.normalised_step;
  if (given("--delta-clip")) r.params.delta_clip = a.delta_clip;
  r.approximator = a.approximator;
  std::string error;
  learn::parse_hidden_layers(a.hidden, r.hidden, error);
  if (given("--output-scale")) r.output_scale = a.output_scale;
  r.opponents = a.opponents;
  r.durations = a.durations;
  if (given("--episodes")) r.episodes = a.episodes;
  r.seed = a.seed;
  r.team = a.team;
  r.runs = a.runs;
  r.jobs = a.jobs;
  r.select_every = a.select_every;
  r.out = a.out;
  return r;
}

/// The recipe named by --params, then every recipe option the user gave. Returns false (after printing why)
/// when an option's value is invalid.
bool train_config(const TrainArgs& a, learn::TrainConfig& config) {
  const learn::Recipe& r = *learn::find_recipe(a.params);  // --params is checked against the recipe names
  config = learn::recipe_config(r);
  std::string error;
  if (a.has("--features")) {
    const auto features = learn::parse_feature_set(a.features, error);
    if (!features) {
      std::cerr << "eurosim train: --features: " << error << "\n";
      return false;
    }
    config.features = *features;
  }
  if (a.has("--weights")) config.weights = a.weights == "per-action" ? learn::WeightsMode::PerAction : learn::WeightsMode::Single;
  learn::SarsaParams& p = config.params;
  if (a.has("--alpha")) p.alpha = a.alpha;
  if (a.has("--gamma")) p.gamma = a.gamma;
  if (a.has("--rho")) p.rho = a.rho;
  if (a.has("--alpha-decay")) p.alpha_decay = a.alpha_decay;
  if (a.has("--lambda")) p.lambda = a.lambda;
  if (a.has("--traces")) p.traces = *learn::parse_traces(a.traces);
  if (a.has("--rho-decay")) p.rho_decay = a.rho_decay;
  if (a.has("--normalised-step")) p.normalised_step = a.normalised_step;
  if (a.has("--delta-clip")) p.delta_clip = a.delta_clip;
  if (a.has("--approximator")) {
    config.approximator = a.approximator == "neural" ? learn::Approximator::Neural : learn::Approximator::Linear;
  }
  if (a.has("--hidden") && !learn::parse_hidden_layers(a.hidden, config.hidden, error)) {
    std::cerr << "eurosim train: --hidden: " << error << "\n";
    return false;
  }
  if (a.has("--select-every")) config.select_every = a.select_every;
  return true;
}

/// --params help: every recipe with all its values.
std::string recipes_help() {
  std::string out = "Recipe: sets features, weights, value function, SARSA parameters and snapshot selection; "
                    "options given override it.";
  for (const learn::Recipe& r : learn::recipes()) {
    out += "\n  " + r.name + ": " + learn::describe(r) + " (" + r.source + ")";
  }
  return out;
}

bool load_grid_maps(const std::vector<std::string>& paths, std::vector<learn::TrainMap>& out) {
  for (const std::string& path : paths) {
    Loaded<learn::TrainMap> map = learn::load_train_map(path);
    if (!map.ok()) {
      std::cerr << map.error << "\n";
      return false;
    }
    out.push_back(std::move(*map.value));
  }
  return true;
}

/// A one-line progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  explicit ProgressBar(int total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  void update(int done, double recent_pf, std::uint64_t episodes_done) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int width = 30;
    const int filled = total_ > 0 ? width * done / total_ : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << "/" << total_ << "  "
              << std::fixed << std::setprecision(0) << (secs > 0 ? static_cast<double>(episodes_done) / secs : 0.0) << " episodes/s  avg Pf "
              << std::setprecision(1) << recent_pf << std::defaultfloat << "   " << std::flush;
  }
  void finish() { std::cerr << "\n"; }

 private:
  int total_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

int train(const TrainArgs& a) {
  if (a.maps.size() == 1) {
    const std::optional<Map> first = load_map_reporting(a.maps.front());
    if (!first) return kExitBadInput;
    if (first->kind == MapKind::Field) return train_field_command(field_request(a));
  }
  std::vector<learn::TrainMap> maps;
  if (!load_grid_maps(a.maps, maps)) return kExitBadInput;
  learn::TrainConfig config;
  if (!train_config(a, config)) return kExitBadInput;
  config.output_scale = a.output_scale;
  if (!load_grid_maps(a.select_maps, config.select_maps)) return kExitBadInput;
  config.episodes = a.episodes;
  config.rewards.crash_penalty = a.crash_penalty;
  config.rewards.full_stand_bonus = a.full_stand_bonus;
  config.seed = a.seed;

  // Each run is an independent job with its own seed derived from --seed, so results do not depend on --jobs.
  const int jobs = std::max(1, std::min(a.runs, a.jobs > 0 ? a.jobs : static_cast<int>(std::thread::hardware_concurrency())));
  ProgressBar bar(a.runs * a.episodes);
  // The trainer reports every `every` episodes; the bar counts episodes over all runs.
  std::atomic<std::uint64_t> done{0};
  learn::RunCallbacks callbacks;
  callbacks.every = std::max(1, a.episodes / 50);
  callbacks.on_progress = [&](int, int, double recent_pf) {
    const std::uint64_t now = done += static_cast<std::uint64_t>(callbacks.every);
    bar.update(static_cast<int>(now), recent_pf, now);
  };
  callbacks.on_finished = [&](const learn::RunResult& r) {
    done += static_cast<std::uint64_t>(r.result.episodes_run % callbacks.every);
  };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<learn::RunResult> outcomes = learn::train_runs(maps, config, a.runs, jobs, callbacks);
  bar.update(static_cast<int>(done.load()), outcomes.empty() ? 0.0 : outcomes[0].greedy_pf, done.load());
  bar.finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout << "run  seed                   episodes  greedy Pf  status\n";
  std::size_t best = 0;
  for (std::size_t r = 0; r < outcomes.size(); ++r) {
    const learn::RunResult& o = outcomes[r];
    std::cout << std::setw(3) << r << "  " << std::setw(20) << o.seed << "  " << std::setw(9) << o.result.episodes_run
              << "  " << std::setw(9) << std::fixed << std::setprecision(1) << o.greedy_pf << std::defaultfloat << "  "
              << (o.result.diverged ? "diverged: " + o.result.message : std::string("ok")) << "\n";
    if (o.greedy_pf > outcomes[best].greedy_pf) best = r;
  }
  std::cout << "trained " << a.runs << " run(s) x " << a.episodes << " episodes in " << std::fixed
            << std::setprecision(2) << secs << " s with " << jobs << " job(s)\n" << std::defaultfloat;

  const auto to_policy = [&](const learn::RunResult& o) {
    learn::TrainConfig c = config;
    c.seed = o.seed;
    return learn::make_policy(learn::grid_recipe(c, maps), o.result);
  };
  const auto save = [](const std::string& path, const learn::Policy& p) {
    const WriteResult w = learn::save_policy(path, p);
    if (!w.ok) std::cerr << w.error << "\n";
    return w.ok;
  };
  bool ok = save(a.out, to_policy(outcomes[best]));
  if (a.runs > 1) {
    const std::string stem = a.out.size() > 5 && a.out.substr(a.out.size() - 5) == ".json" ? a.out.substr(0, a.out.size() - 5) : a.out;
    for (std::size_t r = 0; r < outcomes.size(); ++r) ok = save(stem + ".run" + std::to_string(r) + ".json", to_policy(outcomes[r])) && ok;
    std::cout << "wrote " << a.out << " (best: run " << best << ") and " << stem << ".runN.json for every run\n";
  } else {
    std::cout << "wrote " << a.out << "\n";
  }
  if (!ok) return kExitFailure;
  return outcomes[best].result.diverged ? kExitFailure : kExitOk;
}

struct EvalArgs {
  std::string policy;
  std::vector<std::string> maps;
  bool json = false;
};

int eval(const EvalArgs& a) {
  std::optional<learn::Policy> loaded;
  if (!load_policy_reporting(a.policy, loaded)) return kExitBadInput;
  std::vector<learn::TrainMap> maps;
  if (!load_grid_maps(a.maps, maps)) return kExitBadInput;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  if (!a.json) {
    std::cout << std::left << std::setw(22) << "map" << std::right << std::setw(7) << "Gs" << std::setw(9) << "Pf"
              << std::setw(9) << "updates" << std::setw(8) << "picked" << std::setw(11) << "delivered" << std::setw(7)
              << "crash" << std::setw(12) << "optimum Pf" << std::setw(9) << "ratio" << "\n";
  }
  const learn::Evaluation evaluation = learn::evaluate_policies({*loaded}, maps);
  for (std::size_t j = 0; j < maps.size(); ++j) {
    const learn::TrainMap& m = maps[j];
    const learn::PolicyOnMap& cell = evaluation.policies[0].maps[j];
    const grid::GridState& s = cell.final_state;
    const grid::Solution& best = cell.optimum;
    const double pf = cell.score;
    const double ratio = best.score != 0 ? pf / best.score : 0.0;
    if (a.json) {
      rows.push_back({{"map", m.name}, {"gs", game_score(s.outcome)}, {"pf", pf}, {"updates", s.outcome.updates},
                      {"picked", s.outcome.picked}, {"delivered", s.outcome.delivered}, {"crash", s.crashed},
                      {"optimum_pf", best.score}, {"optimum_status", grid::to_string(best.status)},
                      {"upper_bound_pf", best.upper_bound}, {"ratio", ratio}});
      continue;
    }
    std::cout << std::left << std::setw(22) << m.name << std::right << std::fixed << std::setprecision(1) << std::setw(7)
              << game_score(s.outcome) << std::setw(9) << pf << std::setw(9) << s.outcome.updates << std::setw(8)
              << s.outcome.picked << std::setw(11) << s.outcome.delivered << std::setw(7) << (s.crashed ? "yes" : "no")
              << std::setw(12) << best.score << (best.status == grid::SolveStatus::Optimal ? " " : "*") << std::setw(8)
              << std::setprecision(3) << ratio << std::defaultfloat << "\n";
  }
  if (a.json) {
    std::cout << rows.dump(2) << "\n";
  } else {
    std::cout << "(* best known by beam and local search, not proven optimal)\n";
  }
  return kExitOk;
}

}  // namespace

void add_train_commands(CLI::App& app, Action& action) {
  auto t = std::make_shared<TrainArgs>();
  CLI::App* train_cmd = app.add_subcommand("train", "Train a SARSA(lambda) policy with a linear or neural value function");
  train_cmd->add_option("--map", t->maps, "Grid maps (several: a random one per episode), or one field map")->required();
  add_team_option(train_cmd, t->team);
  train_cmd->add_option("--opponent", t->opponents, "Field maps: the training opponents, one per match in turn "
                                                    "(static, patrol, random, rival; several allowed)")
      ->check(CLI::IsMember({"static", "patrol", "random", "rival"}))
      ->capture_default_str();
  train_cmd->add_option("--duration", t->durations, "Field maps: match lengths in seconds, in turn (several allowed)")
      ->check(CLI::Range(1.0, 90.0))
      ->capture_default_str();
  std::vector<std::string> recipe_names;
  for (const learn::Recipe& r : learn::recipes()) recipe_names.push_back(r.name);
  train_cmd->add_option("--params", t->params, recipes_help())->check(CLI::IsMember(recipe_names))->capture_default_str();
  train_cmd->add_option("--features", t->features,
                        "Extractor (default: the recipe's): PosBoard|ActionStates|NoPosition[+Time][+NoDetect|+StaticThreat|"
                        "+DynamicThreat][+Opponent][+Stand][+Rollout][+Gap][+Density]");
  train_cmd->add_option("--weights", t->weights, "single (one weight vector) or per-action (one per action type); default: the recipe's")
      ->check(CLI::IsMember({"single", "per-action"}));
  train_cmd->add_option("--alpha", t->alpha, "Learning rate instead of the recipe's")->check(CLI::Range(1e-9, 1e6));
  train_cmd->add_option("--gamma", t->gamma, "Discount rate instead of the recipe's")->check(CLI::Range(0.0, 1.0));
  train_cmd->add_option("--rho", t->rho, "Exploration rate instead of the recipe's")->check(CLI::Range(0.0, 1.0));
  train_cmd->add_option("--alpha-decay", t->alpha_decay, "alpha_e = alpha / (1 + decay * e)")->check(CLI::Range(0.0, 1e6));
  train_cmd->add_option("--lambda", t->lambda, "SARSA(lambda) trace decay; 0 is SARSA(0)")->check(CLI::Range(0.0, 1.0));
  train_cmd->add_option("--traces", t->traces, "Eligibility traces: replacing or accumulating (with --lambda > 0)")
      ->check(CLI::IsMember({"replacing", "accumulating"}));
  train_cmd->add_option("--approximator", t->approximator,
                        "linear (w0 + sum wi Fi, the thesis) or neural (a tanh network on the same features)")
      ->check(CLI::IsMember({"linear", "neural"}));
  train_cmd->add_option("--hidden", t->hidden, "Hidden layers of the network, e.g. 32x32 (neural only)");
  train_cmd->add_option("--output-scale", t->output_scale, "The network learns Q / scale (neural only)")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  train_cmd->add_option("--rho-decay", t->rho_decay, "rho_e = rho / (1 + decay * e)")->check(CLI::Range(0.0, 1e6));
  train_cmd->add_flag("--normalised-step,!--no-normalised-step", t->normalised_step,
                      "Step size alpha / |grad Q|^2 (normalised LMS), or not");
  train_cmd->add_option("--delta-clip", t->delta_clip, "Clip the TD error to +-C (in output-scale units; 0: off)")
      ->check(CLI::Range(0.0, 1e9));
  train_cmd->add_option("--select-every", t->select_every,
                        "Every N episodes play the greedy policy on the selection maps and keep the best snapshot (0: keep the last weights)")
      ->check(CLI::Range(0, 100000000));
  train_cmd->add_option("--select-map", t->select_maps, "Maps for --select-every (default: the training maps)");
  train_cmd->add_option("--crash-penalty", t->crash_penalty, "Reward added when a pick crashes into the opponent")
      ->check(CLI::Range(-1e6, 0.0))
      ->capture_default_str();
  train_cmd->add_option("--full-stand-bonus", t->full_stand_bonus,
                        "Reward added per delivery of a full load (the thesis's bonus variants)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  train_cmd->add_option("--episodes", t->episodes, "Episodes per run")->check(CLI::Range(1, 100000000))->capture_default_str();
  train_cmd->add_option("--seed", t->seed, "Seed; run r uses a seed derived from it")->capture_default_str();
  train_cmd->add_option("--runs", t->runs, "Independent runs")->check(CLI::Range(1, 10000))->capture_default_str();
  train_cmd->add_option("--jobs", t->jobs, "Parallel runs (0: every core)")->check(CLI::Range(0, 256));
  train_cmd->add_option("-o,--output", t->out, "Policy file to write (the best run when --runs > 1)")->required();
  train_cmd->callback([&action, t, train_cmd] {
    for (const CLI::Option* o : train_cmd->get_options()) {
      if (o->count() > 0) t->given.insert(o->get_name());
    }
    action = [t] { return train(*t); };
  });

  auto e = std::make_shared<EvalArgs>();
  CLI::App* eval_cmd = app.add_subcommand("eval", "Evaluate a policy greedily on grid maps, beside the optimum");
  eval_cmd->add_option("--policy", e->policy, "Policy file")->required();
  eval_cmd->add_option("--map", e->maps, "Grid maps")->required();
  eval_cmd->add_flag("--json", e->json, "Print JSON");
  eval_cmd->callback([&action, e] { action = [e] { return eval(*e); }; });
}

}  // namespace eurosim::app
