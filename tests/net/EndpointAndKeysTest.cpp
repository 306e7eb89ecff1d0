// Loopback-only binding and CURVE key files.
#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

#include "net/CurveKeys.h"
#include "net/Endpoint.h"
#include "net/TelemetryPublisher.h"

namespace eurosim::net {
namespace {

TEST(Endpoint, OnlyLoopbackWithoutAllowRemote) {
  EXPECT_EQ(check_bind_endpoint("tcp://127.0.0.1:5556", false), "");
  EXPECT_EQ(check_bind_endpoint("tcp://localhost:*", false), "");
  EXPECT_EQ(check_bind_endpoint("inproc://x", false), "");
  EXPECT_NE(check_bind_endpoint("tcp://*:5556", false).find("--allow-remote"), std::string::npos);
  EXPECT_NE(check_bind_endpoint("tcp://0.0.0.0:5556", false), "");
  EXPECT_NE(check_bind_endpoint("tcp://192.168.1.2:5556", false), "");
  EXPECT_EQ(check_bind_endpoint("tcp://0.0.0.0:5556", true), "");
  EXPECT_NE(check_bind_endpoint("udp://127.0.0.1:1", true), "");
  std::string error;
  EXPECT_EQ(TelemetryPublisher::bind({"tcp://*:0", false, 1000}, error), nullptr);
  EXPECT_NE(error.find("non-loopback"), std::string::npos);
}

TEST(CurveKeys, GeneratedFilesReadBackAndSecretsArePrivate) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("eurosim_keys_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  const std::optional<KeyPair> server = generate_key_pair();
  const std::optional<KeyPair> client = generate_key_pair();
  ASSERT_TRUE(server && client);
  ASSERT_EQ(write_key_files(dir, *server, *client), "");
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/server.secret").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat((dir + "/client.secret").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat(dir.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
  std::string error;
  const std::optional<ClientCurve> c = load_client_curve(dir + "/client.secret", dir + "/server.public", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(public_of(c->secret_z85), client->public_z85);
  EXPECT_EQ(c->server_public_z85, server->public_z85);
  EXPECT_FALSE(read_key_file(dir + "/missing", error));
  EXPECT_FALSE(load_server_curve(dir + "/server.secret", {}, error));  // no allowed client: refused
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace eurosim::net
