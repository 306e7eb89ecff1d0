// The telemetry link end to end on loopback: emulator → PUB → SUB thread → queue → decode.
#include <gtest/gtest.h>

#include <map>

#include "tests/net/NetTestUtil.h"
#include "net/TelemetryPublisher.h"
#include "net/TelemetrySubscriber.h"
#include "core/telemetry/LiveState.h"

namespace eurosim::test {
namespace {

std::unique_ptr<net::TelemetrySubscriber> subscribe(const std::string& endpoint) {
  net::SubscriberOptions o;
  o.endpoint = endpoint;
  std::string error;
  auto sub = net::TelemetrySubscriber::start(o, error);
  EXPECT_NE(sub, nullptr) << error;
  return sub;
}

/// Decoded pose messages of `robot` among `frames`, by sender timestamp.
std::map<double, Pose> poses_of(const std::vector<net::ReceivedFrame>& frames, const std::string& robot) {
  std::map<double, Pose> out;
  for (const net::ReceivedFrame& f : frames) {
    const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field_map().field);
    EXPECT_EQ(d.problem, telemetry::Problem::None) << d.error;
    if (const auto* p = d.message ? std::get_if<telemetry::PoseMsg>(&*d.message) : nullptr; p && p->robot == robot)
      out[d.timestamp_s] = p->pose;
  }
  return out;
}

TEST(TelemetryLink, FiftyHertzForTenSecondsArrivesAndMatchesTheRobotsOwnLog) {
  net::EmulatorOptions o = loopback_emulator(50.0);
  o.keep_log = true;
  net::RobotEmulator robot(field_map(), o);
  std::string error;
  ASSERT_TRUE(robot.start(error)) << error;
  auto sub = subscribe(robot.telemetry_endpoint());
  std::vector<net::ReceivedFrame> frames;
  // The first messages go out before the subscription is in place (ZeroMQ's "slow joiner"): count from the
  // first one that arrives.
  ASSERT_TRUE(wait_until([&] { return sub->drain(frames) > 0 || !frames.empty(); }));
  net::CommandClient client(client_to(robot.command_endpoint()));
  ASSERT_TRUE(send(client, telemetry::MoveTo{{1500.0, 1000.0}}));  // the poses change during the run
  ASSERT_TRUE(send(client, telemetry::MoveTo{{2200.0, 600.0}}));
  std::this_thread::sleep_for(std::chrono::seconds(10));
  robot.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sub->drain(frames);
  sub->stop();

  const std::map<double, Pose> received = poses_of(frames, field_map().robots[0].name);
  ASSERT_FALSE(received.empty());
  const std::vector<net::TruePose> log = robot.true_log();
  std::size_t published_since_first = 0;
  std::size_t matched = 0;
  for (const net::TruePose& p : log) {
    if (p.t_s < received.begin()->first) continue;
    ++published_since_first;
    const auto it = received.find(p.t_s);  // timestamps round-trip exactly (shortest decimal form)
    if (it == received.end()) continue;
    ++matched;
    EXPECT_NEAR(distance(it->second.position_mm, p.pose.position_mm), 0.0, 1e-6);
    EXPECT_NEAR(it->second.theta_rad, p.pose.theta_rad, 1e-9);
  }
  EXPECT_GE(published_since_first, 400u);  // about 500 in 10 s; loose so a loaded machine passes
  EXPECT_EQ(matched, received.size()) << "every received pose is one the robot logged";
  EXPECT_GE(static_cast<double>(matched), 0.95 * static_cast<double>(published_since_first));
  EXPECT_EQ(sub->counters().dropped, 0u);
  EXPECT_GT(distance(log.back().pose.position_mm, log.front().pose.position_mm), 500.0);
}

TEST(TelemetryLink, PublisherRestartShowsAGapThenResumesByItself) {
  std::string error;
  auto robot = std::make_unique<net::RobotEmulator>(field_map(), loopback_emulator(50.0));
  ASSERT_TRUE(robot->start(error)) << error;
  const std::string endpoint = robot->telemetry_endpoint();  // the restart binds the same port
  auto sub = subscribe(endpoint);
  telemetry::LiveConfig config;
  config.stale_after_s = 0.2;
  config.lost_after_s = 0.6;
  telemetry::LiveState state(config);
  std::vector<net::ReceivedFrame> frames;
  const auto pump = [&] {
    frames.clear();
    sub->drain(frames);
    for (const auto& f : frames)
      state.apply(f.received_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field_map().field));
    return state.status(net::wall_clock_s());
  };
  ASSERT_TRUE(wait_until([&] { return pump() == telemetry::LinkStatus::Connected; }));
  const std::uint64_t before = state.counters().valid;

  robot->stop();
  robot.reset();
  ASSERT_TRUE(wait_until([&] { return pump() == telemetry::LinkStatus::Disconnected; }));
  EXPECT_GT(state.age_s(net::wall_clock_s()).value_or(0.0), config.lost_after_s);

  net::EmulatorOptions again = loopback_emulator(50.0);
  again.telemetry.endpoint = endpoint;
  robot = std::make_unique<net::RobotEmulator>(field_map(), again);
  ASSERT_TRUE(robot->start(error)) << error;
  ASSERT_TRUE(wait_until([&] { return pump() == telemetry::LinkStatus::Connected; }));
  EXPECT_GT(state.counters().valid, before);
  EXPECT_EQ(state.counters().invalid, 0u);
  const auto t0 = std::chrono::steady_clock::now();
  sub->stop();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));  // a hang bound, not a speed check
}

TEST(TelemetryLink, APublisherWaitsForItsFirstSubscriberAndWhatItSendsThenArrives) {
  net::PublisherOptions o;
  o.endpoint = kAnyLoopbackPort;
  std::string error;
  auto pub = net::TelemetryPublisher::bind(o, error);
  ASSERT_NE(pub, nullptr) << error;
  EXPECT_FALSE(pub->wait_for_subscriber(std::chrono::milliseconds(50))) << "nobody has subscribed";
  auto sub = subscribe(pub->endpoint());
  ASSERT_TRUE(pub->wait_for_subscriber(std::chrono::seconds(20)));
  EXPECT_TRUE(pub->wait_for_subscriber(std::chrono::milliseconds(0))) << "once subscribed, always true";
  // The very first frame after the wait arrives: nothing is lost to the slow joiner.
  pub->send(telemetry::encode(telemetry::EventMsg{"main", "state", "first"}, 1.0));
  std::vector<net::ReceivedFrame> frames;
  ASSERT_TRUE(wait_until([&] { return sub->drain(frames) > 0 || !frames.empty(); }));
  EXPECT_EQ(frames.front().frame.topic, "event");
  EXPECT_NE(frames.front().frame.payload.find("\"first\""), std::string::npos);
  sub->stop();
}

}  // namespace
}  // namespace eurosim::test
