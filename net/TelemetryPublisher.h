#pragma once
/// The robot side of the telemetry link: a ZeroMQ PUB socket that binds and sends telemetry::Frame values
/// as 3-part messages `[topic][payload][timestamp]`. Not thread-safe: one thread sends.
#include <cstdint>
#include <memory>
#include <string>

#include "core/telemetry/Telemetry.h"

namespace eurosim::net {

struct PublisherOptions {
  std::string endpoint = "tcp://127.0.0.1:5556";  ///< tcp://127.0.0.1:* lets the OS choose the port
  bool allow_remote = false;                      ///< needed to bind anything but loopback (Endpoint.h)
  int send_hwm = 1000;                            ///< messages queued per subscriber before ZeroMQ drops [Limit: > 0]
};

class TelemetryPublisher {
 public:
  /// Binds the socket; nullptr with `error` set (naming the endpoint) when it cannot.
  static std::unique_ptr<TelemetryPublisher> bind(const PublisherOptions& options, std::string& error);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Sends one frame without blocking (a slow subscriber loses messages, the robot never waits).
  void send(const telemetry::Frame& frame);
  /// The endpoint actually bound (with the OS-chosen port when the port was `*`).
  const std::string& endpoint() const { return endpoint_; }
  std::uint64_t sent() const { return sent_; }

 private:
  struct Sockets;
  explicit TelemetryPublisher(std::unique_ptr<Sockets> s, std::string endpoint);
  std::unique_ptr<Sockets> s_;
  std::string endpoint_;
  std::uint64_t sent_ = 0;
};

}  // namespace eurosim::net
