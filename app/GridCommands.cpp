// `eurosim map generate` and `eurosim solve`: grid maps of the thesis's presets and their exact optimum.
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "app/ExitCodes.h"
#include "core/grid/GridSolver.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/SarsaTrainer.h"
#include "core/world/MapFile.h"

namespace eurosim::app {
namespace {

struct GenerateArgs {
  std::string preset;
  std::uint64_t seed = 1;
  int time_limit = 0;
  bool opponent = false;
  int blocked = 0;
  int boxes = 0;   // 0: the preset's
  int stands = 0;  // 0: the preset's
  std::string name;
  std::string out;
};

int generate(const GenerateArgs& a) {
  auto preset = grid::find_preset(a.preset);
  if (!preset) {
    std::cerr << "eurosim map generate: --preset: expected small, medium or large, got \"" << a.preset << "\"\n";
    return kExitBadInput;
  }
  if (a.boxes > 0) preset->boxes = a.boxes;
  if (a.stands > 0) preset->stands = a.stands;
  if (!grid::preset_fits(*preset, a.blocked)) {
    std::cerr << "eurosim map generate: " << preset->boxes << " boxes, " << preset->stands << " stands and "
              << a.blocked << " blocked cells do not fit beside the start on a " << preset->width_cells << "x"
              << preset->height_cells << " grid\n";
    return kExitBadInput;
  }
  grid::GenerateOptions o;
  o.preset = *preset;
  o.seed = a.seed;
  if (a.time_limit > 0) o.time_limit_updates = a.time_limit;
  o.opponent = a.opponent;
  o.blocked_cells = a.blocked;
  Map map = grid::generate_grid_map(o);
  if (!a.name.empty()) map.name = a.name;
  const WriteResult w = save_map_file(a.out, map);
  if (!w.ok) {
    std::cerr << w.error << "\n";
    return kExitFailure;
  }
  std::cout << "wrote " << a.out << " (" << map.name << ")\n";
  return kExitOk;
}

struct SolveArgs {
  std::string map;
  std::string team;  ///< field maps only
  std::string objective = "pf";
  std::string method = "auto";
  grid::SearchOptions search;
  std::vector<std::string> policies;  // their greedy episodes start the local search
  bool json = false;
  FieldSolveOptions field;  ///< field maps only
};

std::string action_text(const GridSpec& g, grid::GridAction a) {
  const Cell c = a.kind == grid::GridAction::Kind::PickBox ? g.boxes[static_cast<std::size_t>(a.target)]
                                                           : g.stands[static_cast<std::size_t>(a.target)];
  const std::string what = a.kind == grid::GridAction::Kind::PickBox ? "PickBox" : "Deliver";
  return what + "(" + std::to_string(a.target) + ") at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

void print_table(const Map& map, const grid::Solution& s, const std::string& objective, double seconds) {
  std::cout << "Map " << map.name << ": " << objective << " = " << s.score << " (" << grid::to_string(s.status);
  if (s.status == grid::SolveStatus::BestKnown) {
    std::cout << ", upper bound " << s.upper_bound << ", gap at most "
              << std::setprecision(3) << 100.0 * (s.upper_bound - s.score) / std::max(1.0, std::abs(s.upper_bound)) << "%";
  }
  std::cout << std::setprecision(6) << ")\n";
  std::cout << "  delivered " << s.outcome.delivered << ", picked " << s.outcome.picked << ", updates "
            << s.outcome.updates << "; " << s.states << " states";
  if (s.iterations > 0) std::cout << " (" << s.iterations << " local-search moves)";
  std::cout << " in " << std::fixed << std::setprecision(3) << seconds << " s\n" << std::defaultfloat;
  if (s.stopped_by_time) {
    std::cout << "  stopped by --time-limit after " << s.iterations << " moves (--iterations " << s.iterations
              << " without a time limit reproduces this result)\n";
  }
  std::cout << "\n  step  action                          updates\n";
  grid::GridEnv env(map.grid);
  grid::GridState st = env.initial_state();
  for (std::size_t i = 0; i < s.actions.size(); ++i) {
    const grid::StepResult r = env.step(st, s.actions[i]);
    std::cout << "  " << std::setw(4) << i + 1 << "  " << std::left << std::setw(32) << action_text(map.grid, s.actions[i])
              << std::right << std::setw(7) << r.duration << "\n";
  }
}

int solve(const SolveArgs& a) {
  std::optional<Map> map = load_map_for_team(a.map, a.team);
  if (!map) return kExitBadInput;
  if (map->kind == MapKind::Field) {
    FieldSolveOptions f = a.field;
    f.json = a.json;
    return solve_field_map(a.map, *map, f);
  }
  const grid::Objective obj = a.objective == "gs" ? grid::Objective::GameScore : grid::Objective::Performance;
  const grid::GridEnv env(map->grid);
  grid::SearchOptions search = a.search;
  for (const std::string& path : a.policies) {
    std::optional<learn::Policy> policy;
    if (!load_policy_reporting(path, policy)) return kExitBadInput;
    std::vector<grid::GridAction> episode;
    learn::play_greedy(policy->q, env, policy->features, &episode);
    search.starts.push_back(std::move(episode));
  }
  const auto start = std::chrono::steady_clock::now();
  grid::Solution s;
  if (a.method == "exact") {
    s = grid::solve_exact(env, obj);
    if (s.status == grid::SolveStatus::TooLarge) {
      std::cerr << a.map << ": the exact solver would need " << grid::exact_state_count(map->grid)
                << " states (at most " << grid::ExactSolverLimits{}.max_states << "); use --method auto or search\n";
      return kExitBadInput;
    }
  } else if (a.method == "search") {
    s = grid::solve_search(env, obj, search);
  } else if (a.method == "beam") {
    s = grid::solve_beam(env, obj, search.beam_width);
  } else if (a.method == "greedy") {
    s = grid::solve_greedy(env, obj);
  } else if (a.method == "random") {
    s = grid::solve_random(env, obj, search.seed);
  } else {
    s = grid::solve_best(env, obj, {}, search);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.json) {
    print_table(*map, s, a.objective == "gs" ? "Gs" : "Pf", seconds);
    return kExitOk;
  }
  nlohmann::ordered_json j{{"map", map->name}, {"objective", a.objective}, {"method", a.method},
                           {"status", grid::to_string(s.status)}, {"score", s.score}, {"upper_bound", s.upper_bound},
                           {"delivered", s.outcome.delivered}, {"picked", s.outcome.picked},
                           {"updates", s.outcome.updates}, {"states", s.states}, {"iterations", s.iterations},
                           {"stopped_by_time", s.stopped_by_time}, {"actions", nlohmann::json::array()}};
  for (grid::GridAction act : s.actions) {
    j["actions"].push_back({{"kind", act.kind == grid::GridAction::Kind::PickBox ? "pick_box" : "deliver"},
                            {"target", act.target}});
  }
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_grid_commands(CLI::App& app, Action& action) {
  CLI::App* map = app.get_subcommand("map");
  auto g = std::make_shared<GenerateArgs>();
  CLI::App* gen = map->add_subcommand("generate", "Generate a random grid map of a thesis preset (table 5.1)");
  gen->add_option("--preset", g->preset, "small (10x10, 6 boxes, 1 stand), medium (30x20, 14, 2) or large (60x40, 50, 7)")
      ->required()
      ->check(CLI::IsMember({"small", "medium", "large"}));
  gen->add_option("--seed", g->seed, "Seed of the placement")->capture_default_str();
  gen->add_option("--time-limit", g->time_limit, "Episode limit in updates (0: none)")->check(CLI::Range(0, 1000000));
  gen->add_flag("--opponent", g->opponent, "Place an opponent next to one box (threat distance 1)");
  gen->add_option("--blocked", g->blocked, "Random blocked cells (everything stays reachable)")->check(CLI::Range(0, 100000));
  gen->add_option("--boxes", g->boxes, "Boxes instead of the preset's number (same grid)")->check(CLI::Range(1, 10000));
  gen->add_option("--stands", g->stands, "Stands instead of the preset's number (same grid)")->check(CLI::Range(1, 1000));
  gen->add_option("--name", g->name, "Map name (default: PRESET_seedN)");
  gen->add_option("-o,--output", g->out, "Map file to write")->required();
  gen->callback([&action, g] { action = [g] { return generate(*g); }; });

  auto s = std::make_shared<SolveArgs>();
  CLI::App* solve_cmd = app.add_subcommand("solve", "Optimal (or best-known) plan of a grid map or the field, with its bound");
  solve_cmd->add_option("--map", s->map, "Grid map file, or a field map (maps/eurobot2015.json)")->required();
  add_team_option(solve_cmd, s->team);
  solve_cmd->add_option("--objective", s->objective, "pf (performance, eq. 5.1) or gs (game score, eq. 5.2)")
      ->check(CLI::IsMember({"pf", "gs"}))
      ->capture_default_str();
  solve_cmd->add_option("--method", s->method,
                        "auto (exact DP up to 2^25 states, else search), exact (DP up to 2^28 states = 1 GiB), "
                        "search (beam, then local search, with an upper bound), beam, greedy, random")
      ->check(CLI::IsMember({"auto", "exact", "search", "beam", "greedy", "random"}))
      ->capture_default_str();
  add_field_solve_options(solve_cmd, s->field);
  CLI::Option* time_limit = solve_cmd->add_option("--time-limit", s->search.time_limit_s,
                        "Seconds the search may take at most (0: no limit). Grid maps: the local search, which "
                        "otherwise stops after --iterations; field maps: 60 s unless given")
      ->check(CLI::Range(0.0, 1e6));
  solve_cmd->add_option("--iterations", s->search.iterations, "Local-search moves (deterministic for a --seed)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1'000'000'000'000}))
      ->capture_default_str();
  CLI::Option* beam = solve_cmd->add_option("--beam-width", s->search.beam_width,
                        "States the beam keeps per decision (field maps: partial plans per step, 128 unless given)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  solve_cmd->add_option("--seed", s->search.seed, "Seed of the local search (and of --method random)")->capture_default_str();
  solve_cmd->add_option("--policy", s->policies, "Policy files whose greedy episodes also start the local search");
  solve_cmd->add_flag("--json", s->json, "Print the result as JSON");
  solve_cmd->callback([&action, s, time_limit, beam] {
    if (time_limit->count() > 0) s->field.time_limit_s = s->search.time_limit_s;
    if (beam->count() > 0) s->field.beam_width = s->search.beam_width;
    action = [s] { return solve(*s); };
  });
}

}  // namespace eurosim::app
