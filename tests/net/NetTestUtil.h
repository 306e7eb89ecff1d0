#pragma once
// Helpers shared by the network tests: the default map, waiting with a generous upper bound, requests.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "net/CommandClient.h"
#include "net/RobotEmulator.h"
#include "core/telemetry/Commands.h"
#include "core/world/MapFile.h"

namespace eurosim::test {

inline constexpr const char* kAnyLoopbackPort = "tcp://127.0.0.1:*";

inline const Map& field_map() {
  static const Map map = *load_map_file(std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json").map;
  return map;
}

/// Polls `done` every 10 ms; false when `limit_s` passed first (an upper bound against hangs, not a speed check).
inline bool wait_until(const std::function<bool()>& done, double limit_s = 20.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// An emulator on OS-chosen loopback ports.
inline net::EmulatorOptions loopback_emulator(double rate_hz = 50.0) {
  net::EmulatorOptions o;
  o.telemetry.endpoint = kAnyLoopbackPort;
  o.commands.endpoint = kAnyLoopbackPort;
  o.rate_hz = rate_hz;
  return o;
}

/// Sends `command`; the decoded reply, or nullopt when no reply came.
inline std::optional<telemetry::Reply> send(net::CommandClient& client, const telemetry::Command& command) {
  const net::CommandResult r = client.request(telemetry::encode_request({std::nullopt, command}));
  if (!r.ok) return std::nullopt;
  telemetry::DecodedReply d = telemetry::decode_reply(r.reply, field_map().field);
  EXPECT_TRUE(d.reply.has_value()) << d.error;
  return d.reply;
}

inline net::CommandClientOptions client_to(const std::string& endpoint, int timeout_ms = 5000) {
  net::CommandClientOptions o;
  o.endpoint = endpoint;
  o.timeout_ms = timeout_ms;
  return o;
}

}  // namespace eurosim::test
