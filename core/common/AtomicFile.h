#pragma once
/// Writing files so that the previous good version is never destroyed.
#include <string>

namespace eurosim {

/// Outcome of a file write: `ok` or a message naming the file and the operating system's reason.
struct WriteResult {
  bool ok = true;
  std::string error;
};

/// Hook for tests: called after the temporary file is complete and flushed, before the rename. Returning
/// false simulates a crash at that moment (the temporary file is left behind, the target untouched).
using BeforeRenameHook = bool (*)(const std::string& temp_path);

/// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed to disk, then renamed
/// over `path`. On any failure `path` keeps its previous contents.
WriteResult write_file_atomically(const std::string& path, const std::string& contents,
                                  BeforeRenameHook before_rename = nullptr);

/// Reads a whole file; false with the operating system's reason (without the path) when it cannot be read.
bool read_whole_file(const std::string& path, std::string& contents, std::string& error);

}  // namespace eurosim
