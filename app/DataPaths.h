#pragma once
/// Where the program finds its data — the shipped maps, policies and assets (board theme, icon) — at run
/// time, with no source or build path compiled in. The folders tried, in this order:
///   1. beside the program: EUROSIM_DATA_RELATIVE from the executable's folder ("../share/eurosim": an
///      install; in a build tree CMake makes build/share/eurosim, whose entries link to the source tree's
///      maps/ and assets/);
///   2. $EUROSIM_DATA_DIR.
/// A folder is used when it holds maps/, policies/ and assets/. `eurosim doctor` prints the search.
#include <string>
#include <vector>

namespace eurosim::app {

/// One folder that was tried.
struct DataCandidate {
  std::string source;   ///< "beside the program" or "$EUROSIM_DATA_DIR"
  std::string path;     ///< the folder ("" when the variable is not set)
  std::string problem;  ///< why it is not used ("" when it holds the data)
};

struct DataDirs {
  std::string executable;  ///< this program, as the operating system reports it
  std::vector<DataCandidate> tried;
  std::string root;  ///< the first candidate that holds the data; "" when none does

  /// `root/relative`; when no data folder was found, the path it would have beside the program, so that a
  /// message about the missing file names the place that was searched first.
  std::string file(const std::string& relative) const;
  std::string maps() const { return file("maps"); }
  std::string policies() const { return file("policies"); }
  std::string assets() const { return file("assets"); }
};

/// The search above for an executable at `executable` and the value of $EUROSIM_DATA_DIR (nullptr: unset).
DataDirs locate_data(const std::string& executable, const char* env_data_dir);

/// locate_data for this process (/proc/self/exe and the environment), searched once.
const DataDirs& data_dirs();

}  // namespace eurosim::app
