#include "app/DataPaths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace eurosim::app {
namespace {
namespace fs = std::filesystem;

/// Why `dir` cannot serve as the data folder, or "" when it holds maps/, policies/ and assets/.
std::string problem_of(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "no such folder";
  for (const char* sub : {"maps", "policies", "assets"}) {
    if (!fs::is_directory(dir / sub, ec)) return std::string("has no ") + sub + "/ folder";
  }
  return "";
}

std::string executable_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

}  // namespace

std::string DataDirs::file(const std::string& relative) const {
  const std::string base = !root.empty() ? root : (tried.empty() ? std::string() : tried.front().path);
  return base.empty() ? relative : (fs::path(base) / relative).string();
}

DataDirs locate_data(const std::string& executable, const char* env_data_dir) {
  DataDirs d;
  d.executable = executable;
  DataCandidate beside{"beside the program", "", ""};
  if (executable.empty()) {
    beside.problem = "the program's own path is unknown (/proc/self/exe)";
  } else {
    beside.path = (fs::path(executable).parent_path() / EUROSIM_DATA_RELATIVE).lexically_normal().string();
    beside.problem = problem_of(beside.path);
  }
  d.tried.push_back(beside);
  DataCandidate env{"$EUROSIM_DATA_DIR", "", ""};
  if (env_data_dir == nullptr || *env_data_dir == '\0') {
    env.problem = "not set";
  } else {
    env.path = fs::path(env_data_dir).lexically_normal().string();
    env.problem = problem_of(env.path);
  }
  d.tried.push_back(env);
  for (const DataCandidate& c : d.tried) {
    if (c.problem.empty()) {
      d.root = c.path;
      break;
    }
  }
  return d;
}

const DataDirs& data_dirs() {
  static const DataDirs dirs = locate_data(executable_path(), std::getenv("EUROSIM_DATA_DIR"));
  return dirs;
}

}  // namespace eurosim::app
