#include "app/Cli.h"

#include <cstdlib>
#include <iostream>

#include "app/DataPaths.h"
#include "app/ExitCodes.h"
#include "core/Version.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"

namespace eurosim::app {
namespace {

constexpr const char* kDescription =
    "EuroSim: simulator and strategy workbench for a Eurobot 2015 (RoboMovies) robot.\n"
    "Without a subcommand it opens the GUI on the default map when a display is available.";

constexpr const char* kFooter =
    "\nExit codes: 0 success, 1 runtime failure, 2 bad input or usage; live, sim --robot and teleop: 3 never\n"
    "connected (no telemetry / the robot never answered), 4 connection lost (and not back at the end).\n"
    "Run 'eurosim SUBCOMMAND --help' for the options of a subcommand.";

}  // namespace

std::string default_map_path() {
  if (const char* env = std::getenv("EUROSIM_MAP"); env != nullptr && *env != '\0') return env;
  return data_dirs().file("maps/eurobot2015.json");
}

std::string default_policy_path() {
  if (const char* env = std::getenv("EUROSIM_POLICY"); env != nullptr && *env != '\0') return env;
  return data_dirs().file("policies/default.json");
}

std::optional<Map> load_map_reporting(const std::string& path) {
  MapLoadResult r = load_map_file(path);
  if (!r.ok()) {
    for (const std::string& line : r.problems.format(path)) std::cerr << line << "\n";
  }
  return std::move(r.map);
}

void add_team_option(CLI::App* cmd, std::string& team) {
  cmd->add_option("--team", team,
                  "Our colour, yellow or green (default: the map's robot's); one map serves both: for the other colour "
                  "the robots change sides and the engine plays the mirror image")
      ->check(CLI::IsMember({"yellow", "green"}));
}

std::optional<Map> load_map_for_team(const std::string& path, const std::string& team, Map* as_file) {
  std::optional<Map> map = load_map_reporting(path);
  if (map && as_file != nullptr) *as_file = *map;
  if (!map || team.empty() || map->kind != MapKind::Field || map->robots.empty()) return map;
  const Team t = *parse_playing_team(team);
  if (t == map->robots[0].team) return map;
  std::string error;
  std::optional<Map> played = play_as(*map, t, error);
  if (!played) {
    std::cerr << path << ": robots[0].team: " << error << "\n";
    return std::nullopt;
  }
  const std::vector<std::string> lonely = unmirrored_parts(*map);
  if (!lonely.empty()) {
    std::cerr << path << ": warning: " << lonely.size() << " part" << (lonely.size() == 1 ? " has" : "s have")
              << " no mirror image, so the " << team << " match is not the mirror of the other (" << lonely.front()
              << (lonely.size() > 1 ? ", ..." : "") << "; eurosim map check lists them)\n";
  }
  return played;
}

bool load_policy_reporting(const std::string& path, std::optional<learn::Policy>& out) {
  out.reset();
  if (path.empty()) return true;
  learn::PolicyLoadResult r = learn::load_policy_file(path);
  if (!r.ok()) {
    for (const std::string& line : r.problems.format(path)) std::cerr << line << "\n";
    return false;
  }
  out = std::move(r.policy);
  return true;
}

bool policy_fits_map(const std::string& path, const learn::Policy& policy, const Map& map) {
  std::string problem;
  if (map.kind == MapKind::Field) {
    problem = goap::field_policy_problem(policy.features, policy.q);
  } else if (learn::is_field_set(policy.features)) {
    problem = "features \"" + policy.features.name + "\" are field features: a grid map needs a grid policy "
              "(PosBoard, ActionStates or NoPosition)";
  }
  if (problem.empty()) return true;
  std::cerr << path << ": features: " << problem << "\n";
  return false;
}

std::optional<Map> load_grid_map_reporting(const std::string& path, const std::string& command) {
  std::optional<Map> map = load_map_reporting(path);
  if (map && map->kind != MapKind::Grid) {
    std::cerr << path << ": kind: " << command << " needs a grid map, got a field map\n";
    return std::nullopt;
  }
  return map;
}

int run_cli(int argc, char** argv) {
  CLI::App app{kDescription, "eurosim"};
  app.footer(kFooter);
  app.set_version_flag("--version", std::string("eurosim ") + version_string());
  app.require_subcommand(0, 1);
  bool paths = false;
  app.add_flag("--paths", paths, "Print where the program looks for its data and what it found (as eurosim doctor)");
  Action action;
  add_map_commands(app, action);
  add_grid_commands(app, action);
  add_train_commands(app, action);
  add_experiment_commands(app, action);
  add_plan_command(app, action);
  add_sim_command(app, action);
  add_robot_command(app, action);
  add_teleop_command(app, action);
  add_live_command(app, action);
  add_keys_command(app, action);
  add_gui_command(app, action);
  add_replay_command(app, action);
  add_doctor_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  if (action) return action();
  if (paths) return run_doctor();
  // No subcommand: the GUI when it can be shown, otherwise help.
  if (gui_possible()) return open_default_gui();
  std::cout << app.help();
  return kExitOk;
}

}  // namespace eurosim::app
