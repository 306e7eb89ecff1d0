// `eurosim doctor` (and `eurosim --paths`): where the program looks for its data, the plot font and its
// settings, and what it found there — the first thing to run when a default file is "missing".
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <system_error>

#include "app/Cli.h"
#include "app/DataPaths.h"
#include "app/ExitCodes.h"
#include "core/Version.h"
#include "plot/Font.h"
#include "workbench/Settings.h"
#include "core/learn/Evaluation.h"
#include "core/learn/Training.h"
#include "core/world/MapFile.h"

#ifdef EUROSIM_HAS_GUI
#include "render/Theme.h"
#endif

namespace eurosim::app {
namespace {
namespace fs = std::filesystem;

struct Check {
  std::string what;
  std::string path;
  std::string status;  ///< "ok ..." or the problem
  bool ok = false;
};

Check file_check(const std::string& what, const std::string& path) {
  std::error_code ec;
  const bool there = fs::is_regular_file(path, ec);
  return {what, path, there ? "ok" : "missing", there};
}

Check map_check(const std::string& path, const char* env) {
  Check c = file_check("default map", path);
  if (c.ok) {
    const MapLoadResult r = load_map_file(path);
    c.ok = r.ok();
    c.status = c.ok ? "ok" : "invalid: " + std::to_string(r.problems.size()) + " problem(s); see eurosim map check " + path;
  }
  if (std::getenv(env) != nullptr) c.status += " (from $" + std::string(env) + ")";
  return c;
}

Check policy_check(const std::string& path) {
  Check c = file_check("default policy", path);
  if (c.ok) {
    const Loaded<learn::Policy> p = learn::load_policy(path);
    c.ok = p.ok();
    c.status = c.ok ? "ok" : "invalid: " + p.error;
  }
  if (std::getenv("EUROSIM_POLICY") != nullptr) c.status += " (from $EUROSIM_POLICY)";
  return c;
}

Check maps_folder_check(const std::string& dir) {
  std::error_code ec;
  std::size_t n = 0;
  if (fs::is_directory(dir, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) n += e.path().extension() == ".json" ? 1 : 0;
  }
  const bool ok = n > 0;
  return {"experiment maps", dir, ok ? "ok (" + std::to_string(n) + " maps)" : "missing", ok};
}

Check theme_check(const std::string& path) {
  Check c = file_check("board theme", path);
#ifdef EUROSIM_HAS_GUI
  if (c.ok) {
    const Loaded<render::Theme> t = render::load_theme_file(path);
    c.ok = t.ok();
    c.status = c.ok ? "ok (" + t.value->name + ")" : "invalid: " + t.error;
  }
#else
  if (c.ok) c.status = "ok (not used: this build has no GUI)";
  c.ok = true;  // a GUI-less build never reads it
#endif
  return c;
}

Check font_check() {
  const plot::FontLookup f = plot::Font::lookup();
  if (f.path.empty()) return {"plot font", "", f.error, false};
  std::string error;
  const bool loads = plot::Font::cached(f.path, error) != nullptr;
  return {"plot font", f.path, loads ? "ok (" + f.how + ")" : error, loads};
}

void print_check(const Check& c) {
  std::cout << "  " << std::left << std::setw(17) << c.what << (c.path.empty() ? "-" : c.path) << "\n"
            << "  " << std::setw(17) << "" << (c.ok ? "" : "PROBLEM: ") << c.status << "\n";
}

}  // namespace

int run_doctor() {
  const DataDirs& d = data_dirs();
  std::cout << "eurosim " << version_string() << " at " << (d.executable.empty() ? "(unknown path)" : d.executable)
            << "\n\ndata folder (maps/, policies/, assets/), looked for in this order:\n";
  for (std::size_t i = 0; i < d.tried.size(); ++i) {
    const DataCandidate& c = d.tried[i];
    std::cout << "  " << i + 1 << ". " << std::left << std::setw(20) << c.source << (c.path.empty() ? "-" : c.path)
              << "\n     " << std::setw(20) << "" << (c.problem.empty() ? (c.path == d.root ? "found: in use" : "found")
                                                                           : c.problem)
              << "\n";
  }
  if (d.root.empty()) {
    std::cout << "  no data folder found: install EuroSim (cmake --install, or the .deb) or set EUROSIM_DATA_DIR to "
                 "a folder with maps/, policies/ and assets/\n";
  }
  std::cout << "\nfiles:\n";
  const std::vector<Check> checks = {
      map_check(default_map_path(), "EUROSIM_MAP"),
      maps_folder_check(d.file("maps/thesis")),
      policy_check(default_policy_path()),
      theme_check(d.file("assets/theme/board.json")),
      file_check("icon", d.file("assets/icon/eurosim.svg")),
      font_check(),
  };
  bool all_ok = !d.root.empty();
  for (const Check& c : checks) {
    print_check(c);
    all_ok = all_ok && c.ok;
  }
  const std::string settings = workbench::config_dir();
  std::cout << "\nsettings folder ($EUROSIM_CONFIG_DIR, else ~/.config/eurosim): "
            << (settings.empty() ? "none (no HOME)" : settings) << "\n"
            << (all_ok ? "everything found\n" : "some files are missing or invalid (see PROBLEM above)\n");
  return all_ok ? kExitOk : kExitFailure;
}

void add_doctor_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "doctor", "Where the program looks for its data (maps, policies, theme), the plot font and settings, and what it found");
  cmd->callback([&action] { action = [] { return run_doctor(); }; });
}

}  // namespace eurosim::app
