#pragma once
/// The viewer side of the command link: a ZeroMQ REQ socket with a reply timeout. A REQ socket that lost
/// its reply is stuck (it may not send again), so on a timeout the client closes it and opens a fresh one
/// (the "lazy pirate" pattern): a robot that restarted is reachable again on the next request. Requests are
/// not resent by default, since move_to is not idempotent. Not thread-safe: one thread sends.
#include <memory>
#include <optional>
#include <string>

#include "net/CurveKeys.h"

namespace eurosim::net {

struct CommandClientOptions {
  std::string endpoint = "tcp://127.0.0.1:5557";
  std::optional<ClientCurve> curve;  ///< needed when the server has CURVE keys
  int timeout_ms = 1000;             ///< per attempt [Limit: > 0]
  int attempts = 1;                  ///< tries per request; > 1 resends after a timeout [Limit: >= 1]
};

struct CommandResult {
  bool ok = false;
  std::string reply;  ///< the server's reply when ok
  std::string error;  ///< e.g. "no reply from tcp://127.0.0.1:5557 within 1000 ms" when not ok
};

class CommandClient {
 public:
  explicit CommandClient(CommandClientOptions options);
  ~CommandClient();
  CommandClient(const CommandClient&) = delete;
  CommandClient& operator=(const CommandClient&) = delete;

  CommandResult request(const std::string& text);
  /// Sockets opened so far (1 + timeouts): for tests of the reconnection.
  int sockets_opened() const { return sockets_opened_; }

 private:
  struct Sockets;
  void open_socket();
  std::optional<std::string> attempt(const std::string& text);

  CommandClientOptions options_;
  std::unique_ptr<Sockets> s_;
  int sockets_opened_ = 0;
};

}  // namespace eurosim::net
