#include "net/CommandServer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <vector>

#include <zmq.hpp>

#include "net/Endpoint.h"
#include "net/TelemetrySubscriber.h"
#include "core/common/Text.h"
#include "core/telemetry/Commands.h"

namespace eurosim::net {
namespace {

/// Reads one whole multipart message; false when nothing was waiting. Only the first kKeptParts parts are
/// kept, so a message of a million parts costs no more memory than a valid one; `count` gets them all.
bool recv_all(zmq::socket_t& socket, std::vector<std::string>& parts, std::size_t& count) {
  constexpr std::size_t kKeptParts = 8;
  parts.clear();
  count = 0;
  zmq::message_t part;
  do {
    if (!socket.recv(part, zmq::recv_flags::dontwait)) return count > 0;
    if (parts.size() < kKeptParts) parts.push_back(part.to_string());
    ++count;
  } while (part.more());
  return true;
}

std::string z85_of(const std::string& raw32) {
  char text[kZ85KeyChars + 1];
  if (raw32.size() != 32 || zmq_z85_encode(text, reinterpret_cast<const std::uint8_t*>(raw32.data()), 32) == nullptr)
    return {};
  return text;
}

bool wait_readable(zmq::socket_t& socket, int ms) {
  zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
  return zmq::poll(&item, 1, std::chrono::milliseconds(ms)) > 0;
}

}  // namespace

struct CommandServer::Sockets {
  zmq::context_t context{1};
  zmq::socket_t rep{context, zmq::socket_type::rep};
  zmq::socket_t zap{context, zmq::socket_type::rep};
};

CommandServer::CommandServer(std::unique_ptr<Sockets> s, CommandHandler handler, const CommandServerOptions& options)
    : s_(std::move(s)), handler_(std::move(handler)), curve_(options.curve), poll_ms_(options.poll_ms) {
  endpoint_ = s_->rep.get(zmq::sockopt::last_endpoint);
  if (curve_) zap_thread_ = std::thread([this] { authenticate(); });
  server_thread_ = std::thread([this] { serve(); });
}

CommandServer::~CommandServer() { stop(); }

std::unique_ptr<CommandServer> CommandServer::start(const CommandServerOptions& options, CommandHandler handler,
                                                    std::string& error) {
  error = check_bind_endpoint(options.endpoint, options.allow_remote);
  if (!error.empty()) return nullptr;
  auto s = std::make_unique<Sockets>();
  try {
    s->rep.set(zmq::sockopt::linger, 0);
    s->rep.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(telemetry::kMaxCommandBytes + kSizeSlackBytes));
    if (options.curve) {
      // The ZAP endpoint must exist before the first handshake, so it is bound before the server socket.
      s->zap.set(zmq::sockopt::linger, 0);
      s->zap.bind("inproc://zeromq.zap.01");
      s->rep.set(zmq::sockopt::curve_server, true);
      s->rep.set(zmq::sockopt::curve_secretkey, options.curve->secret_z85);
      s->rep.set(zmq::sockopt::zap_domain, "eurosim");
    }
    s->rep.bind(options.endpoint);
  } catch (const zmq::error_t& e) {
    error = options.endpoint + ": cannot bind: " + e.what();
    return nullptr;
  }
  return std::unique_ptr<CommandServer>(new CommandServer(std::move(s), std::move(handler), options));
}

void CommandServer::stop() {
  stopping_ = true;
  if (server_thread_.joinable()) server_thread_.join();
  if (zap_thread_.joinable()) zap_thread_.join();
}

void CommandServer::serve() {
  std::vector<std::string> parts;
  std::size_t count = 0;
  while (!stopping_) {
    if (!wait_readable(s_->rep, poll_ms_) || !recv_all(s_->rep, parts, count)) continue;
    // REP must answer every request before it can take the next. A request is exactly one frame: anything
    // else is answered with a refusal and counted, and is not passed to the handler.
    std::string reply;
    if (count != 1) {
      ++bad_framing_;
      reply = telemetry::bad_framing_reply(count);
    } else {
      reply = answer(parts.front());
    }
    try {
      s_->rep.send(zmq::buffer(reply), zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {
      // The client went away before its reply: nothing to answer, keep serving.
    }
    ++served_;
  }
}

std::string CommandServer::answer(const std::string& request) {
  // The handler must not throw; if it does anyway, the robot keeps serving (an exception escaping this
  // thread would end the process).
  try {
    return handler_(request);
  } catch (const std::exception& e) {
    ++handler_failures_;
    telemetry::Reply r;
    r.ok = false;
    r.error = "request: the robot could not handle it (" + printable(e.what(), 256) + ")";
    return telemetry::encode_reply(r);
  } catch (...) {
    ++handler_failures_;
    telemetry::Reply r;
    r.ok = false;
    r.error = "request: the robot could not handle it";
    return telemetry::encode_reply(r);
  }
}

void CommandServer::authenticate() {
  // ZAP request (RFC 27): version, request id, domain, address, routing id, mechanism, credentials...
  std::vector<std::string> req;
  std::size_t count = 0;
  while (!stopping_) {
    if (!wait_readable(s_->zap, poll_ms_) || !recv_all(s_->zap, req, count) || req.size() < 6) continue;
    const auto& allowed = curve_->allowed_client_public_z85;
    const bool ok = req[5] == "CURVE" && req.size() >= 7 &&
                    std::find(allowed.begin(), allowed.end(), z85_of(req[6])) != allowed.end();
    ++(ok ? accepted_ : refused_);
    const std::array<std::string, 6> reply{"1.0", req[1], ok ? "200" : "400", ok ? "OK" : "client key not allowed",
                                           ok ? z85_of(req[6]) : "", ""};
    for (std::size_t i = 0; i < reply.size(); ++i)
      s_->zap.send(zmq::buffer(reply[i]), i + 1 < reply.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  }
}

}  // namespace eurosim::net
