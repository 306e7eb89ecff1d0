#pragma once
// The real `eurosim` binary as a child process of a network test: its stdout on a pipe, read line by line.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace eurosim::test {

/// A child process with its stdout (and with `with_stderr` its stderr too) on a pipe; killed (SIGKILL) if
/// the test forgets to wait for it.
class Child {
 public:
  explicit Child(std::vector<std::string> args, bool with_stderr = false) {
    args.insert(args.begin(), EUROSIM_BINARY);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    if (with_stderr) posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    EXPECT_EQ(posix_spawn(&pid_, EUROSIM_BINARY, &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ != nullptr) std::fclose(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// The next output line (blocking; empty at the end of the output).
  std::string line() {
    std::string s;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, out_) != nullptr) {
      s += buf;
      if (!s.empty() && s.back() == '\n') break;
    }
    return s;
  }
  void signal(int s) { ::kill(pid_, s); }
  /// Waits for the exit; its exit code (128 + signal when killed).
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  std::FILE* out_ = nullptr;
};

/// "telemetry tcp://127.0.0.1:40123\n" → the endpoint.
inline std::string endpoint_in(const std::string& line) {
  const std::size_t start = line.find("tcp://");
  const std::size_t end = line.find_first_of(" \n", start);
  return start == std::string::npos ? std::string() : line.substr(start, end - start);
}

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("eurosim_" + name + "_" + std::to_string(::getpid()))).string();
}

}  // namespace eurosim::test
