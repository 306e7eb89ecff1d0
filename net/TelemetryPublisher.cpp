#include "net/TelemetryPublisher.h"

#include <zmq.hpp>

#include "net/Endpoint.h"

namespace eurosim::net {

struct TelemetryPublisher::Sockets {
  zmq::context_t context{1};
  zmq::socket_t pub{context, zmq::socket_type::xpub};  // sends as a PUB; subscriptions readable
};

TelemetryPublisher::TelemetryPublisher(std::unique_ptr<Sockets> s, std::string endpoint)
    : s_(std::move(s)), endpoint_(std::move(endpoint)) {}

TelemetryPublisher::~TelemetryPublisher() = default;

std::unique_ptr<TelemetryPublisher> TelemetryPublisher::bind(const PublisherOptions& options, std::string& error) {
  error = check_bind_endpoint(options.endpoint, options.allow_remote);
  if (!error.empty()) return nullptr;
  auto s = std::make_unique<Sockets>();
  try {
    s->pub.set(zmq::sockopt::linger, options.linger_ms);  // by default a stopping robot never hangs on unsent telemetry
    s->pub.set(zmq::sockopt::sndhwm, options.send_hwm);
    s->pub.bind(options.endpoint);
    std::string bound = s->pub.get(zmq::sockopt::last_endpoint);
    return std::unique_ptr<TelemetryPublisher>(new TelemetryPublisher(std::move(s), std::move(bound)));
  } catch (const zmq::error_t& e) {
    error = options.endpoint + ": cannot bind: " + e.what();
    return nullptr;
  }
}

bool TelemetryPublisher::wait_for_subscriber(std::chrono::milliseconds timeout) {
  // An XPUB hands each new subscription over as a message: byte 1 then the topic prefix (0: unsubscribe).
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!subscribed_) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() < 0) return false;
    zmq::pollitem_t item{s_->pub.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, left) <= 0) continue;
    take_subscriptions();
  }
  return true;
}

void TelemetryPublisher::take_subscriptions() {
  zmq::message_t m;
  while (s_->pub.recv(m, zmq::recv_flags::dontwait)) {
    if (m.size() > 0 && static_cast<const unsigned char*>(m.data())[0] == 1) subscribed_ = true;
  }
}

void TelemetryPublisher::send(const telemetry::Frame& frame) {
  take_subscriptions();  // read, so that an XPUB never piles them up (subscribers may send any number)
  // PUB never blocks: at the high-water mark ZeroMQ drops the message for that subscriber.
  s_->pub.send(zmq::buffer(frame.topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
  s_->pub.send(zmq::buffer(frame.payload), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
  s_->pub.send(zmq::buffer(frame.timestamp), zmq::send_flags::dontwait);
  ++sent_;
}

}  // namespace eurosim::net
