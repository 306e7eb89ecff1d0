#pragma once
/// The `eurosim` command line: subcommands registered on one CLI11 app, each returning an exit code.
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/learn/PolicyFile.h"
#include "core/world/Map.h"

namespace eurosim::app {

/// Runs the program with argv and returns its exit code; everything it prints goes to `out` / `err`.
int run_cli(int argc, char** argv);

/// The action a parsed subcommand runs; returns an exit code (ExitCodes.h).
using Action = std::function<int()>;

/// Registered by each command family: adds its subcommands to `app` and stores the chosen action.
void add_map_commands(CLI::App& app, Action& action);
void add_gui_command(CLI::App& app, Action& action);
/// `eurosim replay`: a recording or match record in the workbench, or checked headless (--summary).
void add_replay_command(CLI::App& app, Action& action);
/// Adds `map generate` (needs the `map` subcommand) and `solve`.
void add_grid_commands(CLI::App& app, Action& action);
/// `eurosim solve` on a field map (app/FieldSolveCommand.cpp).
struct FieldSolveOptions {
  double duration_s = 90.0;
  std::string opponent = "static";
  double time_limit_s = 60.0;
  int beam_width = 128;
  std::string out;
  bool json = false;
};
void add_field_solve_options(CLI::App* solve, FieldSolveOptions& o);
int solve_field_map(const std::string& path, const Map& map, const FieldSolveOptions& o);

/// `eurosim train` on a field map (app/FieldTrainCommand.cpp): what the options say, resolved.
struct FieldTrainRequest {
  std::string map;
  std::string team;  ///< our colour (empty: the map's); the learner plays in the team's own frame
  std::string features = "Field+Opponent";
  std::string weights = "per-action";
  learn::SarsaParams params;
  std::string params_name = "field";
  std::string approximator = "linear";
  std::vector<int> hidden = {32, 32};
  double output_scale = 10.0;
  std::vector<std::string> opponents = {"static"};
  std::vector<double> durations = {90.0};
  int episodes = 3000;
  std::uint64_t seed = 1;
  int runs = 1;
  int jobs = 0;
  int select_every = 0;
  std::string out;
};
int train_field_command(const FieldTrainRequest& r);

/// Adds `sim`.
void add_sim_command(CLI::App& app, Action& action);
/// Adds `robot` (the robot emulator on ZeroMQ).
void add_robot_command(CLI::App& app, Action& action);
/// `eurosim teleop`: drive the robot by hand from commands on stdin (app/TeleopCommand.cpp).
void add_teleop_command(CLI::App& app, Action& action);
/// Adds `live` (the headless live viewer).
void add_live_command(CLI::App& app, Action& action);
/// Adds `keys generate` (CURVE key pairs of the command link).
void add_keys_command(CLI::App& app, Action& action);
/// Adds `plan`.
void add_plan_command(CLI::App& app, Action& action);
/// Adds `train` and `eval`.
void add_train_commands(CLI::App& app, Action& action);

/// Adds `experiment list|run|plan|merge` (the thesis's chapter 5 experiments).
void add_experiment_commands(CLI::App& app, Action& action);

/// Adds `doctor`: where the program looks for its data, font and settings, and what it found there.
void add_doctor_command(CLI::App& app, Action& action);
/// The report of `eurosim doctor` (also `eurosim --paths`); exit 0 when everything was found, else 1.
int run_doctor();

/// Opens the GUI on the default map (used when `eurosim` runs without a subcommand and a display exists).
int open_default_gui();

/// True when this build has the GUI and a display is available.
bool gui_possible();

// --- Shared by the commands (app/Cli.cpp): loading their inputs with every problem printed, the defaults.

/// Loads a map, or prints every problem to stderr as `FILE: WHERE: WHAT` and returns nullopt.
std::optional<Map> load_map_reporting(const std::string& path);

/// `--team yellow|green` on a command (empty: the colour the map gives our robot).
void add_team_option(CLI::App* cmd, std::string& team);
/// The map loaded with our robot on `team` (play_as; empty keeps the map's colour, and grid maps or maps
/// without a robot are returned as they are), or nullopt after
/// printing `FILE: robots[0].team: why`. A map with parts that have no mirror image gets a warning when
/// played as the other colour. `as_file`, when given, gets the map as the file has it (its hash names the file).
std::optional<Map> load_map_for_team(const std::string& path, const std::string& team, Map* as_file = nullptr);

/// As load_map_reporting, and also rejects field maps (`command` names who needs a grid map).
std::optional<Map> load_grid_map_reporting(const std::string& path, const std::string& command);

/// Loads a policy file, or prints every problem as `FILE: WHERE: WHAT` and returns false; an empty path
/// leaves `out` empty and succeeds.
bool load_policy_reporting(const std::string& path, std::optional<learn::Policy>& out);

/// True when `policy` (read from `path`) can rate the actions of `map`: a field policy on a field map, a grid
/// policy on a grid map; otherwise prints `PATH: features: why` and returns false.
bool policy_fits_map(const std::string& path, const learn::Policy& policy, const Map& map);

/// Path of the default map: $EUROSIM_MAP when set, else maps/eurobot2015.json of the data folder (DataPaths.h).
std::string default_map_path();
/// The policy the workbench and `eurosim sim` open with: $EUROSIM_POLICY, else policies/default.json of the
/// data folder.
std::string default_policy_path();

}  // namespace eurosim::app
