// `eurosim teleop` against the real `eurosim robot` on loopback: the robot moves only while the dead-man is
// held and never faster than the map's robot may, the client's exit codes without a robot, with the wrong
// keys and when the robot goes away, and a robot restarted while connected is reached again.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/net/ChildProcess.h"
#include "tests/net/NetTestUtil.h"

namespace eurosim::test {
namespace {

struct PoseLine {
  double x = 0, y = 0, theta = 0;
  bool ok = false;
};

PoseLine parse_pose(const std::string& line) {
  PoseLine p;
  std::istringstream in(line);
  std::string word;
  p.ok = static_cast<bool>(in >> word >> p.x >> p.y >> p.theta) && word == "pose";
  return p;
}

std::string write_script(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

/// `eurosim robot` on OS-chosen loopback ports (or on `commands`); its command endpoint.
std::string start_robot(std::unique_ptr<Child>& robot, std::vector<std::string> extra = {},
                        const std::string& commands = kAnyLoopbackPort) {
  std::vector<std::string> args{"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", commands, "--rate", "100"};
  args.insert(args.end(), extra.begin(), extra.end());
  robot = std::make_unique<Child>(args);
  robot->line();  // telemetry ENDPOINT
  return endpoint_in(robot->line());
}

TEST(TeleopProcess, TheRobotMovesOnlyWhileTheDeadmanIsHeldAndWithinItsSpeedLimit) {
  const std::string log = temp_path("teleop_true_log");
  std::unique_ptr<Child> robot;
  const std::string endpoint = start_robot(robot, {"--log", log});
  ASSERT_FALSE(endpoint.empty());
  const std::string script = write_script("teleop_drive", "state\ndrive 1 0 1.2\nstate\nwait 0.6\nstate\ndrive 0 1 0.4\nstate\n");
  Child teleop({"teleop", "--endpoint", endpoint, "--input", script});
  std::vector<PoseLine> poses;
  for (int i = 0; i < 4; ++i) poses.push_back(parse_pose(teleop.line()));
  EXPECT_EQ(teleop.wait(), 0);
  for (const PoseLine& p : poses) ASSERT_TRUE(p.ok);
  // Held: it drove ahead (heading 0 at the start); released: it stopped where it was.
  EXPECT_GT(poses[1].x - poses[0].x, 100.0);
  EXPECT_NEAR(poses[1].y, poses[0].y, 1.0);
  EXPECT_NEAR(poses[2].x, poses[1].x, 0.5);
  EXPECT_NEAR(poses[2].y, poses[1].y, 0.5);
  // Turning on the spot: the heading changed, the position did not.
  EXPECT_GT(std::abs(poses[3].theta - poses[2].theta), 0.2);
  EXPECT_NEAR(poses[3].x, poses[2].x, 0.5);
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(), 0);
  // The true poses, sampled 100 times a second: never faster than the map robot's 500 mm/s.
  std::ifstream in(log);
  std::string header;
  std::getline(in, header);
  double t0 = 0, x0 = 0, y0 = 0, th = 0, fastest = 0;
  int samples = 0;
  for (double t, x, y; in >> t >> x >> y >> th; ++samples, t0 = t, x0 = x, y0 = y) {
    if (samples > 0 && t > t0) fastest = std::max(fastest, std::hypot(x - x0, y - y0) / (t - t0));
  }
  EXPECT_GT(samples, 100);
  EXPECT_GT(fastest, 50.0);
  EXPECT_LE(fastest, 500.0 * 1.001);
  std::remove(log.c_str());
  std::remove(script.c_str());
}

TEST(TeleopProcess, WithoutARobotOrWithTheWrongKeysItExitsThree) {
  const std::string script = write_script("teleop_state", "state\n");
  Child nobody({"teleop", "--endpoint", "tcp://127.0.0.1:1", "--connect-timeout", "1", "--input", script});
  EXPECT_EQ(nobody.line(), "");
  EXPECT_EQ(nobody.wait(), 3);

  const std::string keys = temp_path("teleop_keys"), other = temp_path("teleop_other_keys");
  Child k1({"keys", "generate", "--out", keys});
  ASSERT_EQ(k1.wait(), 0);
  Child k2({"keys", "generate", "--out", other});
  ASSERT_EQ(k2.wait(), 0);
  std::unique_ptr<Child> robot;
  const std::string endpoint =
      start_robot(robot, {"--server-key", keys + "/server.secret", "--allowed-client-key", keys + "/client.public"});
  Child stranger({"teleop", "--endpoint", endpoint, "--connect-timeout", "1", "--input", script, "--client-key",
                  other + "/client.secret", "--server-public-key", keys + "/server.public"});
  EXPECT_EQ(stranger.line(), "");
  EXPECT_EQ(stranger.wait(), 3);
  Child allowed({"teleop", "--endpoint", endpoint, "--connect-timeout", "2", "--input", script, "--client-key",
                 keys + "/client.secret", "--server-public-key", keys + "/server.public"});
  EXPECT_TRUE(parse_pose(allowed.line()).ok);
  EXPECT_EQ(allowed.wait(), 0);
  std::filesystem::remove_all(keys);
  std::filesystem::remove_all(other);
  std::remove(script.c_str());
}

TEST(TeleopProcess, ARestartedRobotIsReachedAgainAndALostOneExitsFour) {
  std::unique_ptr<Child> robot;
  const std::string endpoint = start_robot(robot);
  ASSERT_FALSE(endpoint.empty());
  // Restarted on the same endpoint during a wait: the next request reaches the new robot.
  const std::string script = write_script("teleop_restart", "state\nwait 2.5\nstate\n");
  Child teleop({"teleop", "--endpoint", endpoint, "--lost-after", "6", "--input", script});
  ASSERT_TRUE(parse_pose(teleop.line()).ok);
  robot.reset();  // SIGKILL
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::unique_ptr<Child> again;
  ASSERT_EQ(start_robot(again, {}, endpoint), endpoint);
  EXPECT_TRUE(parse_pose(teleop.line()).ok);
  EXPECT_EQ(teleop.wait(), 0);
  // Gone for good: exit 4 once it was silent for --lost-after.
  const std::string long_wait = write_script("teleop_lost", "state\nwait 4\nstate\n");
  Child lost({"teleop", "--endpoint", endpoint, "--lost-after", "1", "--input", long_wait});
  ASSERT_TRUE(parse_pose(lost.line()).ok);
  again.reset();
  EXPECT_EQ(lost.line(), "");
  EXPECT_EQ(lost.wait(), 4);
  std::remove(script.c_str());
  std::remove(long_wait.c_str());
}

}  // namespace
}  // namespace eurosim::test
