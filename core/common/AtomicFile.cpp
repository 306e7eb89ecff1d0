#include "core/common/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace eurosim {
namespace {

namespace fs = std::filesystem;

std::string os_error(const std::string& what, const std::string& path) {
  return path + ": " + what + ": " + std::strerror(errno);
}

bool write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The file a write to `path` replaces: `path` itself, or the final target of a symbolic link.
std::string write_target(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  std::error_code ec;
  const fs::path target = fs::canonical(path, ec);  // follows every link; fails for a dangling one
  return ec ? path : target.string();
}

/// The permission bits of the file being replaced, or 0644 for a new file.
mode_t kept_mode(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  return 0644;
}

const char* file_type(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory (expected a file)";
  if (S_ISFIFO(mode)) return "is a FIFO (only regular files are read)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device (only regular files are read)";
  if (S_ISSOCK(mode)) return "is a socket (only regular files are read)";
  return "is not a regular file (only regular files are read)";
}

std::string size_text(std::size_t bytes) {
  return bytes % (1024 * 1024) == 0 ? std::to_string(bytes / (1024 * 1024)) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

WriteResult write_file_atomically(const std::string& path, const std::string& contents,
                                  BeforeRenameHook before_rename) {
  const std::string target = write_target(path);
  // The temporary file lives beside the target so that rename() stays within one file system.
  std::string temp = target + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return {false, os_error("cannot create a temporary file", path)};
  const bool written = write_all(fd, contents) && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ::fchmod(fd, kept_mode(target));
  ::close(fd);
  if (!written) {
    errno = saved_errno;
    WriteResult failed{false, os_error("cannot write", temp)};
    ::unlink(temp.c_str());
    return failed;
  }
  if (before_rename != nullptr && !before_rename(temp)) {
    return {false, path + ": interrupted before rename (temporary file " + temp + " left behind)"};
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    WriteResult failed{false, os_error("cannot replace", target)};
    ::unlink(temp.c_str());
    return failed;
  }
  return {};
}

std::vector<std::string> leftover_temporary_files(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp-");
    // mkstemp's suffix: exactly six characters after ".tmp-".
    if (at == std::string::npos || name.size() != at + 11) continue;
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && !it->is_symlink(type_ec)) out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool read_whole_file(const std::string& path, std::string& contents, std::string& error, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO without a writer must not block; the type check below refuses it anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  struct stat st {};
  const bool stated = ::fstat(fd, &st) == 0;
  if (!stated || !S_ISREG(st.st_mode)) {
    error = stated ? file_type(st.st_mode) : std::string("cannot read: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  const auto over = [&](std::size_t bytes) {
    error = "file of " + std::to_string(bytes) + " bytes is over the limit of " + size_text(max_bytes) +
            " for this kind of file";
  };
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    over(static_cast<std::size_t>(st.st_size));
    ::close(fd);
    return false;
  }
  // Read until end of file, but never more than the cap (a file may grow while it is read).
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size) + 1);
  std::size_t have = 0;
  while (true) {
    if (have == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(max_bytes + 1, text.size() * 2 + 4096));
    }
    const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::string("cannot read: ") + std::strerror(errno);
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (have > max_bytes) {
    over(have);
    return false;
  }
  text.resize(have);
  contents = std::move(text);
  return true;
}

}  // namespace eurosim
