// The interactive workbench keeps its window layout (imgui.ini) and settings (workbench.json) in the user's
// config folder: read at start, written atomically (never truncated in place) while running and on exit.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "tests/gui/ScreenshotUtil.h"

namespace eurosim::render {
namespace {

std::string read_file(const std::string& path) {
  std::string text, why;
  return read_whole_file(path, text, why) ? text : std::string();
}

}  // namespace

TEST(LayoutFile, TheWorkbenchReadsItsLayoutAndWritesItBackAtomicallyOnExit) {
  REQUIRE_DISPLAY_OR_SKIP();
  TempDir config;
  // A layout entry of a window the workbench does not open: ImGui keeps it only if the file was read.
  const std::string probe = "[Window][EuroSimLayoutProbe]\nPos=123,45\nSize=300,200\nCollapsed=0\n";
  ASSERT_TRUE(write_file_atomically(config.file("imgui.ini"), probe).ok);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("EUROSIM_CONFIG_DIR", config.file("").c_str(), 1);
    execl(EUROSIM_BINARY, EUROSIM_BINARY, "gui", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));  // window open, a few frames drawn
  ASSERT_EQ(kill(pid, SIGTERM), 0);  // SDL turns SIGTERM into a quit event: the normal way out
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);

  const std::string ini = read_file(config.file("imgui.ini"));
  EXPECT_NE(ini.find("[Window][EuroSimLayoutProbe]\nPos=123,45"), std::string::npos) << ini;
  EXPECT_NE(read_file(config.file("workbench.json")).find("\"format\""), std::string::npos);
  // Nothing left behind by the atomic writes.
  for (const auto& e : fs::directory_iterator(config.file(""))) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "imgui.ini" || name == "workbench.json") << name;
  }
}

}  // namespace eurosim::render
