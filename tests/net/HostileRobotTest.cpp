// The hostile-input suite over the network: the real `eurosim robot`, `eurosim live`, `eurosim replay` and
// `eurosim sim --robot` processes against the messages that once ended them (exit 134) or that the spec
// refuses. After every hostile request the robot must still answer get_state; the viewer must print only
// valid JSON lines and count what it refused; a match that never reached its robot must not exit 0.
#include <gtest/gtest.h>

#include <zmq.hpp>

#include "tests/net/ChildProcess.h"
#include "tests/net/NetTestUtil.h"
#include "net/TelemetrySubscriber.h"
#include "core/common/Text.h"
#include "core/telemetry/Recording.h"

namespace eurosim::test {
namespace {

/// A raw REQ socket to the robot: sends any frames, returns the reply (empty after 5 s without one).
class RawClient {
 public:
  explicit RawClient(const std::string& endpoint) : req_(context_, zmq::socket_type::req) {
    req_.set(zmq::sockopt::linger, 0);
    req_.connect(endpoint);
  }
  std::string request(const std::vector<std::string>& frames) {
    for (std::size_t i = 0; i < frames.size(); ++i)
      req_.send(zmq::buffer(frames[i]), i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
    zmq::pollitem_t item{req_.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(5000)) <= 0) return {};
    zmq::message_t reply;
    return req_.recv(reply, zmq::recv_flags::none) ? reply.to_string() : std::string();
  }

 private:
  zmq::context_t context_{1};
  zmq::socket_t req_;
};

struct Hostile {
  const char* what;
  std::vector<std::string> frames;
  const char* error;  ///< the start of the reply's error
};

std::vector<Hostile> hostile_requests() {
  const std::string nested = std::string(100, '[') + std::string(100, ']');
  return {
      {"invalid UTF-8 in the command", {"{\"v\":1,\"cmd\":\"st\xffop\"}"}, "request: invalid JSON: parse error at line 1, column 17: syntax error while parsing value - invalid string: "
       "ill-formed UTF-8 byte; last read: '\"st\\xff'"},
      {"invalid UTF-8 in an actuator name",
       {"{\"v\":1,\"cmd\":\"set_actuator\",\"name\":\"arm\xff\",\"angle_rad\":1}"}, "request: invalid JSON: parse error"},
      {"a NUL in an actuator name", {"{\"v\":1,\"cmd\":\"set_actuator\",\"name\":\"a\\u0000\",\"angle_rad\":1}"},
       "set_actuator: name: a name must not hold control characters, got \"a\\x00\""},
      {"a byte order mark", {"\xEF\xBB\xBF{\"v\":1,\"cmd\":\"stop\"}"}, "request: invalid JSON: byte 0: starts with a UTF-8 byte order mark"},
      {"a repeated key", {"{\"v\":1,\"cmd\":\"stop\",\"cmd\":\"get_state\"}"}, "request: cmd: duplicate key"},
      {"two frames", {"{\"v\":1,\"cmd\":\"stop\"}", "{\"v\":1,\"cmd\":\"stop\"}"},
       "request: expected one frame (one JSON object), got 2"},
      {"an empty frame", {""}, "request: invalid JSON: parse error at line 1, column 1"},
      {"100 levels of nesting", {nested}, "request: invalid JSON: byte 64: nested deeper than 64 levels"},
      {"binary garbage", {std::string("\xff\xfe\x80", 3)}, "request: invalid JSON: parse error"},
      {"a NUL byte after the object", {std::string("{\"v\":1,\"cmd\":\"stop\"}\0{}", 23)},
       "request: invalid JSON: byte 20: a NUL byte (JSON text holds none)"},
      {"a request over 16 KiB", {"{\"v\":1,\"cmd\":\"stop\",\"x\":\"" + std::string(17000, 'x') + "\"}"},
       "request: 17027 bytes is over the limit of 16384"},
  };
}

TEST(HostileRobot, EveryHostileRequestGetsARefusalAndTheRobotKeepsServing) {
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "20"});
  endpoint_in(robot.line());
  const std::string commands = endpoint_in(robot.line());
  ASSERT_FALSE(commands.empty());
  RawClient raw(commands);
  for (const Hostile& h : hostile_requests()) {
    const std::string reply = raw.request(h.frames);
    ASSERT_FALSE(reply.empty()) << h.what << ": no reply (the robot is gone?)";
    EXPECT_TRUE(is_valid_utf8(reply)) << h.what;
    const telemetry::DecodedReply d = telemetry::decode_reply(reply, field_map().field);
    ASSERT_TRUE(d.reply) << h.what << ": " << d.error << "\n" << reply;
    EXPECT_FALSE(d.reply->ok) << h.what;
    EXPECT_EQ(d.reply->error.rfind(h.error, 0), 0u) << h.what << ": " << d.reply->error;
    EXPECT_FALSE(has_control_character(d.reply->error)) << h.what;
    // Still serving.
    const std::string state = raw.request({"{\"v\":1,\"id\":1,\"cmd\":\"get_state\"}"});
    const telemetry::DecodedReply s = telemetry::decode_reply(state, field_map().field);
    ASSERT_TRUE(s.reply && s.reply->state) << h.what << ": after it, get_state answered " << state;
  }
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
  const std::string summary = robot.line();
  EXPECT_NE(summary.find("and 1 requests of other than one frame"), std::string::npos) << summary;
}

TEST(HostileRobot, TheMotionQueueAndTheActuatorsAreBounded) {
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--rate", "20"});
  const std::string telemetry_endpoint = endpoint_in(robot.line());
  const std::string commands = endpoint_in(robot.line());
  net::CommandClient client(client_to(commands));
  // Far targets, so the queue does not drain while we fill it.
  int accepted = 0;
  std::string refusal;
  for (int i = 0; i < telemetry::kMaxMotionQueue + 100; ++i) {
    const auto r = send(client, telemetry::MoveTo{{2900.0 - (i % 2) * 2800.0, 1000.0}});
    ASSERT_TRUE(r) << "no reply to move " << i;
    if (r->ok) ++accepted;
    else refusal = r->error;
  }
  EXPECT_GE(accepted, telemetry::kMaxMotionQueue);      // one or two may have left the queue meanwhile
  EXPECT_LE(accepted, telemetry::kMaxMotionQueue + 2);
  EXPECT_EQ(refusal.rfind("move_to: queue full (1000 moves queued, at most 1000; send stop or wait)", 0), 0u) << refusal;
  const auto state = send(client, telemetry::GetState{});
  ASSERT_TRUE(state && state->state);
  EXPECT_LE(state->state->queue_length, telemetry::kMaxMotionQueue);
  // Its controller telemetry stays valid with a full queue.
  net::SubscriberOptions so;
  so.endpoint = telemetry_endpoint;
  std::string error;
  auto sub = net::TelemetrySubscriber::start(so, error);
  ASSERT_NE(sub, nullptr) << error;
  std::vector<net::ReceivedFrame> frames;
  bool controller_seen = false;
  ASSERT_TRUE(wait_until([&] {
    sub->drain(frames);
    for (const net::ReceivedFrame& f : frames) {
      const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field_map().field);
      EXPECT_TRUE(d.message) << d.error;
      controller_seen = controller_seen || f.frame.topic == "controller";
    }
    frames.clear();
    return controller_seen;
  }));
  sub->stop();
  int names = 0;
  for (std::size_t i = 0; i < telemetry::kMaxActuators + 8; ++i) {
    const auto r = send(client, telemetry::SetActuator{"servo" + std::to_string(i), 0.5});
    ASSERT_TRUE(r);
    if (r->ok) ++names;
    else EXPECT_NE(r->error.find("this robot has at most 32"), std::string::npos) << r->error;
  }
  EXPECT_EQ(names, static_cast<int>(telemetry::kMaxActuators));
  const auto again = send(client, telemetry::SetActuator{"servo0", 1.0});  // a known name still works
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->ok);
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0);
}

void send_parts(zmq::socket_t& pub, const std::vector<std::string>& parts) {
  for (std::size_t i = 0; i < parts.size(); ++i)
    pub.send(zmq::buffer(parts[i]), i + 1 < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
}

TEST(HostileRobot, TheLiveViewerPrintsValidJsonWhateverArrivesAndCountsBadFraming) {
  // XPUB: a PUB socket that hands us the subscription, so that no message is sent before the viewer listens.
  zmq::context_t context{1};
  zmq::socket_t pub{context, zmq::socket_type::xpub};
  pub.set(zmq::sockopt::linger, 0);
  pub.bind(kAnyLoopbackPort);
  const std::string endpoint = pub.get(zmq::sockopt::last_endpoint);
  Child live({"live", "--endpoint", endpoint, "--duration", "4", "--json"});
  zmq::message_t subscription;
  zmq::pollitem_t item{pub.handle(), 0, ZMQ_POLLIN, 0};
  ASSERT_GT(zmq::poll(&item, 1, std::chrono::milliseconds(20000)), 0) << "the viewer never subscribed";
  ASSERT_TRUE(pub.recv(subscription, zmq::recv_flags::none));
  const std::string good = R"({"robot":"main","x_mm":1000,"y_mm":500,"theta_rad":0,"v":1})";
  for (int i = 0; i < 20; ++i) {
    send_parts(pub, {"pose", "{\"robot\":\"m\xff" "ain\",\"v\":1}", "1"});                // bad UTF-8, kept in last_error
    send_parts(pub, {"pose", "\xEF\xBB\xBF" + good, "1"});                              // BOM
    send_parts(pub, {"pose", R"({"robot":"main","robot":"x","x_mm":1,"y_mm":1,"theta_rad":0,"v":1})", "1"});
    send_parts(pub, {"pose", good, "1e300"});                                           // time out of range
    send_parts(pub, {"pose", good});                                                    // 2 frames
    send_parts(pub, {"pose", good, "1", "extra"});                                      // 4 frames
    send_parts(pub, {std::string("\xff\xfe", 2), good, "1"});                           // binary topic
    send_parts(pub, {"pose", good, "1"});                                               // valid
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Then the bad UTF-8 one last, so that it is the last error the summary quotes.
  send_parts(pub, {"pose", "{\"robot\":\"m\xff" "ain\",\"v\":1}", "1"});
  std::vector<std::string> lines;
  for (std::string l = live.line(); !l.empty(); l = live.line()) lines.push_back(l);
  const int code = live.wait();
  EXPECT_TRUE(code == 0 || code == 4) << code;  // alive to the end (it exits 4 if the last valid message is old)
  ASSERT_GE(lines.size(), 2u);
  for (const std::string& l : lines) {
    EXPECT_TRUE(is_valid_utf8(l)) << l;
    EXPECT_TRUE(nlohmann::json::accept(l)) << l;
  }
  const nlohmann::json summary = nlohmann::json::parse(lines.back());
  EXPECT_EQ(summary["valid"].get<int>(), 20);
  EXPECT_EQ(summary["invalid"].get<int>(), 20 * 5 + 1);
  EXPECT_EQ(summary["bad_framing"].get<int>(), 40);
  EXPECT_EQ(summary["last_error"].get<std::string>().rfind("pose: invalid JSON: parse error at line 1, column 12: syntax error while "
                                                            "parsing value - invalid string: ill-formed UTF-8 byte; "
                                                            "last read: '\"m\\xff'", 0),
            0u)
      << summary["last_error"];
}

TEST(HostileRobot, ReplaySummaryOfARecordingWithABinaryTopicIsValidJson) {
  const std::string record = temp_path("binary_topic_record");
  {
    telemetry::RecordingWriter w(record, "test", "now");
    ASSERT_TRUE(w.ok()) << w.error();
    ASSERT_TRUE(w.append(1.0, {std::string("po\xffse", 5), "{}", "1"}));
    ASSERT_TRUE(w.append(2.0, telemetry::encode(telemetry::PoseMsg{"main", {{1000, 500}, 0}}, 2.0)));
  }
  Child replay({"replay", record, "--summary", "--json"});
  std::string text;
  for (std::string l = replay.line(); !l.empty(); l = replay.line()) text += l;
  EXPECT_EQ(replay.wait(), 2);  // it holds an invalid message
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(text)) << text;
  EXPECT_EQ(j["topics"]["po\\xffse"].get<int>(), 1) << text;
  EXPECT_EQ(j["invalid"].get<int>(), 1);
  std::filesystem::remove(record);
}

TEST(HostileRobot, AMatchThatNeverReachedItsRobotExitsThreeAndOneThatLostItFour) {
  // Nobody listens: every request times out, and the match gives up after its connect timeout (2 s) instead
  // of waiting out 60 s of match at 500 ms per unanswered tick (which would exceed the test's timeout).
  Child never({"sim", "--robot", "tcp://127.0.0.1:1", "--duration", "60"});
  EXPECT_EQ(never.wait(), 3);
  // A robot that goes away during the match (it runs for 3 s; the match lasts 6 s). The robot's 3 s must
  // cover the match's start: 1 s did not in the sanitizer build on a loaded machine (the match first reached
  // the robot after it had gone: exit 3). (Each request to a robot that is gone waits 500 ms.)
  Child robot({"robot", "--bind-telemetry", kAnyLoopbackPort, "--bind-commands", kAnyLoopbackPort, "--duration", "3"});
  endpoint_in(robot.line());
  const std::string commands = endpoint_in(robot.line());
  Child lost({"sim", "--robot", commands, "--duration", "6"});
  EXPECT_EQ(robot.wait(), 0);
  EXPECT_EQ(lost.wait(), 4);
}

}  // namespace
}  // namespace eurosim::test
