// `eurosim map check|format|show`: validating, rewriting and summarising map files.
#include <iostream>

#include "app/Cli.h"
#include "core/world/TeamFrame.h"
#include "app/ExitCodes.h"
#include "core/world/MapFile.h"
#include "core/world/MapSummary.h"

namespace eurosim::app {
namespace {

int check(const std::vector<std::string>& files, bool quiet) {
  int invalid = 0;
  for (const std::string& f : files) {
    MapLoadResult r = load_map_file(f);
    if (r.ok()) {
      if (!quiet) std::cout << f << ": ok (" << to_string(r.map->kind) << " map \"" << r.map->name << "\")\n";
      // A warning, not an error: such a map plays, but not the same for both colours.
      const std::vector<std::string> lonely = unmirrored_parts(*r.map);
      for (const std::string& part : lonely) {
        std::cerr << f << ": warning: " << part << " has no mirror image for the other team (x -> "
                  << r.map->field.width_mm << " - x, the colours swapped)\n";
      }
      continue;
    }
    ++invalid;
    for (const std::string& line : r.problems.format(f)) std::cerr << line << "\n";
    std::cerr << f << ": " << r.problems.size() << (r.problems.size() == 1 ? " problem\n" : " problems\n");
  }
  return invalid == 0 ? kExitOk : kExitBadInput;
}

int show(const std::string& file) {
  std::optional<Map> map = load_map_reporting(file);
  if (!map) return kExitBadInput;
  std::cout << format_summary(summarize_map(*map));
  return kExitOk;
}

/// Rewrites valid map files in the canonical form (atomically); invalid files are left untouched.
int format(const std::vector<std::string>& files) {
  int code = kExitOk;
  for (const std::string& f : files) {
    std::optional<Map> map = load_map_reporting(f);
    if (!map) {
      code = kExitBadInput;
      continue;
    }
    const WriteResult w = save_map_file(f, *map);
    if (!w.ok) {
      std::cerr << w.error << "\n";
      code = kExitFailure;
    }
  }
  return code;
}

}  // namespace

void add_map_commands(CLI::App& app, Action& action) {
  CLI::App* map = app.add_subcommand("map", "Check, summarise and generate map files");
  map->require_subcommand(1);

  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* check_cmd = map->add_subcommand(
      "check", "Validate map files; lists every problem with its JSON path (exit 0 valid, 2 invalid)");
  check_cmd->add_option("files", *files, "Map files to check")->required();
  check_cmd->add_flag("-q,--quiet", *quiet, "Print nothing for valid files");
  check_cmd->callback([&action, files, quiet] { action = [files, quiet] { return check(*files, *quiet); }; });

  auto format_files = std::make_shared<std::vector<std::string>>();
  CLI::App* format_cmd = map->add_subcommand("format", "Rewrite valid map files in the canonical layout (atomic)");
  format_cmd->add_option("files", *format_files, "Map files to rewrite")->required();
  format_cmd->callback([&action, format_files] { action = [format_files] { return format(*format_files); }; });

  auto file = std::make_shared<std::string>();
  CLI::App* show_cmd = map->add_subcommand(
      "show", "Summarise a map: elements per type and team, zones, obstacles, robots, maximum score");
  show_cmd->add_option("file", *file, "Map file")->required();
  show_cmd->callback([&action, file] { action = [file] { return show(*file); }; });
}

}  // namespace eurosim::app
