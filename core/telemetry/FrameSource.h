#pragma once
/// A stream of received telemetry frames, whatever carries them: net/ implements it over ZeroMQ, tests with
/// a fake, and the workbench's live view only drains it, so no model code touches a socket.
#include <cstdint>
#include <string>
#include <vector>

#include "core/telemetry/Recording.h"

namespace eurosim::telemetry {

/// Where live frames come from. poll() never blocks.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Appends the frames received since the last call, with their receive times (seconds on the caller's
  /// clock, the same one passed to LiveView::update).
  virtual void poll(std::vector<RecordedFrame>& out) = 0;
  /// Frames lost before they could be queued, in total so far.
  virtual std::uint64_t dropped() const { return 0; }
  /// Messages discarded for their number of frames (not exactly 3), in total so far.
  virtual std::uint64_t bad_framing() const { return 0; }
  virtual std::string describe() const = 0;
};

}  // namespace eurosim::telemetry
