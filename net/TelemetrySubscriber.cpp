#include "net/TelemetrySubscriber.h"

#include <chrono>

#include <zmq.hpp>

namespace eurosim::net {

double wall_clock_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct TelemetrySubscriber::Sockets {
  zmq::context_t context{1};
  zmq::socket_t sub{context, zmq::socket_type::sub};
  zmq::socket_t monitor{context, zmq::socket_type::pair};  // the SUB socket's disconnection events
  std::string endpoint;
};

TelemetrySubscriber::TelemetrySubscriber(std::unique_ptr<Sockets> s, const SubscriberOptions& options)
    : s_(std::move(s)), queue_(options.queue_capacity), poll_ms_(options.poll_ms) {
  thread_ = std::thread([this] { run(); });
}

TelemetrySubscriber::~TelemetrySubscriber() { stop(); }

std::unique_ptr<TelemetrySubscriber> TelemetrySubscriber::start(const SubscriberOptions& options, std::string& error) {
  auto s = std::make_unique<Sockets>();
  try {
    s->sub.set(zmq::sockopt::linger, 0);
    s->sub.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(telemetry::kMaxPayloadBytes + kSizeSlackBytes));
    s->sub.set(zmq::sockopt::rcvhwm, options.receive_hwm);
    s->sub.set(zmq::sockopt::reconnect_ivl, options.reconnect_interval_ms);
    s->sub.set(zmq::sockopt::reconnect_ivl_max, options.reconnect_interval_max_ms);
    s->sub.set(zmq::sockopt::subscribe, "");
    s->sub.connect(options.endpoint);
    s->endpoint = options.endpoint;
    // ZeroMQ reconnects by itself after a lost connection, but not after a protocol error (a part over
    // ZMQ_MAXMSGSIZE, a bad greeting): it then gives the session up for good. The monitor reports every
    // disconnection and the thread reconnects itself, so one hostile message cannot cut the link forever.
    const std::string monitor = "inproc://eurosim-sub-monitor";
    if (zmq_socket_monitor(s->sub.handle(), monitor.c_str(), ZMQ_EVENT_DISCONNECTED) != 0) throw zmq::error_t();
    s->monitor.connect(monitor);
  } catch (const zmq::error_t& e) {
    error = options.endpoint + ": cannot connect: " + e.what();
    return nullptr;
  }
  return std::unique_ptr<TelemetrySubscriber>(new TelemetrySubscriber(std::move(s), options));
}

void TelemetrySubscriber::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

SubscriberCounters TelemetrySubscriber::counters() const {
  return {received_.load(), queue_.dropped(), bad_framing_.load(), queue_.high_water(), disconnects_.load()};
}

void TelemetrySubscriber::run() {
  zmq::pollitem_t items[2] = {{s_->sub.handle(), 0, ZMQ_POLLIN, 0}, {s_->monitor.handle(), 0, ZMQ_POLLIN, 0}};
  while (!stopping_) {
    if (zmq::poll(items, 2, std::chrono::milliseconds(poll_ms_)) <= 0) continue;
    if ((items[1].revents & ZMQ_POLLIN) != 0) reconnect();
    // Drain what is there, but look at the stop flag between messages so a flood cannot delay stop().
    while (!stopping_ && receive_one()) {}
  }
}

void TelemetrySubscriber::reconnect() {
  zmq::message_t event;
  while (s_->monitor.recv(event, zmq::recv_flags::dontwait)) {}  // event id + endpoint parts: only the fact counts
  ++disconnects_;
  // A fresh session: retries every reconnect interval until the publisher is back.
  try {
    s_->sub.disconnect(s_->endpoint);
  } catch (const zmq::error_t&) {
    // ENOENT: ZeroMQ already dropped the endpoint together with the failed session.
  }
  s_->sub.connect(s_->endpoint);
}

bool TelemetrySubscriber::receive_one() {
  // Reads one whole multipart message; only the first three parts are kept, so a message with thousands of
  // parts costs no more memory than a valid one.
  std::string parts[3];
  int count = 0;
  zmq::message_t part;
  do {
    if (!s_->sub.recv(part, zmq::recv_flags::dontwait)) return count > 0;
    if (count < 3) parts[count] = part.to_string();
    ++count;
  } while (part.more());
  if (count != 3) {
    ++bad_framing_;
    return true;
  }
  ++received_;
  queue_.push({{std::move(parts[0]), std::move(parts[1]), std::move(parts[2])}, wall_clock_s()});
  return true;
}

}  // namespace eurosim::net
