// The MotorController link: REQ/REP round trips, reconnection after a robot restart, CURVE authentication.
#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "tests/net/NetTestUtil.h"

namespace eurosim::test {
namespace {

bool at_rest(net::CommandClient& client, Pose& pose) {
  const std::optional<telemetry::Reply> r = send(client, telemetry::GetState{});
  if (!r || !r->state) return false;
  pose = r->state->pose;
  return !r->state->driving && r->state->queue_length == 0;
}

TEST(CommandLink, MoveToRoundTripMovesTheRobotToTheTarget) {
  net::RobotEmulator robot(field_map(), loopback_emulator());
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  net::CommandClient client(client_to(robot.command_endpoint()));
  const std::optional<telemetry::Reply> r = send(client, telemetry::MoveTo{{1200.0, 1100.0}});
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->ok) << r->error;
  Pose pose;
  ASSERT_TRUE(wait_until([&] { return at_rest(client, pose); }));
  EXPECT_LT(distance(pose.position_mm, {1200.0, 1100.0}), 1.0);
  EXPECT_LT(distance(robot.pose().position_mm, {1200.0, 1100.0}), 1.0);
  // A bad request gets an error reply naming the problem, and the link keeps working.
  const net::CommandResult bad = client.request("{\"v\":1,\"cmd\":\"move_to\",\"x_mm\":99999,\"y_mm\":0}");
  ASSERT_TRUE(bad.ok);
  EXPECT_NE(bad.reply.find("\"ok\":false"), std::string::npos);
  EXPECT_TRUE(send(client, telemetry::GetState{}));
}

TEST(CommandLink, ClientReachesARestartedRobotAfterATimeout) {
  std::string error;
  auto robot = std::make_unique<net::RobotEmulator>(field_map(), loopback_emulator());
  ASSERT_TRUE(robot->start(error)) << error;
  const std::string endpoint = robot->command_endpoint();
  net::CommandClient client(client_to(endpoint, 300));
  ASSERT_TRUE(send(client, telemetry::GetState{}));
  robot.reset();  // the robot goes away
  EXPECT_FALSE(client.request(telemetry::encode_request({1, telemetry::GetState{}})).ok);
  net::EmulatorOptions again = loopback_emulator();
  again.commands.endpoint = endpoint;
  robot = std::make_unique<net::RobotEmulator>(field_map(), again);
  ASSERT_TRUE(robot->start(error)) << error;
  // The stuck REQ socket was replaced, so the next request goes through (a few tries: the reconnect is async).
  ASSERT_TRUE(wait_until([&] { return send(client, telemetry::GetState{}).has_value(); }));
  EXPECT_GE(client.sockets_opened(), 2);
}

TEST(CommandLink, AThrowingHandlerIsAnsweredAndCountedAndTheServerKeepsServing) {
  net::CommandServerOptions o;
  o.endpoint = kAnyLoopbackPort;
  std::string error;
  int calls = 0;
  auto server = net::CommandServer::start(o, [&](const std::string&) -> std::string {
    if (++calls == 1) throw std::runtime_error("boom");
    return telemetry::encode_reply(telemetry::Reply{});
  }, error);
  ASSERT_NE(server, nullptr) << error;
  net::CommandClient client(client_to(server->endpoint()));
  const net::CommandResult first = client.request("{\"v\":1,\"cmd\":\"stop\"}");
  ASSERT_TRUE(first.ok);
  EXPECT_EQ(first.reply, R"x({"v":1,"ok":false,"error":"request: the robot could not handle it (boom)"})x");
  const net::CommandResult second = client.request("{\"v\":1,\"cmd\":\"stop\"}");
  ASSERT_TRUE(second.ok);
  EXPECT_EQ(second.reply, R"({"v":1,"ok":true})");
  EXPECT_EQ(server->handler_failures(), 1u);
  EXPECT_EQ(server->bad_framing(), 0u);
}

struct Keys {
  net::KeyPair server = *net::generate_key_pair();
  net::KeyPair client = *net::generate_key_pair();
  net::KeyPair stranger = *net::generate_key_pair();
};

TEST(CommandLink, CurveRefusesClientsWithoutTheKeyAndCountsThem) {
  const Keys keys;
  net::EmulatorOptions o = loopback_emulator();
  o.commands.curve = net::ServerCurve{keys.server.secret_z85, {keys.client.public_z85}};
  net::RobotEmulator robot(field_map(), o);
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  const Vec2 start = robot.pose().position_mm;
  const telemetry::Command move = telemetry::MoveTo{{1500.0, 1000.0}};

  net::CommandClient plain(client_to(robot.command_endpoint(), 300));
  EXPECT_FALSE(send(plain, move)) << "a client without CURVE gets no reply";
  net::CommandClientOptions wrong = client_to(robot.command_endpoint(), 300);
  wrong.curve = net::ClientCurve{keys.stranger.secret_z85, keys.server.public_z85};
  net::CommandClient stranger(wrong);
  EXPECT_FALSE(send(stranger, move)) << "an unlisted client key gets no reply";
  EXPECT_GE(robot.commands_refused(), 1u);
  EXPECT_EQ(robot.pose().position_mm, start);

  net::CommandClientOptions right = client_to(robot.command_endpoint());
  right.curve = net::ClientCurve{keys.client.secret_z85, keys.server.public_z85};
  net::CommandClient allowed(right);
  const std::optional<telemetry::Reply> r = send(allowed, move);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->ok);
  Pose pose;
  ASSERT_TRUE(wait_until([&] { return at_rest(allowed, pose); }));
  EXPECT_LT(distance(pose.position_mm, {1500.0, 1000.0}), 1.0);
}

}  // namespace
}  // namespace eurosim::test
