#pragma once
/// The robot side of the telemetry link: a ZeroMQ publisher that binds and sends telemetry::Frame values
/// as 3-part messages `[topic][payload][timestamp]`. Not thread-safe: one thread sends. The socket is an
/// XPUB (a PUB to subscribers) so that the sender can wait for its first subscriber: a PUB drops whatever
/// it sends before a subscriber's subscription has arrived (ZeroMQ's "slow joiner").
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "core/telemetry/Telemetry.h"

namespace eurosim::net {

struct PublisherOptions {
  std::string endpoint = "tcp://127.0.0.1:5556";  ///< tcp://127.0.0.1:* lets the OS choose the port
  bool allow_remote = false;                      ///< needed to bind anything but loopback (Endpoint.h)
  int send_hwm = 1000;                            ///< messages queued per subscriber before ZeroMQ drops [Limit: > 0]
  /// How long the destructor may still deliver queued messages; 0: a stopping robot drops them at once.
  /// [Units: ms] [Limit: >= 0]
  int linger_ms = 0;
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
  /// Waits until a subscriber has subscribed (to any topic) or `timeout` passed; true when one has (now or
  /// before). Frames sent after it returned true reach that subscriber.
  bool wait_for_subscriber(std::chrono::milliseconds timeout);
  /// The endpoint actually bound (with the OS-chosen port when the port was `*`).
  const std::string& endpoint() const { return endpoint_; }
  std::uint64_t sent() const { return sent_; }

 private:
  struct Sockets;
  explicit TelemetryPublisher(std::unique_ptr<Sockets> s, std::string endpoint);
  void take_subscriptions();
  std::unique_ptr<Sockets> s_;
  std::string endpoint_;
  std::uint64_t sent_ = 0;
  bool subscribed_ = false;
};

}  // namespace eurosim::net
