#include "net/TelemetryPublisher.h"

#include <zmq.hpp>

#include "net/Endpoint.h"

namespace eurosim::net {

struct TelemetryPublisher::Sockets {
  zmq::context_t context{1};
  zmq::socket_t pub{context, zmq::socket_type::pub};
};

TelemetryPublisher::TelemetryPublisher(std::unique_ptr<Sockets> s, std::string endpoint)
    : s_(std::move(s)), endpoint_(std::move(endpoint)) {}

TelemetryPublisher::~TelemetryPublisher() = default;

std::unique_ptr<TelemetryPublisher> TelemetryPublisher::bind(const PublisherOptions& options, std::string& error) {
  error = check_bind_endpoint(options.endpoint, options.allow_remote);
  if (!error.empty()) return nullptr;
  auto s = std::make_unique<Sockets>();
  try {
    s->pub.set(zmq::sockopt::linger, 0);  // a stopping robot must not hang on unsent telemetry
    s->pub.set(zmq::sockopt::sndhwm, options.send_hwm);
    s->pub.bind(options.endpoint);
    std::string bound = s->pub.get(zmq::sockopt::last_endpoint);
    return std::unique_ptr<TelemetryPublisher>(new TelemetryPublisher(std::move(s), std::move(bound)));
  } catch (const zmq::error_t& e) {
    error = options.endpoint + ": cannot bind: " + e.what();
    return nullptr;
  }
}

void TelemetryPublisher::send(const telemetry::Frame& frame) {
  // PUB never blocks: at the high-water mark ZeroMQ drops the message for that subscriber.
  s_->pub.send(zmq::buffer(frame.topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
  s_->pub.send(zmq::buffer(frame.payload), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
  s_->pub.send(zmq::buffer(frame.timestamp), zmq::send_flags::dontwait);
  ++sent_;
}

}  // namespace eurosim::net
