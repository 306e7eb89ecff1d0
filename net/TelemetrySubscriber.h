#pragma once
/// The viewer side of the telemetry link: a ZeroMQ SUB socket on its own thread that connects to a robot,
/// subscribes to every topic and hands each received frame, stamped with its receive time, to a bounded
/// queue. Frames are not decoded here (telemetry::decode runs on the consumer's side, which counts the
/// problems); the thread only enforces the transport limits:
///   - ZMQ_MAXMSGSIZE = kMaxPayloadBytes + kSizeSlackBytes: payloads a little over the protocol limit still
///     arrive (and are rejected as Oversized by decode); a part beyond that makes ZeroMQ drop the connection
///     (as a protocol error, which ZeroMQ never retries), so the thread watches disconnections and reconnects;
///   - ZMQ_RCVHWM bounds ZeroMQ's own buffering; the FrameQueue bounds ours (overflow counted as dropped);
///   - messages with other than 3 parts are counted as bad framing and discarded.
/// ZeroMQ reconnects on its own after the publisher restarts; stop() returns within one poll period.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "net/FrameQueue.h"
#include "core/telemetry/Telemetry.h"

namespace eurosim::net {

inline constexpr std::size_t kSizeSlackBytes = 16 * 1024;

/// Wall-clock seconds since the Unix epoch: the receive stamp, comparable with a sender on the same machine
/// (or a clock-synchronised one) for latency. [Units: s]
double wall_clock_s();

struct ReceivedFrame {
  telemetry::Frame frame;
  double received_s = 0.0;  ///< wall_clock_s() when the last part arrived
};

struct SubscriberOptions {
  std::string endpoint = "tcp://127.0.0.1:5556";
  std::size_t queue_capacity = 4096;          ///< frames waiting for the consumer [Limit: > 0]
  int receive_hwm = 10000;                    ///< ZeroMQ's receive queue [Limit: > 0] [Units: messages]
  int reconnect_interval_ms = 100;            ///< first retry after a lost connection
  int reconnect_interval_max_ms = 1000;       ///< back-off limit of the retries
  int poll_ms = 20;                           ///< how often the thread checks for stop() [Units: ms]
};

struct SubscriberCounters {
  std::uint64_t received = 0;     ///< 3-part messages taken off the socket (queued or dropped)
  std::uint64_t dropped = 0;      ///< lost because the queue was full
  std::uint64_t bad_framing = 0;  ///< messages with other than 3 parts
  std::size_t queue_high_water = 0;
  std::uint64_t disconnects = 0;  ///< connections lost (publisher gone, or a message over the size limit)
};

class TelemetrySubscriber {
 public:
  /// Connects and starts the thread; nullptr with `error` set when the endpoint is unusable.
  static std::unique_ptr<TelemetrySubscriber> start(const SubscriberOptions& options, std::string& error);
  ~TelemetrySubscriber();
  TelemetrySubscriber(const TelemetrySubscriber&) = delete;
  TelemetrySubscriber& operator=(const TelemetrySubscriber&) = delete;

  /// Moves waiting frames to the end of `out` (oldest first); never blocks on the socket.
  std::size_t drain(std::vector<ReceivedFrame>& out, std::size_t max = SIZE_MAX) { return queue_.drain(out, max); }
  SubscriberCounters counters() const;
  /// Stops and joins the thread (idempotent).
  void stop();

 private:
  struct Sockets;
  TelemetrySubscriber(std::unique_ptr<Sockets> s, const SubscriberOptions& options);
  void run();
  /// Takes one message off the socket; false when none was waiting.
  bool receive_one();
  void reconnect();

  std::unique_ptr<Sockets> s_;
  FrameQueue<ReceivedFrame> queue_;
  int poll_ms_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> bad_framing_{0};
  std::atomic<std::uint64_t> disconnects_{0};
  std::thread thread_;
};

}  // namespace eurosim::net
