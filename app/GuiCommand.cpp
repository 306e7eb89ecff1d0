// `eurosim gui`: the workbench window, and its headless screenshot mode for tests and CI.
#include <iostream>
#include <regex>

#include "Cli.h"
#include "ExitCodes.h"
#include "world/MapFile.h"

#ifdef EUROSIM_HAS_GUI
#include "Gui.h"
#endif

namespace eurosim::app {
namespace {

struct GuiArgs {
  std::string map_path;
  std::string screenshot;
  int frames = 3;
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
  if (!render::display_available()) {
    std::cerr << "eurosim gui: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); run under xvfb-run for "
                 "headless screenshots\n";
    return kExitFailure;
  }
  std::string error;
  const int code = render::run_gui(options, error);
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
  return run(args);
}

void add_gui_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<GuiArgs>();
  args->map_path = default_map_path();
  CLI::App* gui = app.add_subcommand("gui", "Open the workbench window (or render a screenshot headless)");
  gui->add_option("--map", args->map_path, "Map file to open")->capture_default_str();
  gui->add_option("--screenshot", args->screenshot, "Render without user input, write this PNG and exit");
  gui->add_option("--frames", args->frames, "Frames to render before the screenshot")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  gui->add_option("--size", args->size, "Window size as WIDTHxHEIGHT")->capture_default_str();
  gui->callback([&action, args] { action = [args] { return run(*args); }; });
}

}  // namespace eurosim::app
