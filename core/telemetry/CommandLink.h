#pragma once
/// The MotorController request/reply channel, whatever carries it: net/ implements it over ZeroMQ (a worker
/// thread with a CommandClient), tests with a fake; the workbench's TeleopSession only queues requests and
/// drains what became of them, so the GUI's frame never waits on the network (as FrameSource is for
/// telemetry frames).
#include <cstdint>
#include <string>
#include <vector>

namespace eurosim::telemetry {

/// What became of one request.
struct LinkReply {
  std::int64_t id = 0;    ///< the id it was sent with (CommandLink::send)
  bool answered = false;  ///< false: no reply within the link's timeout (the link then starts afresh)
  std::string text;       ///< the reply as received, when answered (decode_reply checks it)
  std::string error;      ///< why not, when not answered ("no reply from tcp://127.0.0.1:5557 within 500 ms")
};

/// Where MotorController requests go. send() and poll() never block.
class CommandLink {
 public:
  virtual ~CommandLink() = default;
  /// Queues one request (encode_request's text) under `id`; requests go out one at a time, in order.
  virtual void send(std::int64_t id, std::string request) = 0;
  /// Appends what became of the requests since the last call, in the order they were sent.
  virtual void poll(std::vector<LinkReply>& out) = 0;
  /// The endpoint, and " (CURVE)" when the link is encrypted.
  virtual std::string describe() const = 0;
};

}  // namespace eurosim::telemetry
