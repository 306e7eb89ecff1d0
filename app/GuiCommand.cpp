// `eurosim gui`: the workbench window, and its headless screenshot mode for tests and CI.
#include <iostream>
#include <regex>

#include "Cli.h"
#include "ExitCodes.h"
#include "common/AtomicFile.h"
#include "workbench/Settings.h"
#include "world/MapFile.h"

#include <filesystem>

#ifdef EUROSIM_HAS_GUI
#include "Gui.h"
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
  if (!args.script_path.empty()) {
    std::string error;
    if (!read_whole_file(args.script_path, options.script, error)) {
      std::cerr << "eurosim gui: --script: cannot read " << args.script_path << ": " << error << "\n";
      return kExitBadInput;
    }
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

void add_gui_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<GuiArgs>();
  args->map_path = default_map_path();
  args->policy_path = default_policy_path();
  CLI::App* gui = app.add_subcommand("gui", "Open the workbench window (or render a screenshot headless)");
  gui->add_option("--map", args->map_path, "Map file to open")->capture_default_str();
  gui->add_option("--policy", args->policy_path, "Policy our robot plans with (none: A* goal by goal)")->capture_default_str();
  gui->add_option("--script", args->script_path,
                  "Commands run before the first frame (play 12, step, next-decision, select-candidate 2, layer navmesh on, "
                  "panel plan, edit move ID X Y, undo, save ...; see docs/workbench.md)");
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
