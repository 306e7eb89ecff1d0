#pragma once
/// The workbench's live frames from the network: a TelemetrySubscriber behind telemetry::FrameSource, so the
/// GUI's LiveView never touches a socket (the subscriber's thread does, the GUI only drains its queue).
#include <memory>
#include <string>

#include "core/telemetry/FrameSource.h"

namespace eurosim::net {

/// Connects to `endpoint` (a robot's or the emulator's telemetry PUB socket); nullptr with `error` when the
/// endpoint is unusable. Receive times are wall_clock_s(): pass the same clock to LiveView::update.
std::unique_ptr<telemetry::FrameSource> connect_live(const std::string& endpoint, std::string& error);

}  // namespace eurosim::net
