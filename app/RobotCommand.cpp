// `eurosim robot`: the robot emulator, a separate process that speaks the robot's protocols over ZeroMQ
// (telemetry PUB, MotorController REP), for the live view and for tests without hardware.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "app/Cli.h"
#include "net/CurveKeys.h"
#include "net/Endpoint.h"
#include "app/ExitCodes.h"
#include "net/RobotEmulator.h"
#include "app/StopSignal.h"
#include "core/common/AtomicFile.h"

namespace eurosim::app {
namespace {

struct RobotArgs {
  std::string map;
  std::string team;
  std::string policy;
  net::EmulatorOptions emulator;
  bool allow_remote = false;
  double duration_s = 0.0;
  std::string log;
  std::string server_key;
  std::vector<std::string> allowed_client_keys;
};

/// Fills in what the options only name (map, policy, keys); false after printing the problem.
bool resolve_inputs(RobotArgs& a, std::optional<Map>& map, std::optional<learn::Policy>& policy) {
  map = load_map_for_team(a.map, a.team);
  if (!map) return false;
  if (map->kind != MapKind::Field || map->robots.empty()) {
    std::cerr << a.map << ": kind: the robot emulator needs a field map with a robot\n";
    return false;
  }
  if (!load_policy_reporting(a.policy, policy)) return false;
  if (policy && !policy_fits_map(a.policy, *policy, *map)) return false;
  if (policy) a.emulator.policy = {&policy->q, policy->features};
  if (a.server_key.empty()) return true;
  std::string error;
  a.emulator.commands.curve = net::load_server_curve(a.server_key, a.allowed_client_keys, error);
  if (!a.emulator.commands.curve) std::cerr << error << "\n";
  return a.emulator.commands.curve.has_value();
}

int run_robot(RobotArgs a) {
  std::optional<Map> map;
  std::optional<learn::Policy> policy;
  if (!resolve_inputs(a, map, policy)) return kExitBadInput;
  a.emulator.telemetry.allow_remote = a.emulator.commands.allow_remote = a.allow_remote;
  // An endpoint the bind guard refuses is a usage error (exit 2), unlike a port already in use (exit 1).
  for (const std::string* endpoint : {&a.emulator.telemetry.endpoint, &a.emulator.commands.endpoint}) {
    if (const std::string why = net::check_bind_endpoint(*endpoint, a.allow_remote); !why.empty()) {
      std::cerr << "eurosim robot: " << why << "\n";
      return kExitBadInput;
    }
  }
  a.emulator.keep_log = !a.log.empty();
  net::RobotEmulator robot(*map, a.emulator);
  std::string error;
  install_stop_signals();
  if (!robot.start(error)) {
    std::cerr << error << "\n";
    return kExitFailure;
  }
  // Parents (tests, scripts) read the bound endpoints from these lines, useful with port `*`.
  std::cout << "telemetry " << robot.telemetry_endpoint() << "\ncommands " << robot.command_endpoint()
            << (a.emulator.commands.curve ? " (CURVE)" : "") << std::endl;
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (!stop_requested() && (a.duration_s <= 0.0 || elapsed_s() < a.duration_s))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  robot.stop();
  std::cout << "published " << robot.poses_published() << " samples, refused " << robot.commands_refused()
            << " unauthenticated clients and " << robot.commands_bad_framing() << " requests of other than one frame"
            << std::endl;
  if (a.log.empty()) return kExitOk;
  const WriteResult w = write_file_atomically(a.log, robot.true_log_text());
  if (!w.ok) std::cerr << w.error << "\n";
  return w.ok ? kExitOk : kExitFailure;
}

}  // namespace

void add_robot_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<RobotArgs>();
  a->map = default_map_path();
  CLI::App* cmd = app.add_subcommand(
      "robot", "Robot emulator: serves the MotorController API and publishes telemetry over ZeroMQ until SIGINT/SIGTERM");
  cmd->add_option("--map", a->map, "Field map (its first robot: start pose, speed limits)")->capture_default_str();
  add_team_option(cmd, a->team);
  cmd->add_option("--bind-telemetry", a->emulator.telemetry.endpoint, "Telemetry PUB endpoint (port * lets the OS choose)")
      ->capture_default_str();
  cmd->add_option("--bind-commands", a->emulator.commands.endpoint, "MotorController REP endpoint")->capture_default_str();
  cmd->add_flag("--allow-remote", a->allow_remote, "Allow binding addresses other than loopback");
  cmd->add_option("--rate", a->emulator.rate_hz, "Telemetry samples per second")
      ->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  cmd->add_option("--noise", a->emulator.noise_mm, "Uniform noise on published x and y [mm]")
      ->check(CLI::Range(0.0, 500.0))->capture_default_str();
  cmd->add_option("--latency-ms", a->emulator.latency_ms, "Delay every message by this much [ms]")
      ->check(CLI::Range(0.0, 10000.0))->capture_default_str();
  cmd->add_flag("--autonomous", a->emulator.autonomous, "Play a full match in real time (motion commands are refused)");
  cmd->add_option("--policy", a->policy, "Planner policy of the autonomous match (default: A* goal by goal)");
  cmd->add_option("--duration", a->duration_s, "Stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 1e6))->capture_default_str();
  cmd->add_option("--seed", a->emulator.seed, "Seed of the noise and the match")->capture_default_str();
  cmd->add_option("--log", a->log, "Write the true poses (time_s x_mm y_mm theta_rad per sample) here at exit");
  cmd->add_option("--server-key", a->server_key, "CURVE server secret key file: only allowed clients may command");
  cmd->add_option("--allowed-client-key", a->allowed_client_keys, "Client public key file allowed with --server-key")
      ->expected(1, 100);
  cmd->callback([&action, a] { action = [a] { return run_robot(*a); }; });
}

}  // namespace eurosim::app
