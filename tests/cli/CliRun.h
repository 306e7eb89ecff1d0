#pragma once
// Running the `eurosim` executable from a test, as a user runs it.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/core/TestUtil.h"

namespace eurosim::test {

struct CliRun {
  int exit_code = -1;  ///< the exit code, or 128 + the signal that ended it
  std::string out;
  std::string err;
};

/// Runs `eurosim ARGS` with no display, capturing stdout and stderr; `env` adds `NAME=VALUE ...` to its environment.
inline CliRun run_eurosim(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string out = (dir / ("eurosim_cli_out_" + tag)).string();
  const std::string err = (dir / ("eurosim_cli_err_" + tag)).string();
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + env + " " + std::string(EUROSIM_BINARY) + " " + args + " >" +
                          out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace eurosim::test
