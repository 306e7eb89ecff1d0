// A hostile publisher: thousands of malformed, oversized, out-of-range and badly framed messages mixed with
// valid ones. The subscriber keeps running, every valid message arrives, and its memory stays bounded.
#include <gtest/gtest.h>

#include <atomic>

#include <zmq.hpp>

#include "tests/net/NetTestUtil.h"
#include "net/TelemetrySubscriber.h"
#include "core/telemetry/LiveState.h"

namespace eurosim::test {
namespace {

void send_parts(zmq::socket_t& pub, const std::vector<std::string>& parts) {
  for (std::size_t i = 0; i < parts.size(); ++i)
    pub.send(zmq::buffer(parts[i]), i + 1 < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
}

/// Message `i` of the flood: every 4th is valid, the others cycle through the ways to be wrong.
std::vector<std::string> hostile(int i, bool& valid) {
  valid = i % 4 == 0;
  const std::string ts = std::to_string(1000 + i);
  if (valid) {
    const telemetry::Frame f = telemetry::encode(telemetry::PoseMsg{"main", {{1000.0 + i % 100, 500.0}, 0.5}, true}, 1000 + i);
    return {f.topic, f.payload, f.timestamp};
  }
  switch (i % 11) {
    case 0: return {"pose", std::string(telemetry::kMaxPayloadBytes + 100, ' ') + "{}", ts};  // oversized, in the slack
    case 1: return {"pose", "{\"v\":1,\"robot\":\"main\",\"x_mm\":1e9,\"y_mm\":0,\"theta_rad\":0}", ts};
    case 2: return {"pose", "{\"v\":1,\"robot\":\"main\",\"x_mm\":1e400,\"y_mm\":0,\"theta_rad\":0}", ts};
    case 3: return {"pose", "{\"v\":1,\"robot\":\"main\",\"x_mm\":\"abc\"", ts};
    case 4: return {"nonsense", "{\"v\":1}", ts};
    case 5: return {"pose", "{\"v\":2,\"robot\":\"main\",\"x_mm\":1,\"y_mm\":1,\"theta_rad\":0}", ts};
    case 6: return {"pose", "{\"v\":1,\"robot\":\"main\",\"x_mm\":1,\"y_mm\":1,\"theta_rad\":0}", "not a time"};
    case 7: return {"pose"};                                                           // 1 part
    case 8: return {"a", "b", "c", "d", "e"};                                          // 5 parts
    case 9: return {std::string("\xff\xfe\0\x01", 4), std::string(300, '\x80'), ts};  // binary garbage
    default: return {"sensors", "[1,2,3]", ts};
  }
}

TEST(HostilePublisher, FloodOfBadMessagesNeitherStopsNorLosesTheValidOnes) {
  zmq::context_t context{1};
  zmq::socket_t pub{context, zmq::socket_type::pub};
  pub.set(zmq::sockopt::linger, 0);
  pub.set(zmq::sockopt::sndhwm, 100000);
  pub.bind(kAnyLoopbackPort);
  net::SubscriberOptions o;
  o.endpoint = pub.get(zmq::sockopt::last_endpoint);
  o.queue_capacity = 1024;
  std::string error;
  auto sub = net::TelemetrySubscriber::start(o, error);
  ASSERT_NE(sub, nullptr) << error;

  // The consumer: a separate thread draining into a LiveState, as the live view does.
  telemetry::LiveState state;
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> applied{0};
  std::thread consumer([&] {
    std::vector<net::ReceivedFrame> frames;
    while (!done) {
      frames.clear();
      sub->drain(frames);
      for (const auto& f : frames)
        state.apply(f.received_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field_map().field));
      applied += frames.size();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  // Slow joiner: probe until the subscription is in place. Probes sent before it are lost, so the count
  // starts from what arrived once the last probe had time to land.
  bool ignored = false;
  ASSERT_TRUE(wait_until([&] {
    send_parts(pub, hostile(0, ignored));
    return sub->counters().received > 0;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::uint64_t probes = sub->counters().received;

  // The flood, in batches small enough for the subscriber's queue: PUB/SUB has no flow control, so a
  // sender far faster than its reader loses messages by design (that is what `dropped` counts).
  constexpr int kMessages = 12000;
  constexpr int kBatch = 400;
  std::uint64_t valid_sent = probes;
  std::uint64_t framed_sent = probes;
  std::uint64_t badly_framed = 0;
  for (int start = 0; start < kMessages; start += kBatch) {
    for (int i = start; i < start + kBatch; ++i) {
      bool valid = false;
      const std::vector<std::string> parts = hostile(i, valid);
      valid_sent += valid;
      (parts.size() == 3 ? framed_sent : badly_framed) += 1;
      send_parts(pub, parts);
    }
    ASSERT_TRUE(wait_until([&] {
      const net::SubscriberCounters c = sub->counters();
      return c.received == framed_sent && c.bad_framing == badly_framed && applied == framed_sent;
    })) << "batch at " << start;
  }
  done = true;
  consumer.join();
  const net::SubscriberCounters c = sub->counters();
  EXPECT_EQ(c.dropped, 0u);
  EXPECT_LE(c.queue_high_water, o.queue_capacity);
  EXPECT_EQ(state.counters().valid, valid_sent);
  EXPECT_EQ(state.counters().invalid, framed_sent - valid_sent);
  EXPECT_GT(state.counters().invalid_by_problem[static_cast<int>(telemetry::Problem::Oversized)], 0u);
  EXPECT_GT(state.counters().version_mismatches, 0u);
  ASSERT_NE(state.robot("main"), nullptr);
  EXPECT_LE(state.robot("main")->history.size(), state.config().history_length);

  // A part beyond ZMQ_MAXMSGSIZE makes ZeroMQ drop the connection; it reconnects and valid messages flow again.
  send_parts(pub, {"pose", std::string(telemetry::kMaxPayloadBytes + net::kSizeSlackBytes + 1000, 'x'), "1"});
  const std::uint64_t received_before = sub->counters().received;
  ASSERT_TRUE(wait_until([&] {
    send_parts(pub, hostile(0, ignored));
    return sub->counters().received > received_before;
  }));
  EXPECT_GE(sub->counters().disconnects, 1u);
  sub->stop();
}

}  // namespace
}  // namespace eurosim::test
