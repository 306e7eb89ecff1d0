#pragma once
/// Writing files so that the previous good version is never destroyed.
#include <cstddef>
#include <string>
#include <vector>

namespace eurosim {

/// Outcome of a file write: `ok` or a message naming the file and the operating system's reason.
struct WriteResult {
  bool ok = true;
  std::string error;
};

/// Hook for tests: called after the temporary file is complete and flushed, before the rename. Returning
/// false simulates a crash at that moment (the temporary file is left behind, the target untouched).
using BeforeRenameHook = bool (*)(const std::string& temp_path);

/// Writes `contents` to `path` atomically: a temporary file (`PATH.tmp-XXXXXX`) in the same folder, flushed
/// to disk, then renamed over `path`. On any failure `path` keeps its previous contents. Replacing a file
/// keeps its permission bits (a new file gets 0644), and a symbolic link is written through: its target is
/// replaced, the link stays.
WriteResult write_file_atomically(const std::string& path, const std::string& contents,
                                  BeforeRenameHook before_rename = nullptr);

/// The temporary files a killed write_file_atomically left in `dir` (`*.tmp-XXXXXX`, regular files only),
/// sorted; a folder that cannot be listed has none.
std::vector<std::string> leftover_temporary_files(const std::string& dir);

/// The largest file read_whole_file reads unless told otherwise. [Units: bytes]
inline constexpr std::size_t kDefaultMaxReadBytes = 256 * 1024 * 1024;

/// Reads a whole regular file of at most `max_bytes`; false with the reason (without the path) when it cannot:
/// the operating system's, "is a directory (expected a file)", "is a FIFO ..." (refused by type before
/// reading, so a FIFO without a writer or /dev/zero cannot block or flood the reader), or the size over the
/// cap.
bool read_whole_file(const std::string& path, std::string& contents, std::string& error,
                     std::size_t max_bytes = kDefaultMaxReadBytes);

}  // namespace eurosim
