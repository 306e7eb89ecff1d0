// `eurosim gui`: the workbench window, and its headless screenshot mode for tests and CI.
#include <algorithm>
#include <iostream>
#include <regex>

#include "app/Cli.h"
#include "app/DataPaths.h"
#include "app/ExitCodes.h"
#include "core/common/AtomicFile.h"
#include "workbench/LiveView.h"
#include "workbench/ScriptCommands.h"
#include "workbench/Settings.h"
#include "core/common/JsonReader.h"
#include "core/common/Text.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/Recording.h"
#include "core/telemetry/Signals.h"
#include "core/world/MapFile.h"

#include <map>
#include <nlohmann/json.hpp>

#include <filesystem>

#ifdef EUROSIM_HAS_GUI
#include "net/CommandLinkThread.h"
#include "net/CurveKeys.h"
#include "net/LiveSource.h"
#include "net/TelemetrySubscriber.h"
#include "render/Gui.h"
#endif

namespace eurosim::app {
namespace {

struct GuiArgs {
  std::string map_path;
  std::string policy_path;
  std::string script_path;
  std::string screenshot;
  int frames = 3;
  int frame_stats = 0;
  std::string size = "1280x800";
  std::string inline_script;  ///< commands run before any --script (eurosim replay)
  std::string team;
  bool script_help = false;  ///< print the script commands and exit (no display needed)
  std::string client_key;          ///< teleop with CURVE: our secret key file
  std::string server_public_key;   ///< teleop with CURVE: the robot's public key file
};

[[maybe_unused]] bool parse_size(const std::string& text, int& w, int& h) {
  static const std::regex kSize(R"(^(\d{3,4})x(\d{3,4})$)");
  std::smatch m;
  if (!std::regex_match(text, m, kSize)) return false;
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  return w >= 320 && w <= 8192 && h >= 240 && h <= 8192;
}

int run(const GuiArgs& args) {
  if (args.script_help) {
    std::cout << workbench::script_help();
    return kExitOk;
  }
#ifdef EUROSIM_HAS_GUI
  render::GuiOptions options;
  if (!parse_size(args.size, options.width_px, options.height_px)) {
    std::cerr << "eurosim gui: --size: expected WIDTHxHEIGHT with 320 <= WIDTH <= 8192 and 240 <= HEIGHT <= 8192, got \""
              << args.size << "\"\n";
    return kExitBadInput;
  }
  std::optional<Map> map = load_map_reporting(args.map_path);
  if (!map) return kExitBadInput;
  options.map = std::move(*map);
  options.map_path = args.map_path;
  options.screenshot_path = args.screenshot;
  options.frames = args.frames;
  options.measure_frames = args.frame_stats;
  options.policy_path = args.policy_path == "none" ? std::string() : args.policy_path;
  options.team = args.team;
  options.script = args.inline_script;
  options.theme_path = data_dirs().file("assets/theme/board.json");
  options.template_map_path = default_map_path();  // as the CLI: $EUROSIM_MAP, else the shipped field
  options.maps_dir = data_dirs().maps();
  options.default_policy_path = default_policy_path();
  options.live_connector = net::connect_live;
  options.live_clock = net::wall_clock_s;
  // Teleop's link: the CURVE keys are read now, so a bad key file is an error before the window opens.
  net::CommandClientOptions teleop;
  teleop.timeout_ms = 500;  // as eurosim teleop's --timeout-ms
  if (args.client_key.empty() != args.server_public_key.empty()) {
    std::cerr << "eurosim gui: --client-key and --server-public-key go together (teleop with CURVE needs both)\n";
    return kExitBadInput;
  }
  if (!args.client_key.empty()) {
    std::string error;
    teleop.curve = net::load_client_curve(args.client_key, args.server_public_key, error);
    if (!teleop.curve) {
      std::cerr << "eurosim gui: " << error << "\n";
      return kExitBadInput;
    }
  }
  options.teleop_connector = [teleop](const std::string& endpoint, std::string& error) {
    net::CommandClientOptions o = teleop;
    o.endpoint = endpoint;
    return net::connect_command_link(o, error);
  };
  if (!args.script_path.empty()) {
    std::string error;
    std::string text;
    if (!read_whole_file(args.script_path, text, error, kMaxScriptFileBytes)) {
      std::cerr << "eurosim gui: --script: cannot read " << args.script_path << ": " << error << "\n";
      return kExitBadInput;
    }
    options.script += text;  // after the inline commands, if any (none with --script in practice)
    options.script_source = args.script_path;
  }
  if (const std::string dir = workbench::config_dir(); !dir.empty()) {
    options.settings_path = dir + "/workbench.json";
    options.imgui_ini_path = dir + "/imgui.ini";
    std::error_code ignored;  // ImGui writes its ini itself: the directory must exist
    std::filesystem::create_directories(dir, ignored);
  }
  if (!render::display_available()) {
    std::cerr << "eurosim gui: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); run under xvfb-run for "
                 "headless screenshots\n";
    return kExitFailure;
  }
  std::string error;
  const int code = render::run_gui(options, error);
  if (code == kExitOk && args.frame_stats > 0) return code;
  if (code != kExitOk) std::cerr << "eurosim gui: " << error << "\n";
  else if (!args.screenshot.empty()) std::cout << "wrote " << args.screenshot << "\n";
  return code;
#else
  (void)args;
  std::cerr << "eurosim gui: this build has no GUI (configured with -DEUROSIM_GUI=OFF)\n";
  return kExitFailure;
#endif
}

/// `eurosim replay FILE --summary`: checks a recording (or match record) and summarises it headless.
/// `replay FILE --csv SIGNALS` (and `--signals`): signals over time, headless (core/telemetry/Signals.h).
/// The ghost drift (`ghost[ROBOT].drift_mm`) is worked out on `map_path`'s field, as the workbench's replay does.
int replay_signals(const std::string& path, const std::string& signals, bool list, const std::string& map_path) {
  const telemetry::RecordingContents rec = telemetry::read_recording(path);
  if (!rec.ok) {
    std::cerr << rec.error << "\n";
    return kExitBadInput;
  }
  const std::vector<std::string> available = workbench::with_ghost_signals(telemetry::available_signals(rec.frames));
  if (list) {
    for (const std::string& name : available) std::cout << name << "\n";
    return kExitOk;
  }
  std::string error;
  const std::optional<std::vector<telemetry::SignalRef>> refs = workbench::parse_signals(signals, error);
  if (!refs) {
    std::cerr << "eurosim replay: --csv: " << error << "\n";
    return kExitBadInput;
  }
  std::vector<telemetry::SignalSeries> series;
  if (std::any_of(refs->begin(), refs->end(), [](const auto& r) { return r.topic == workbench::kGhostTopic; })) {
    const std::optional<Map> map = load_map_reporting(map_path);
    if (!map) return kExitBadInput;
    series = workbench::extract_signals_with_ghosts(*map, rec.frames, *refs);
  } else {
    series = telemetry::extract_signals(rec.frames, *refs);
  }
  for (const telemetry::SignalSeries& s : series) {
    if (!s.t_s.empty()) continue;
    std::cerr << "eurosim replay: --csv: " << printable(path) << " has no value of " << s.ref.name() << "; its signals of topic "
              << s.ref.topic << ":";
    int shown = 0;
    for (const std::string& name : available) {
      if (name.compare(0, s.ref.topic.size(), s.ref.topic) == 0 && ++shown <= 40) std::cerr << " " << name;
    }
    std::cerr << (shown == 0 ? " none (eurosim replay FILE --signals lists them all)" : "") << "\n";
    return kExitBadInput;
  }
  std::cout << telemetry::signals_csv(series);
  return kExitOk;
}

int replay_summary(const std::string& path, const std::string& map_path, bool json) {
  const telemetry::RecordingContents rec = telemetry::read_recording(path);
  if (!rec.ok) {
    std::cerr << rec.error << "\n";
    return kExitBadInput;
  }
  std::optional<Map> map = load_map_reporting(map_path);
  if (!map) return kExitBadInput;
  telemetry::LiveState state;
  std::map<std::string, std::uint64_t> per_topic;
  double first_s = rec.frames.empty() ? 0.0 : rec.frames.front().rx_s;
  double last_s = first_s;
  for (const telemetry::RecordedFrame& f : rec.frames) {
    // A recorded topic may be any bytes (topic_b64): counted under its printable form.
    ++per_topic[printable(f.frame.topic, 64)];
    state.apply(f.rx_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, map->field));
    // Receive times are in range (Recording.h) but need not be in order (a clock stepped back).
    first_s = std::min(first_s, f.rx_s);
    last_s = std::max(last_s, f.rx_s);
  }
  const double duration = last_s - first_s;
  const telemetry::LinkCounters& c = state.counters();
  nlohmann::ordered_json j{{"file", printable(path)}, {"format", rec.format}, {"source", rec.source}, {"frames", rec.frames.size()},
                           {"duration_s", duration}, {"valid", c.valid}, {"invalid", c.invalid},
                           {"truncated", rec.truncated}, {"topics", per_topic}, {"robots", nlohmann::ordered_json::array()}};
  for (int p = 1; p < telemetry::kProblemCount; ++p) {
    if (c.invalid_by_problem[static_cast<std::size_t>(p)] > 0) {
      j["invalid_by_problem"][telemetry::to_string(static_cast<telemetry::Problem>(p))] = c.invalid_by_problem[static_cast<std::size_t>(p)];
    }
  }
  for (const telemetry::RobotView& r : state.robots()) j["robots"].push_back(r.name);
  if (json) {
    std::cout << dump_json(j, 2) << "\n";
  } else {
    std::cout << path << ": " << rec.format << " from " << (rec.source.empty() ? "?" : rec.source) << ", "
              << rec.frames.size() << " frames over " << format_number(duration) << " s\n";
    for (const auto& [topic, n] : per_topic) std::cout << "  " << topic << ": " << n << "\n";
    std::cout << "  valid " << c.valid << ", invalid " << c.invalid << "\n";
    for (int p = 1; p < telemetry::kProblemCount; ++p) {
      const std::uint64_t n = c.invalid_by_problem[static_cast<std::size_t>(p)];
      if (n > 0) std::cout << "    " << telemetry::to_string(static_cast<telemetry::Problem>(p)) << ": " << n << "\n";
    }
    std::cout << "  robots:";
    for (const telemetry::RobotView& r : state.robots()) std::cout << " " << r.name;
    std::cout << "\n";
    if (!rec.truncated.empty()) std::cout << "  " << rec.truncated << " (ignored)\n";
  }
  if (c.invalid == 0) return kExitOk;
  std::cerr << printable(path) << ": " << c.invalid << " of " << rec.frames.size()
            << " messages are invalid; the last: " << state.last_error() << "\n";
  return kExitBadInput;
}

}  // namespace

bool gui_possible() {
#ifdef EUROSIM_HAS_GUI
  return render::display_available();
#else
  return false;
#endif
}

int open_default_gui() {
  GuiArgs args;
  args.map_path = default_map_path();
  args.policy_path = default_policy_path();
  return run(args);
}

void add_replay_command(CLI::App& app, Action& action) {
  struct ReplayArgs {
    std::string file;
    std::string map = default_map_path();
    bool summary = false;
    bool json = false;
    std::string screenshot;
    std::string size = "1280x800";
    std::string csv;
    bool signals = false;
  };
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Replay a live recording or a match record (eurosim sim --record) in the workbench, or check it headless");
  cmd->add_option("file", a->file, "Recording (eurosim live --record) or match record")->required();
  cmd->add_option("--map", a->map, "The field the recording was made on")->capture_default_str();
  cmd->add_flag("--summary", a->summary, "Check and summarise the file headless (exit 2 when it holds invalid messages)");
  cmd->add_flag("--json", a->json, "With --summary: the summary as JSON");
  cmd->add_option("--screenshot", a->screenshot, "Render the replay's first frame headless into this PNG and exit");
  cmd->add_option("--size", a->size, "Window size as WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--csv", a->csv,
                  "Print these signals over time as CSV, headless: TOPIC.FIELD or TOPIC[ROBOT].FIELD, comma-separated "
                  "(e.g. pose[main].x_mm,match.score,pose.latency_ms; ghost[main].drift_mm and .drift_deg: the ghost drift "
                  "on --map's field)");
  cmd->add_flag("--signals", a->signals, "List every signal the file offers (for --csv), headless");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->signals || !a->csv.empty()) return replay_signals(a->file, a->csv, a->signals, a->map);
      if (a->summary) return replay_summary(a->file, a->map, a->json);
      GuiArgs g;
      g.map_path = a->map;
      g.policy_path = "none";
      g.screenshot = a->screenshot;
      g.size = a->size;
      g.inline_script = "replay " + a->file + "\npanel live\n";
      return run(g);
    };
  });
}

void add_gui_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<GuiArgs>();
  args->map_path = default_map_path();
  args->policy_path = default_policy_path();
  CLI::App* gui = app.add_subcommand("gui", "Open the workbench window (or render a screenshot headless)");
  gui->add_option("--map", args->map_path, "Map file to open")->capture_default_str();
  gui->add_option("--policy", args->policy_path, "Policy our robot plans with (none: A* goal by goal)")->capture_default_str();
  add_team_option(gui, args->team);
  gui->add_option("--script", args->script_path,
                  "Commands run before the first frame (play 12, step, next-decision, select-candidate 2, layer navmesh on, "
                  "panel plan, edit move ID X Y, undo, save ...; see --script-help)");
  gui->add_option("--client-key", args->client_key,
                  "Teleop with CURVE: our secret key file (eurosim keys generate; as eurosim teleop's)");
  gui->add_option("--server-public-key", args->server_public_key, "Teleop with CURVE: the robot's public key file");
  gui->add_flag("--script-help", args->script_help, "Print every script command with its arguments and help, and exit");
  gui->add_option("--screenshot", args->screenshot, "Render without user input, write this PNG and exit");
  gui->add_option("--frames", args->frames, "Frames to render before the screenshot")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  gui->add_option("--size", args->size, "Window size as WIDTHxHEIGHT")->capture_default_str();
  gui->add_option("--frame-stats", args->frame_stats,
                  "Render N frames headless with every layer of the match, then N empty ones, and print p50/p99 frame times")
      ->check(CLI::Range(1, 100000));
  gui->callback([&action, args] { action = [args] { return run(*args); }; });
}

}  // namespace eurosim::app
