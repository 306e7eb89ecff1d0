#pragma once
/// The workbench's script commands as one table: each command's name, arguments, one line of help and its
/// handler. WorkbenchModel::command looks a line's command up here, checks its argument count and calls the
/// handler; `eurosim gui --script-help` prints the same table, and a test holds docs/workbench.md's script
/// list to it. Handlers use the model's public API only, as the window does.
#include <string>
#include <string_view>
#include <vector>

namespace eurosim::workbench {

class WorkbenchModel;
class ScriptArgs;

/// One script command.
struct ScriptCommand {
  /// What follows no maximum of arguments (train MAP..., evaluate POLICY... on MAP...).
  static constexpr int kAnyCount = -1;

  std::string_view name;      ///< "play"; edit's subcommands have two words ("edit move")
  std::string_view group;     ///< the heading it is listed under (docs/workbench.md, --script-help)
  std::string_view synopsis;  ///< its arguments as a user types them ("T", "[N]", "on|off"; "" for none)
  std::string_view help;      ///< one line
  /// What each argument is, in order, as error messages name it ("time in seconds"). The first `min_args`
  /// must be there ("missing time in seconds" otherwise); the rest are optional or conditional.
  std::vector<std::string_view> args;
  int min_args = 0;
  int max_args = 0;  ///< [Limit: >= min_args, or kAnyCount] more words fail ("unexpected ... after the command")
  /// Runs the command on the model; reports what was wrong through the arguments (ScriptArgs::fail).
  void (*handler)(WorkbenchModel&, ScriptArgs&) = nullptr;
};

/// Every script command, grouped, in the order docs/workbench.md lists them.
const std::vector<ScriptCommand>& script_commands();

/// Runs one script line on `model` (WorkbenchModel::command): "" on success, else what was wrong.
std::string run_script_command(WorkbenchModel& model, const std::string& line);

/// The table as text, group by group, a command with its arguments and help per line (`--script-help`).
std::string script_help();

}  // namespace eurosim::workbench
