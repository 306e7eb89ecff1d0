// The script command table: docs/workbench.md lists exactly its commands, every entry's handler is reached
// by its name, the dispatcher checks argument counts before a handler runs, and `eurosim gui --script-help`
// prints it without a display.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "tests/cli/CliRun.h"
#include "tests/core/TestUtil.h"
#include "workbench/ScriptCommands.h"
#include "workbench/WorkbenchModel.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

/// "name synopsis" as a user writes it.
std::string usage(const ScriptCommand& c) {
  return c.synopsis.empty() ? std::string(c.name) : std::string(c.name) + " " + std::string(c.synopsis);
}

/// The commands docs/workbench.md lists under "## Scripts": every code span in the first column of its
/// tables ("\|" read as "|"), mapped to the "### " heading above it.
struct DocumentedCommand {
  std::string usage;
  std::string group;
};
std::map<std::string, DocumentedCommand> documented_commands(const std::string& markdown) {
  std::map<std::string, DocumentedCommand> found;
  std::istringstream in(markdown);
  bool in_scripts = false;
  std::string group;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_scripts = line == "## Scripts";
    if (!in_scripts) continue;
    if (line.rfind("### ", 0) == 0) group = line.substr(4);
    if (line.rfind("| `", 0) != 0) continue;
    // 1. The first cell: up to the first "|" that is not escaped.
    std::string cell;
    for (std::size_t i = 1; i < line.size() && line[i] != '|'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') ++i;
      cell += line[i];
    }
    // 2. Its code spans; the name is the first word, or two for a group of subcommands ("edit move").
    for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
      const std::size_t close = cell.find('`', open + 1);
      if (close == std::string::npos) break;
      const std::string span = cell.substr(open + 1, close - open - 1);
      std::istringstream words(span);
      std::string name;
      words >> name;
      std::string second;
      if (name == "edit" && words >> second) name += " " + second;
      found[name] = {span, group};
      open = close;
    }
  }
  return found;
}

std::string map_path() { return test::maps_dir() + "/eurobot2015.json"; }
std::string grid_path() { return test::maps_dir() + "/thesis/small_1.json"; }

WorkbenchModel field_model() { return WorkbenchModel(test::load_valid(map_path()), map_path()); }
WorkbenchModel grid_model() { return WorkbenchModel(test::load_valid(grid_path()), grid_path()); }

}  // namespace

TEST(ScriptCommands, TheDocsListExactlyTheTablesCommands) {
  const std::string docs = test::read_text(std::string(EUROSIM_SOURCE_DIR) + "/docs/workbench.md");
  const std::map<std::string, DocumentedCommand> documented = documented_commands(docs);
  std::set<std::string> in_table;
  std::string missing;
  std::string wrong;
  for (const ScriptCommand& c : script_commands()) {
    in_table.insert(std::string(c.name));
    const auto it = documented.find(std::string(c.name));
    if (it == documented.end()) {
      missing += " " + std::string(c.name);
    } else if (it->second.usage != usage(c) || it->second.group != c.group) {
      wrong += "\n  docs: `" + it->second.usage + "` under \"" + it->second.group + "\", table: `" + usage(c) + "` under \"" +
               std::string(c.group) + "\"";
    }
  }
  std::string extra;
  for (const auto& [name, d] : documented) {
    if (in_table.count(name) == 0) extra += " " + name;
  }
  EXPECT_EQ(missing, "") << "commands of the table that docs/workbench.md does not list:" << missing;
  EXPECT_EQ(extra, "") << "commands docs/workbench.md lists that the table does not have:" << extra;
  EXPECT_EQ(wrong, "") << "commands whose arguments or group differ:" << wrong;
  EXPECT_EQ(documented.size(), script_commands().size());
}

TEST(ScriptCommands, NamesAreUniqueAndArgumentCountsConsistent) {
  std::set<std::string_view> names;
  for (const ScriptCommand& c : script_commands()) {
    EXPECT_TRUE(names.insert(c.name).second) << "twice: " << c.name;
    EXPECT_NE(c.handler, nullptr) << c.name;
    EXPECT_FALSE(c.help.empty()) << c.name;
    EXPECT_LE(static_cast<std::size_t>(c.min_args), c.args.size()) << c.name << ": every required argument is named";
    if (c.max_args != ScriptCommand::kAnyCount) {
      EXPECT_GE(c.max_args, c.min_args) << c.name;
      EXPECT_EQ(static_cast<std::size_t>(c.max_args), c.args.size()) << c.name << ": every argument is named";
    }
  }
  EXPECT_EQ(script_commands().size(), 71u);
}

// Each command, given an argument it cannot take (or a model it cannot act on), reaches its handler and fails
// with that handler's message: none is silently ignored, and none is shadowed by another entry.
TEST(ScriptCommands, EveryCommandReachesItsHandler) {
  struct Case {
    const char* line;
    const char* error;  ///< a part of the error only this command's handler gives
    bool grid = false;  ///< on a grid map (no match) instead of the field
  };
  const std::map<std::string, Case> cases = {
      {"map", {"map /nonexistent/m.json", "/nonexistent/m.json"}},
      {"policy", {"policy /nonexistent/p.json", "/nonexistent/p.json"}},
      {"strategy", {"strategy fast", "strategy: expected"}},
      {"team", {"team blue", "team: expected yellow or green"}},
      {"seed", {"seed -3", "seed: expected a non-negative number"}},
      {"opponent", {"opponent ghost", "opponent: expected static"}},
      {"restart", {"restart", "\"restart\" needs a match", true}},
      {"play", {"play 1", "\"play\" needs a match", true}},
      {"seek", {"seek 1", "\"seek\" needs a match", true}},
      {"step", {"step", "\"step\" needs a match", true}},
      {"back", {"back", "\"back\" needs a match", true}},
      {"next-decision", {"next-decision", "\"next-decision\" needs a match", true}},
      {"end", {"end", "\"end\" needs a match", true}},
      {"playing", {"playing on", "\"playing\" needs a match", true}},
      {"speed", {"speed 2", "\"speed\" needs a match", true}},
      {"select-decision", {"select-decision 5", "select-decision: expected current or 0.."}},
      {"select-candidate", {"select-candidate 0", "select-candidate: the shown decision has no candidates"}},
      {"grid-step", {"grid-step 1", "grid-step needs a grid map and a policy"}},
      {"layer", {"layer lasers on", "layer: expected sensors"}},
      {"panel", {"panel nowhere", "panel: expected map"}},
      {"help", {"help maybe", "state: expected on or off"}},
      {"edit move", {"edit move stand.nowhere 1 1", "stand.nowhere"}},
      {"edit add", {"edit add rocket yellow 1 1", "edit add: unknown element type \"rocket\""}},
      {"edit delete", {"edit delete stand.nowhere", "stand.nowhere"}},
      {"edit mirror", {"edit mirror stand.nowhere", "stand.nowhere"}},
      {"edit obstacle-add", {"edit obstacle-add 1 1 wide 1", "width in mm: expected a number"}},
      {"edit obstacle-move", {"edit obstacle-move obstacle.nowhere 1 1", "obstacle.nowhere"}},
      {"edit obstacle-delete", {"edit obstacle-delete obstacle.nowhere", "obstacle.nowhere"}},
      {"edit zone-add", {"edit zone-add garden yellow 1 1 1 1", "edit zone-add: unknown zone role \"garden\""}},
      {"edit zone-move", {"edit zone-move zone.nowhere 1 1", "zone.nowhere"}},
      {"edit zone-delete", {"edit zone-delete zone.nowhere", "zone.nowhere"}},
      {"edit start", {"edit start robot.nowhere 1 1", "robot.nowhere"}},
      {"edit opponent", {"edit opponent 1 1 north", "theta in rad: expected a number"}},
      {"edit behaviour", {"edit behaviour dance", "edit behaviour: expected static or patrol"}},
      {"edit waypoint-add", {"edit waypoint-add 1 1 first", "index: expected a number"}},
      {"edit waypoint-move", {"edit waypoint-move 999 1 1", "999"}},
      {"edit waypoint-delete", {"edit waypoint-delete 999", "999"}},
      {"edit cell", {"edit cell 0 0 lava", "edit cell: expected free, blocked, box or stand", true}},
      {"edit start-cell", {"edit start-cell 0.5 0", "cell x: expected a whole number", true}},
      {"edit grid-opponent", {"edit grid-opponent 0 0.5", "cell y: expected a whole number", true}},
      {"select", {"select nothing.here", "select: nothing called \"nothing.here\""}},
      {"snap", {"snap fine", "snap step in mm: expected a number"}},
      {"undo", {"undo", "nothing to undo"}},
      {"redo", {"redo", "nothing to redo"}},
      {"save", {"save /nonexistent/dir/m.json", "/nonexistent/dir/m.json"}},
      {"train", {"train", "train: needs at least one grid map file"}},
      {"wait-training", {"wait-training", "wait-training: no training was started"}},
      {"cancel-training", {"", ""}},  // never fails: checked below by its effect
      {"save-policy", {"save-policy /tmp/p.json", "no training to save"}},
      {"evaluate", {"evaluate p.json", "evaluate: expected POLICY... on MAP..."}},
      {"connect", {"connect tcp://127.0.0.1:5556", "live mode is not available here"}},
      {"disconnect", {"", ""}},  // never fails: checked below by its effect
      {"record", {"record /tmp/r.jsonl", "record: not connected"}},
      {"live-wait", {"live-wait 10", "live-wait: not connected"}},
      {"live-signals", {"live-signals pose.x_mm", "live-signals: not connected"}},
      {"live-csv", {"live-csv out.csv", "live-csv: not connected"}},
      {"replay", {"replay /nonexistent/r.jsonl", "/nonexistent/r.jsonl"}},
      {"replay-seek", {"replay-seek 1", "replay-seek: no recording open"}},
      {"replay-event", {"replay-event 0", "replay-event: no recording open"}},
      {"replay-speed", {"replay-speed 2", "replay-speed: no recording open"}},
      {"replay-playing", {"replay-playing on", "replay-playing: no recording open"}},
      {"replay-view", {"replay-view 2 8", "replay-view: no recording open"}},
      {"replay-signals", {"replay-signals pose.x_mm", "replay-signals: no recording open"}},
      {"replay-csv", {"replay-csv out.csv", "replay-csv: no recording open"}},
      {"board", {"board live", "board: expected match, live (when connected)"}},
      {"teleop-connect", {"teleop-connect tcp://127.0.0.1:5557", "teleop is not available here"}},
      {"teleop-hold", {"teleop-hold 1 0 1", "teleop-hold: not connected"}},
      {"teleop-estop", {"teleop-estop", "teleop-estop: not connected"}},
      {"teleop-reset", {"teleop-reset", "teleop-reset: not connected"}},
      {"teleop-actuator", {"teleop-actuator arm 1", "teleop-actuator: not connected"}},
      {"teleop-disconnect", {"", ""}},  // never fails (TeleopScript.* checks its effect)
  };
  std::set<std::string> untested;
  for (const ScriptCommand& c : script_commands()) {
    const auto it = cases.find(std::string(c.name));
    if (it == cases.end()) {
      untested.insert(std::string(c.name));
      continue;
    }
    if (std::string(it->second.line).empty()) continue;
    WorkbenchModel w = it->second.grid ? grid_model() : field_model();
    const std::string error = w.command(it->second.line);
    EXPECT_NE(error.find(it->second.error), std::string::npos) << it->second.line << " gave \"" << error << "\"";
  }
  EXPECT_TRUE(untested.empty()) << "commands without a case here: " << ::testing::PrintToString(untested);
  EXPECT_EQ(cases.size(), script_commands().size());

  WorkbenchModel w = field_model();
  w.board_mode = WorkbenchModel::BoardMode::Live;
  ASSERT_EQ(w.command("disconnect"), "");
  EXPECT_EQ(w.board_mode, WorkbenchModel::BoardMode::Match);
  // A training far too long to finish on its own: cancelled, it ends as such.
  ASSERT_EQ(w.command("train " + grid_path() + " episodes=100000000 runs=1"), "");
  ASSERT_EQ(w.command("cancel-training"), "");
  w.training()->wait();
  EXPECT_EQ(w.training()->snapshot().state, JobState::Cancelled);
}

TEST(ScriptCommands, TheDispatcherChecksTheArgumentCountBeforeTheHandler) {
  WorkbenchModel w = field_model();
  EXPECT_EQ(w.command("play"), "missing time in seconds");
  EXPECT_EQ(w.command("layer navmesh"), "missing state");
  EXPECT_EQ(w.command("edit zone-add starting_area yellow 1 1"), "missing width in mm");
  EXPECT_EQ(w.command("play 12 13"), "unexpected \"13\" after the command");
  EXPECT_EQ(w.session()->time(), 0.0);  // the handler did not run
  EXPECT_EQ(w.command("restart now"), "unexpected \"now\" after the command");
  EXPECT_EQ(w.command("edit"), "missing edit command");
  EXPECT_EQ(w.command("edit fly 1 2"), "edit: unknown edit command \"fly\"");
  EXPECT_EQ(w.command("fly"), "unknown command \"fly\"");
  EXPECT_EQ(w.command(" \t\v"), "");
  // Conditional arguments are named too; words after them are still refused.
  EXPECT_EQ(w.command("strategy plan"), "missing plan file");
  EXPECT_EQ(w.command("select waypoint"), "missing waypoint index");
  EXPECT_EQ(w.command("strategy astar now"), "unexpected \"now\" after the command");
}

TEST(ScriptCommands, TheHelpListsEveryCommandUnderItsGroup) {
  const std::string help = script_help();
  std::size_t at = 0;
  std::string_view group;
  for (const ScriptCommand& c : script_commands()) {
    if (c.group != group) {
      group = c.group;
      at = help.find("\n" + std::string(group) + ":\n", at);
      ASSERT_NE(at, std::string::npos) << group;
    }
    // In table order: each command's line after the one before it, then its help.
    at = help.find("\n  " + usage(c), at);
    ASSERT_NE(at, std::string::npos) << usage(c);
    at += 3 + usage(c).size();
    EXPECT_TRUE(help[at] == ' ' || help[at] == '\n') << usage(c);
    at = help.find(" " + std::string(c.help) + "\n", at);
    ASSERT_NE(at, std::string::npos) << c.name << ": " << c.help;
  }
}

TEST(ScriptCommands, GuiScriptHelpPrintsTheTableWithoutADisplay) {
  const test::CliRun r = test::run_eurosim("gui --script-help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, script_help());
  EXPECT_EQ(r.err, "");
}
