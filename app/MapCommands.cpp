// `eurosim map check|show`: validating and summarising map files.
#include <iostream>

#include "app/Cli.h"
#include "core/world/TeamFrame.h"
#include "core/goap/FieldPolicyRater.h"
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
