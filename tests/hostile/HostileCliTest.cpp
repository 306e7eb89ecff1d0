// The hostile-input suite, as a user meets it: the `eurosim` binary on hostile files, each run under a CPU
// time limit (RLIMIT_CPU: the kernel ends a run that takes longer, so a quadratic loader fails the test
// instead of hanging it) with its peak memory read from the kernel (wait4's ru_maxrss). The limit is the
// acceptance's 1 s of CPU (the slowest case measured takes about a quarter of it; CPU time, not wall time,
// so a loaded machine does not make it flaky); the measured figures are in the test log and in
// bench/HostileBench.cpp. Then the file and exit-code rules: regular files only, size caps, kept modes,
// symbolic links, key sets, left-over temporary files, usage errors.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/hostile/HostileInputs.h"
#include "core/common/AtomicFile.h"

namespace eurosim::test {
namespace {

namespace fs = std::filesystem;

#ifdef EUROSIM_SANITIZED_BUILD
constexpr int kCpuLimitS = 30;                     // address/undefined sanitizers run 5-20x slower
constexpr double kMaxRssMb = 0.0;                  // not checked: ASan's shadow memory and quarantine
constexpr std::size_t kShapeBytes = 256 * 1024;    // the same shapes, smaller
#else
constexpr int kCpuLimitS = 1;                      // the acceptance: <= 1 s per input
constexpr double kMaxRssMb = 200.0;  // ru_maxrss: an upper bound, it includes this test's own RSS at fork
constexpr std::size_t kShapeBytes = 1024 * 1024;
#endif

struct LimitedRun {
  int exit_code = -1;  ///< the exit code, or 128 + the signal that ended the run
  std::string out;
  std::string err;
  double cpu_s = 0.0;
  double max_rss_mb = 0.0;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs `eurosim ARGS` (no display) under RLIMIT_CPU = kCpuLimitS, with its CPU time and peak memory.
LimitedRun run_limited(const std::vector<std::string>& args) {
  static int counter = 0;
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string out = (fs::temp_directory_path() / ("eurosim_hostile_out_" + tag)).string();
  const std::string err = (fs::temp_directory_path() / ("eurosim_hostile_err_" + tag)).string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Over the soft limit the kernel sends SIGXCPU (which ends the process), a second later SIGKILL.
    const rlimit cpu{static_cast<rlim_t>(kCpuLimitS), static_cast<rlim_t>(kCpuLimitS) + 1};
    ::setrlimit(RLIMIT_CPU, &cpu);
    const int in_fd = ::open("/dev/null", O_RDONLY);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    std::vector<char*> argv{const_cast<char*>(EUROSIM_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(EUROSIM_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  LimitedRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  r.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// A fresh folder for one test; kept when EUROSIM_KEEP_HOSTILE_INPUTS is set (to time the files by hand).
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::temp_directory_path() / ("eurosim_hostile_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() {
    if (std::getenv("EUROSIM_KEEP_HOSTILE_INPUTS") == nullptr) fs::remove_all(path_);
  }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// Runs the command, checks exit code, message and bounds, and logs the figures.
LimitedRun expect_run(const std::vector<std::string>& args, int exit_code, const std::string& fragment,
                      const std::string& what) {
  const LimitedRun r = run_limited(args);
  EXPECT_EQ(r.exit_code, exit_code) << what << " (152 = 128 + SIGXCPU: over " << kCpuLimitS << " s of CPU)\n" << r.err;
  EXPECT_NE((r.out + r.err).find(fragment), std::string::npos) << what << ": wanted \"" << fragment << "\" in\n"
                                                               << r.out << r.err.substr(0, 2000);
  if (kMaxRssMb > 0.0) {
    EXPECT_LE(r.max_rss_mb, kMaxRssMb) << what;
  }
  std::printf("  %-46s exit %d  cpu %5.2f s  peak %6.1f MB\n", what.c_str(), r.exit_code, r.cpu_s, r.max_rss_mb);
  return r;
}

const std::string kSmallGrid = EUROSIM_MAPS_DIR "/thesis/small_1.json";

TEST(HostileCli, EveryLoaderTakesEveryOneMegabyteShapeWithinTheBounds) {
  Folder dir("shapes");
  for (const hostile::Input& in : hostile::json_shapes(kShapeBytes)) {
    const std::string f = dir.file("shape.json", in.text);
    expect_run({"map", "check", f}, 2, "shape.json: ", "map check: " + in.name);
    expect_run({"plan", "--map", kSmallGrid, "--policy", f}, 2, "shape.json: ", "plan --policy: " + in.name);
    expect_run({"plan", "--map", kSmallGrid, "--state", f}, 2, "shape.json: ", "plan --state: " + in.name);
  }
}

TEST(HostileCli, MapsAtAndBeyondTheComplexityLimits) {
  Folder dir("maps");
  expect_run({"map", "check", dir.file("largest.json", hostile::largest_valid_field_map())}, 0,
             "largest.json: ok (field map \"largest\")", "map check: largest valid field map");
  expect_run({"map", "check", dir.file("stacked.json", hostile::stacked_elements_map(5000))}, 2,
             "stacked.json: elements: 5000 items is over the limit of 1000", "map check: 5,000 stacked stands");
  expect_run({"map", "check", dir.file("stacked1000.json", hostile::stacked_elements_map(1000))}, 2,
             "stacked1000.json: 999 problems", "map check: 1,000 stacked stands");
  expect_run({"map", "check", dir.file("polygon.json", hostile::big_polygon_map(100000))}, 2,
             "points_mm: 100000 points is over the limit of 256", "map check: polygon of 100,000 points");
  expect_run({"map", "check", dir.file("combs.json", hostile::comb_obstacles_map())}, 2,
             "lies inside obstacle \"comb0\"", "map check: 16 comb polygons, 10 m field");
}

TEST(HostileCli, OnlyRegularFilesAreReadAndEachKindHasASizeCap) {
  Folder dir("files");
  expect_run({"map", "check", "/dev/zero"}, 2, "/dev/zero: is a device (only regular files are read)", "/dev/zero");
  const std::string fifo = dir.path("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer: a reader that opened it blocking would hang until the CPU limit never comes (it sleeps), so
  // this would time out the test instead; the type check refuses it at once.
  expect_run({"map", "check", fifo}, 2, "fifo.json: is a FIFO (only regular files are read)", "FIFO without a writer");
  expect_run({"map", "check", dir.path("")}, 2, ": is a directory (expected a file)", "a directory");
  expect_run({"plan", "--map", kSmallGrid, "--policy", "/dev/zero"}, 2, "/dev/zero: is a device", "policy /dev/zero");
  const std::string big = dir.file("big.json", std::string(4 * 1024 * 1024 + 1, ' '));
  expect_run({"map", "check", big}, 2, "big.json: file of 4194305 bytes is over the limit of 4 MiB for this kind of file",
             "a 4 MiB + 1 byte map");
  expect_run({"map", "check", dir.path("missing.json")}, 2, "missing.json: cannot open: No such file or directory",
             "a missing file");
}

// ---- files written: modes, links, key sets, temporaries -------------------------------------------------

TEST(HostileCli, MapFormatKeepsTheModeAndWritesThroughASymlink) {
  Folder dir("format");
  const std::string real = dir.path("real.json");
  fs::copy_file(kSmallGrid, real);
  ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
  const std::string link = dir.path("link.json");
  fs::create_symlink(real, link);
  expect_run({"map", "format", link}, 0, "", "map format through a symlink");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), real);
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(leftover_temporary_files(dir.path("")), std::vector<std::string>{});
}

TEST(HostileCli, KeysGenerateRefusesToReplaceAKeySetWithoutForce) {
  Folder dir("keys");
  const std::string keys = dir.path("keys");
  expect_run({"keys", "generate", "--out", keys}, 0, "wrote ", "keys generate into a new folder");
  const std::string secret = slurp(keys + "/server.secret");
  expect_run({"keys", "generate", "--out", keys}, 2, "server.public exists (and 3 more key files); pass --force",
             "keys generate over a key set");
  EXPECT_EQ(slurp(keys + "/server.secret"), secret);
  expect_run({"keys", "generate", "--out", keys, "--force"}, 0, "wrote ", "keys generate --force");
  EXPECT_NE(slurp(keys + "/server.secret"), secret);
}

TEST(HostileCli, AnExperimentRunRemovesTheTemporaryFilesOfAKilledWriterAndSaysSo) {
  Folder dir("resume");
  const std::string out = dir.path("exp");
  fs::create_directories(out + "/jobs");
  // What a writer of job 0 (variant SMSF, run 0) killed between mkstemp and rename leaves (the name pattern of
  // write_file_atomically), and the temporary file of another job (MMMF), which another worker of a scheduler may be writing
  // right now: `--job 0` removes its own and must leave the other alone.
  const std::string left = out + "/jobs/SMSF.run0000.json.tmp-Ab12Cd";
  const std::string other = out + "/jobs/MMMF.run0000.json.tmp-Xy34Zw";
  std::ofstream(left) << "{\"format\":";
  std::ofstream(other) << "{\"format\":";
  const LimitedRun r = run_limited({"experiment", "run", "edge-cases", "--fast", "--runs", "1", "--episodes", "20",
                                    "--job", "0", "--out", out, "--resume"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("/jobs: removed 1 temporary file left by an interrupted run (SMSF.run0000.json.tmp-Ab12Cd)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(left));
  EXPECT_TRUE(fs::exists(other)) << "a --job run removed another job's temporary file";
  EXPECT_TRUE(fs::exists(out + "/jobs/SMSF.run0000.json"));

  // The whole plan's run owns every job: the other temporary file goes too.
  const LimitedRun all = run_limited({"experiment", "run", "edge-cases", "--fast", "--runs", "1", "--episodes", "20",
                                      "--out", out, "--resume"});
  EXPECT_EQ(all.exit_code, 0) << all.err;
  EXPECT_NE(all.err.find("removed 1 temporary file left by an interrupted run (MMMF.run0000.json.tmp-Xy34Zw)"),
            std::string::npos)
      << all.err;
  EXPECT_FALSE(fs::exists(other));
}

TEST(HostileCli, UsageErrorsExitTwo) {
  expect_run({"robot", "--bind-telemetry", "tcp://0.0.0.0:*", "--duration", "1"}, 2,
             "binds a non-loopback address; pass --allow-remote", "robot: bind guard");
  expect_run({"robot", "--bind-commands", "tcp://192.168.1.7:5557", "--duration", "1"}, 2,
             "pass --allow-remote", "robot: bind guard, commands");
  expect_run({"no-such-command"}, 2, "", "unknown subcommand");
  expect_run({"map", "check"}, 2, "files is required", "missing argument");
}

}  // namespace
}  // namespace eurosim::test
