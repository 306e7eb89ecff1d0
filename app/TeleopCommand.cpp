// `eurosim teleop`: drive the robot (or `eurosim robot`) by hand over the MotorController API, from a script of
// commands on stdin (or --input FILE): the check of drives, actuators and link before a match. The safety
// rules are core/telemetry/Teleop.h's; this file is the link: timeouts, exit codes, printing.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>

#include "app/Cli.h"
#include "app/ExitCodes.h"
#include "app/StopSignal.h"
#include "core/common/Text.h"
#include "core/telemetry/Teleop.h"
#include "net/CommandClient.h"
#include "net/CurveKeys.h"

namespace eurosim::app {
namespace {

struct TeleopArgs {
  std::string endpoint = "tcp://127.0.0.1:5557";
  std::string map;
  std::string team;
  std::string input = "-";
  std::string client_key;
  std::string server_public_key;
  int timeout_ms = 500;
  double connect_timeout_s = 2.0;
  double lost_after_s = 3.0;
  double tick_s = 0.05;
};

using Clock = std::chrono::steady_clock;

/// The link to the robot: one request at a time, the robot's state after every get_state, and how long it
/// has been silent.
class Link {
 public:
  Link(net::CommandClientOptions options, FieldSpec field) : client_(std::move(options)), field_(field) {}

  enum class Result { Ok, Refused, NoReply };

  Result send(const telemetry::Command& c) {
    telemetry::Request r;
    r.id = next_id_++;
    r.command = c;
    const net::CommandResult result = client_.request(telemetry::encode_request(r));
    if (!result.ok) {
      error_ = result.error;
      return Result::NoReply;
    }
    answered_ = true;
    last_answer_ = Clock::now();
    const telemetry::DecodedReply d = telemetry::decode_reply(result.reply, field_);
    if (!d.reply) {
      error_ = "bad reply to " + std::string(telemetry::command_name(c)) + ": " + d.error;
      return Result::Refused;
    }
    if (!d.reply->ok) {
      error_ = std::string(telemetry::command_name(c)) + " refused: " + printable(d.reply->error, 256);
      return Result::Refused;
    }
    if (d.reply->state) {
      state_.pose = d.reply->state->pose;
      state_.driving = d.reply->state->driving;
      state_.queue_length = d.reply->state->queue_length;
    }
    return Result::Ok;
  }

  bool answered() const { return answered_; }
  double silent_s() const { return std::chrono::duration<double>(Clock::now() - last_answer_).count(); }
  const telemetry::TeleopRobotState& state() const { return state_; }
  const std::string& error() const { return error_; }

 private:
  net::CommandClient client_;
  FieldSpec field_;
  std::int64_t next_id_ = 1;
  bool answered_ = false;
  Clock::time_point last_answer_ = Clock::now();
  telemetry::TeleopRobotState state_;
  std::string error_;
};

void print_state(const telemetry::TeleopRobotState& s) {
  std::cout << std::fixed << std::setprecision(1) << "pose " << s.pose.position_mm.x << " " << s.pose.position_mm.y << " " << std::setprecision(4)
            << s.pose.theta_rad << std::defaultfloat << " driving " << (s.driving ? 1 : 0) << " queue " << s.queue_length
            << std::endl;
}

int run_teleop(const TeleopArgs& a) {
  std::optional<Map> map = load_map_for_team(a.map, a.team);
  if (!map) return kExitBadInput;
  if (map->kind != MapKind::Field || map->robots.empty()) {
    std::cerr << a.map << ": kind: teleop needs a field map with a robot (its speed limits)\n";
    return kExitBadInput;
  }
  std::ifstream file;
  if (a.input != "-") {
    file.open(a.input);
    if (!file) {
      std::cerr << "eurosim teleop: --input: cannot open " << printable(a.input, 256) << "\n";
      return kExitBadInput;
    }
  }
  std::istream& in = a.input == "-" ? std::cin : file;
  const std::string source = a.input == "-" ? "stdin" : printable(a.input, 256);
  net::CommandClientOptions o;
  o.endpoint = a.endpoint;
  o.timeout_ms = a.timeout_ms;
  if (!a.client_key.empty() || !a.server_public_key.empty()) {
    std::string error;
    o.curve = net::load_client_curve(a.client_key, a.server_public_key, error);
    if (!o.curve) {
      std::cerr << "eurosim teleop: " << error << "\n";
      return kExitBadInput;
    }
  }
  const RobotSpec& robot = map->robots.front();
  telemetry::TeleopLimits limits;
  limits.max_speed_mm_s = robot.max_speed_mm_s;
  limits.max_turn_rad_s = robot.max_turn_rad_s;
  limits.field = map->field;
  telemetry::TeleopController controller(limits);
  Link link(o, map->field);
  install_stop_signals();

  // Step 1. Reach the robot: get_state until it answers or the connect timeout passes (exit 3).
  const auto start = Clock::now();
  while (link.send(telemetry::GetState{}) == Link::Result::NoReply) {
    if (stop_requested() || std::chrono::duration<double>(Clock::now() - start).count() >= a.connect_timeout_s) {
      std::cerr << "eurosim teleop: never reached the robot at " << printable(a.endpoint, 256) << " within "
                << a.connect_timeout_s << " s (" << link.error() << ")\n";
      return kExitNeverConnected;
    }
  }
  if (!link.answered()) {  // it answered, but refused get_state
    std::cerr << "eurosim teleop: " << link.error() << "\n";
    return kExitFailure;
  }
  std::cerr << "teleop: connected to " << printable(a.endpoint, 256) << "\n";

  // One tick: the robot's state, then what the controller sends for `input`. Exit code, or -1 to go on.
  const auto tick = [&](const telemetry::TeleopInput& input) -> int {
    const Link::Result polled = link.send(telemetry::GetState{});
    if (polled == Link::Result::Refused) {
      std::cerr << "eurosim teleop: " << link.error() << "\n";
      return kExitFailure;
    }
    if (polled == Link::Result::NoReply) {
      // The client reopens its socket after every timeout, so a robot restarted meanwhile answers again.
      if (link.silent_s() >= a.lost_after_s) {
        std::cerr << "eurosim teleop: lost the robot at " << printable(a.endpoint, 256) << ": no answer for "
                  << a.lost_after_s << " s (" << link.error() << ")\n";
        return kExitConnectionLost;
      }
      return -1;
    }
    for (const telemetry::Command& c : controller.step(input, link.state())) {
      const Link::Result r = link.send(c);
      if (r == Link::Result::Refused) {
        std::cerr << "eurosim teleop: the robot refused: " << link.error()
                  << " (an autonomous robot playing a match refuses hand driving)\n";
        return kExitFailure;
      }
    }
    return -1;
  };
  const auto hold = [&](const telemetry::TeleopInput& input, double seconds) -> int {
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    do {
      const auto next = Clock::now() + std::chrono::duration<double>(a.tick_s);
      if (stop_requested()) return kExitOk;
      if (const int code = tick(input); code >= 0) return code;
      std::this_thread::sleep_until(std::min(next, until));
    } while (Clock::now() < until);
    return -1;
  };

  // Step 2. The script, line by line; the dead-man is released after every drive line.
  std::string text;
  int line_no = 0;
  int code = -1;
  while (code < 0 && !stop_requested() && std::getline(in, text)) {
    ++line_no;
    std::string error;
    const std::optional<telemetry::TeleopLine> line = telemetry::parse_teleop_line(text, error);
    if (!line) {
      std::cerr << source << ":" << line_no << ": " << error << "\n";
      code = kExitBadInput;
      break;
    }
    using K = telemetry::TeleopLine::Kind;
    switch (line->kind) {
      case K::Nothing: break;
      case K::Drive: {
        if (controller.estopped()) std::cerr << source << ":" << line_no << ": emergency stop latched: not driving ('reset' first)\n";
        telemetry::TeleopInput input;
        input.forward = line->forward;
        input.turn = line->turn;
        input.deadman = true;
        code = hold(input, line->seconds);
        if (code < 0) code = tick({});  // released: stop
        break;
      }
      case K::Wait: code = hold({}, line->seconds); break;
      case K::Stop: code = tick({}); break;
      case K::EStop: {
        telemetry::TeleopInput input;
        input.estop = true;
        code = tick(input);
        break;
      }
      case K::Reset: controller.reset_estop(); break;
      case K::Actuator:
        if (link.send(telemetry::SetActuator{line->name, line->angle_rad}) != Link::Result::Ok) {
          std::cerr << "eurosim teleop: " << link.error() << "\n";
          code = kExitFailure;
        }
        break;
      case K::State:
        code = tick({});
        if (code < 0) print_state(link.state());
        break;
    }
  }
  // Whatever ended the script, a robot we were driving is stopped.
  if (controller.commanding()) link.send(telemetry::Stop{});
  return code < 0 ? kExitOk : code;
}

}  // namespace

void add_teleop_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<TeleopArgs>();
  a->map = default_map_path();
  CLI::App* cmd = app.add_subcommand(
      "teleop",
      "Drive the robot by hand over the MotorController API from commands on stdin: drive FORWARD TURN SECONDS "
      "(the dead-man held that long), wait S, stop, estop, reset, actuator NAME ANGLE_RAD, state");
  cmd->add_option("--endpoint", a->endpoint, "The robot's MotorController endpoint")->capture_default_str();
  cmd->add_option("--map", a->map, "Field map whose robot gives the speed limits and the field")->capture_default_str();
  add_team_option(cmd, a->team);
  cmd->add_option("--input", a->input, "Read the commands from this file (-: stdin)")->capture_default_str();
  cmd->add_option("--timeout-ms", a->timeout_ms, "Reply timeout per request [ms]")
      ->check(CLI::Range(10, 60000))->capture_default_str();
  cmd->add_option("--connect-timeout", a->connect_timeout_s, "Give up (exit 3) when the robot never answered within this [s]")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  cmd->add_option("--lost-after", a->lost_after_s, "Give up (exit 4) when the robot stopped answering for this long [s]")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  cmd->add_option("--client-key", a->client_key, "With CURVE: our secret key file (eurosim keys generate)");
  cmd->add_option("--server-public-key", a->server_public_key, "With CURVE: the robot's public key file");
  cmd->callback([&action, a] { action = [a] { return run_teleop(*a); }; });
}

}  // namespace eurosim::app
