#include "net/CommandClient.h"

#include <chrono>

#include <zmq.hpp>

namespace eurosim::net {

struct CommandClient::Sockets {
  zmq::context_t context{1};
  std::optional<zmq::socket_t> req;
};

CommandClient::CommandClient(CommandClientOptions options)
    : options_(std::move(options)), s_(std::make_unique<Sockets>()) {
  open_socket();
}

CommandClient::~CommandClient() = default;

void CommandClient::open_socket() {
  s_->req.reset();  // closes the old socket; linger 0 discards its unanswered request
  s_->req.emplace(s_->context, zmq::socket_type::req);
  zmq::socket_t& req = *s_->req;
  req.set(zmq::sockopt::linger, 0);
  if (options_.curve) {
    req.set(zmq::sockopt::curve_serverkey, options_.curve->server_public_z85);
    req.set(zmq::sockopt::curve_publickey, public_of(options_.curve->secret_z85));
    req.set(zmq::sockopt::curve_secretkey, options_.curve->secret_z85);
  }
  req.connect(options_.endpoint);
  ++sockets_opened_;
}

std::optional<std::string> CommandClient::attempt(const std::string& text) {
  zmq::socket_t& req = *s_->req;
  req.send(zmq::buffer(text), zmq::send_flags::dontwait);
  zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, std::chrono::milliseconds(options_.timeout_ms)) > 0) {
    zmq::message_t reply;
    if (req.recv(reply, zmq::recv_flags::dontwait)) return reply.to_string();
  }
  open_socket();
  return std::nullopt;
}

CommandResult CommandClient::request(const std::string& text) {
  for (int i = 0; i < options_.attempts; ++i) {
    if (std::optional<std::string> reply = attempt(text)) return {true, std::move(*reply), {}};
  }
  return {false, {}, "no reply from " + options_.endpoint + " within " + std::to_string(options_.timeout_ms) + " ms"};
}

}  // namespace eurosim::net
