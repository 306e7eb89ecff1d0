#include "common/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace eurosim {
namespace {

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

}  // namespace

WriteResult write_file_atomically(const std::string& path, const std::string& contents,
                                  BeforeRenameHook before_rename) {
  // The temporary file lives beside the target so that rename() stays within one file system.
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return {false, os_error("cannot create a temporary file", path)};
  const bool written = write_all(fd, contents) && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ::fchmod(fd, 0644);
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
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    WriteResult failed{false, os_error("cannot replace", path)};
    ::unlink(temp.c_str());
    return failed;
  }
  return {};
}

bool read_whole_file(const std::string& path, std::string& contents, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    error = std::string("cannot read: ") + std::strerror(errno);
    return false;
  }
  contents = buffer.str();
  return true;
}

}  // namespace eurosim
