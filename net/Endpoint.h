#pragma once
/// Endpoint rules shared by every socket EuroSim binds: loopback unless remote access is asked for.
#include <string>

namespace eurosim::net {

/// Empty when `endpoint` may be bound, otherwise why not. Accepted without `allow_remote`: tcp://127.0.0.1:PORT,
/// tcp://localhost:PORT (PORT may be `*`, the OS picks one), inproc:// and ipc://. Anything else (0.0.0.0, `*`,
/// a LAN address, an interface name) needs `allow_remote`, so a robot is never exposed by accident.
std::string check_bind_endpoint(const std::string& endpoint, bool allow_remote);

}  // namespace eurosim::net
