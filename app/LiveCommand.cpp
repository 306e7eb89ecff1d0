// `eurosim live`: the headless live viewer. Subscribes to a robot's telemetry, keeps a LiveState, prints a
// status line per second and a summary, and optionally records every received frame.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "app/ExitCodes.h"
#include "app/StopSignal.h"
#include "core/common/JsonReader.h"
#include "net/TelemetrySubscriber.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/Recording.h"

namespace eurosim::app {
namespace {

struct LiveArgs {
  std::string endpoint = "tcp://127.0.0.1:5556";
  std::string map;
  std::string team;
  double duration_s = 0.0;
  std::string record;
  bool json = false;
};

using OJson = nlohmann::ordered_json;

OJson status_json(const telemetry::LiveState& s, double now_s) {
  const telemetry::LinkCounters& c = s.counters();
  OJson j{{"status", to_string(s.status(now_s))}, {"rate_hz", s.message_rate_hz(now_s)},
          {"age_s", nullptr}, {"latency_s", nullptr}, {"valid", c.valid}, {"invalid", c.invalid},
          {"dropped", c.dropped}, {"bad_framing", c.bad_framing}, {"protocol", telemetry::kProtocolVersion},
          {"version_mismatches", c.version_mismatches}};
  if (auto age = s.age_s(now_s)) j["age_s"] = *age;
  if (auto lat = s.latency_median_s()) j["latency_s"] = *lat;
  if (!s.last_error().empty()) j["last_error"] = s.last_error();
  return j;
}

void print_status(const telemetry::LiveState& s, double now_s, bool json) {
  const OJson j = status_json(s, now_s);
  if (json) {
    std::cout << dump_json(j) << std::endl;
    return;
  }
  char age[32] = "-";
  char lat[32] = "-";
  if (auto a = s.age_s(now_s)) std::snprintf(age, sizeof age, "%.2f s", *a);
  if (auto l = s.latency_median_s()) std::snprintf(lat, sizeof lat, "%.1f ms", *l * 1000.0);
  const telemetry::LinkCounters& c = s.counters();
  std::printf("%-12s %6.1f msg/s  age %-9s latency %-9s valid %llu invalid %llu dropped %llu bad framing %llu  "
              "protocol v%d\n",
              to_string(s.status(now_s)), s.message_rate_hz(now_s), age, lat, static_cast<unsigned long long>(c.valid),
              static_cast<unsigned long long>(c.invalid), static_cast<unsigned long long>(c.dropped),
              static_cast<unsigned long long>(c.bad_framing), telemetry::kProtocolVersion);
  std::fflush(stdout);
}

/// What a live session saw, for the summary and the exit code.
struct Session {
  bool ever_connected = false;
  int losses = 0;  ///< Connected/Stale → Disconnected transitions
  telemetry::LinkStatus last = telemetry::LinkStatus::Disconnected;
};

void track(Session& session, telemetry::LinkStatus now) {
  if (now != telemetry::LinkStatus::Disconnected) session.ever_connected = true;
  if (now == telemetry::LinkStatus::Disconnected && session.last != telemetry::LinkStatus::Disconnected) ++session.losses;
  session.last = now;
}

int run_live(const LiveArgs& a) {
  std::optional<Map> map = load_map_for_team(a.map, a.team);
  if (!map) return kExitBadInput;
  std::string error;
  std::unique_ptr<telemetry::RecordingWriter> recorder;
  if (!a.record.empty()) {
    recorder = std::make_unique<telemetry::RecordingWriter>(a.record, a.endpoint, std::to_string(net::wall_clock_s()));
    if (!recorder->ok()) {
      std::cerr << recorder->error() << "\n";
      return kExitFailure;
    }
  }
  net::SubscriberOptions options;
  options.endpoint = a.endpoint;
  std::unique_ptr<net::TelemetrySubscriber> sub = net::TelemetrySubscriber::start(options, error);
  if (!sub) {
    std::cerr << error << "\n";
    return kExitBadInput;
  }
  install_stop_signals();
  telemetry::LiveState state;
  Session session;
  const std::string our_team = to_string(map->robots.empty() ? Team::Yellow : map->robots[0].team);
  bool warned_team = false;
  std::vector<net::ReceivedFrame> frames;
  std::uint64_t dropped_seen = 0;
  std::uint64_t bad_framing_seen = 0;
  const double t0 = net::wall_clock_s();
  double next_line = t0 + 1.0;
  // 1. Every 20 ms: drain, decode, apply, record. 2. Every second: a status line.
  while (!stop_requested() && (a.duration_s <= 0.0 || net::wall_clock_s() - t0 < a.duration_s)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    frames.clear();
    sub->drain(frames);
    for (const net::ReceivedFrame& f : frames) {
      state.apply(f.received_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, map->field));
      if (recorder && !recorder->append(f.received_s, f.frame)) {
        std::cerr << recorder->error() << "\n";
        recorder.reset();
      }
    }
    const net::SubscriberCounters counters = sub->counters();
    state.add_dropped(counters.dropped - dropped_seen);
    state.add_bad_framing(counters.bad_framing - bad_framing_seen);
    dropped_seen = counters.dropped;
    bad_framing_seen = counters.bad_framing;
    const double now = net::wall_clock_s();
    track(session, state.status(now));
    // The robot says its colour in its match messages: a robot set up for the other colour is told at once.
    if (state.match() && !state.match()->team.empty() && state.match()->team != our_team && !warned_team) {
      std::cerr << "warning: the robot plays " << state.match()->team << ", this session expects " << our_team
                << " (--team)\n";
      warned_team = true;
    }
    if (now >= next_line) {
      print_status(state, now, a.json);
      next_line += 1.0;
    }
  }
  sub->stop();
  const double now = net::wall_clock_s();
  OJson summary = status_json(state, now);
  summary["ever_connected"] = session.ever_connected;
  summary["team"] = our_team;
  if (state.match() && !state.match()->team.empty()) summary["robot_team"] = state.match()->team;
  summary["losses"] = session.losses;
  summary["robots"] = OJson::array();
  for (const telemetry::RobotView& r : state.robots()) summary["robots"].push_back(r.name);
  if (recorder) summary["recorded"] = recorder->frames_written();
  std::cout << (a.json ? dump_json(summary) : "summary: " + dump_json(summary, 2)) << std::endl;
  if (!session.ever_connected) return kExitNeverConnected;
  return session.last == telemetry::LinkStatus::Disconnected ? kExitConnectionLost : kExitOk;
}

}  // namespace

void add_live_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<LiveArgs>();
  a->map = default_map_path();
  CLI::App* cmd = app.add_subcommand("live", "Headless live view of a robot's telemetry: a status line per second");
  cmd->add_option("--endpoint", a->endpoint, "Telemetry endpoint to connect to")->capture_default_str();
  cmd->add_option("--map", a->map, "Field map (positions outside it are rejected)")->capture_default_str();
  add_team_option(cmd, a->team);
  cmd->add_option("--duration", a->duration_s, "Stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 1e6))->capture_default_str();
  cmd->add_option("--record", a->record, "Record every received frame (JSON Lines, eurosim-recording)");
  cmd->add_flag("--json", a->json, "Status lines and summary as JSON");
  cmd->footer("Exit codes: 0 ok, 3 never connected (no valid message at all), 4 connection lost (no message for "
              "3 s at the end), 1 cannot record, 2 bad input.");
  cmd->callback([&action, a] { action = [a] { return run_live(*a); }; });
}

}  // namespace eurosim::app
