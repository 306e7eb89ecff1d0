#pragma once
/// The robot side of the command link: a ZeroMQ REP socket on its own thread that passes each request (one
/// JSON text) to a handler and sends back the handler's reply. With CURVE settings the socket is a CURVE
/// server and a ZAP handler (a second small thread, RFC 27) accepts only the listed client public keys;
/// every refused handshake is counted. Clients without CURVE at all fail the handshake before ZAP is asked
/// and are not counted (ZeroMQ gives no authentication request for them), but they cannot send anything.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "net/CurveKeys.h"

namespace eurosim::net {


struct CommandServerOptions {
  std::string endpoint = "tcp://127.0.0.1:5557";
  bool allow_remote = false;            ///< needed to bind anything but loopback (Endpoint.h)
  std::optional<ServerCurve> curve;     ///< none: plain (loopback development only)
  int poll_ms = 20;                     ///< how often the threads check for stop() [Units: ms]
  // Requests over telemetry::kMaxCommandBytes + kSizeSlackBytes make ZeroMQ drop the client connection;
  // smaller oversized ones reach decode_request, which rejects them with a reply.
};

/// Turns one request (one frame) into its reply. Runs on the server thread; should not throw (an exception is
/// caught, counted and answered with ok false).
using CommandHandler = std::function<std::string(const std::string& request)>;

class CommandServer {
 public:
  /// Binds and starts serving; nullptr with `error` set when it cannot.
  static std::unique_ptr<CommandServer> start(const CommandServerOptions& options, CommandHandler handler,
                                              std::string& error);
  ~CommandServer();
  CommandServer(const CommandServer&) = delete;
  CommandServer& operator=(const CommandServer&) = delete;

  void stop();
  /// The endpoint actually bound (with the OS-chosen port when the port was `*`).
  const std::string& endpoint() const { return endpoint_; }
  std::uint64_t served() const { return served_; }
  /// CURVE handshakes refused by the ZAP handler (unknown client key).
  std::uint64_t refused() const { return refused_; }
  std::uint64_t accepted() const { return accepted_; }
  /// Requests that were not exactly one frame (answered with ok false, not passed to the handler).
  std::uint64_t bad_framing() const { return bad_framing_; }
  /// Requests whose handler threw (answered with ok false; the server keeps serving).
  std::uint64_t handler_failures() const { return handler_failures_; }

 private:
  struct Sockets;
  CommandServer(std::unique_ptr<Sockets> s, CommandHandler handler, const CommandServerOptions& options);
  void serve();
  std::string answer(const std::string& request);
  void authenticate();

  std::unique_ptr<Sockets> s_;
  CommandHandler handler_;
  std::optional<ServerCurve> curve_;
  std::string endpoint_;
  int poll_ms_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<std::uint64_t> refused_{0};
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> bad_framing_{0};
  std::atomic<std::uint64_t> handler_failures_{0};
  std::thread server_thread_;
  std::thread zap_thread_;
};

}  // namespace eurosim::net
