#include "app/Cli.h"

#include <cstdlib>
#include <iostream>

#include "app/DataPaths.h"
#include "app/ExitCodes.h"
#include "core/Version.h"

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
