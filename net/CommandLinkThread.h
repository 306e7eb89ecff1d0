#pragma once
/// The workbench's command link over ZeroMQ: a CommandClient on a worker thread behind
/// telemetry::CommandLink, so the GUI's frame only queues requests and drains replies (the worker waits on
/// the network, one request at a time, each bounded by the client's reply timeout).
#include <memory>
#include <string>

#include "core/telemetry/CommandLink.h"
#include "net/CommandClient.h"

namespace eurosim::net {

/// Opens the link to a MotorController at `options.endpoint` (with CURVE when `options.curve` is set);
/// nullptr with `error` when the endpoint is unusable ("tcp://x: Invalid argument"). Nothing is sent yet.
std::unique_ptr<telemetry::CommandLink> connect_command_link(const CommandClientOptions& options, std::string& error);

}  // namespace eurosim::net
