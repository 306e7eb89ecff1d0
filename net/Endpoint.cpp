#include "net/Endpoint.h"

namespace eurosim::net {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string check_bind_endpoint(const std::string& endpoint, bool allow_remote) {
  if (starts_with(endpoint, "inproc://") || starts_with(endpoint, "ipc://")) return {};
  if (!starts_with(endpoint, "tcp://")) return endpoint + ": expected tcp://HOST:PORT, inproc://NAME or ipc://PATH";
  const std::string rest = endpoint.substr(6);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon + 1 == rest.size()) return endpoint + ": expected a port after the host";
  const std::string host = rest.substr(0, colon);
  if (host == "127.0.0.1" || host == "localhost" || allow_remote) return {};
  return endpoint + ": binds a non-loopback address; pass --allow-remote to expose it beyond this machine";
}

}  // namespace eurosim::net
