// Publish-to-receive latency of one telemetry frame on loopback: through EuroSim's subscriber (SUB thread →
// bounded queue → consumer drain) beside a bare ZeroMQ PUB/SUB loop in the same run. Reported as p50/p99
// counters in microseconds; the target is our p99 within 1.5x of bare ZeroMQ.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "net/TelemetryPublisher.h"
#include "net/TelemetrySubscriber.h"

namespace {

using Clock = std::chrono::steady_clock;

const eurosim::telemetry::Frame kFrame =
    eurosim::telemetry::encode(eurosim::telemetry::PoseMsg{"main", {{1234.5, 678.9}, 1.25}, true}, 12.345);

void report(benchmark::State& state, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
}

void send_frame(zmq::socket_t& pub) {
  pub.send(zmq::buffer(kFrame.topic), zmq::send_flags::sndmore);
  pub.send(zmq::buffer(kFrame.payload), zmq::send_flags::sndmore);
  pub.send(zmq::buffer(kFrame.timestamp), zmq::send_flags::none);
}

void BM_LatencyBareZmq(benchmark::State& state) {
  zmq::context_t context{1};
  zmq::socket_t pub{context, zmq::socket_type::pub};
  zmq::socket_t sub{context, zmq::socket_type::sub};
  pub.bind("tcp://127.0.0.1:*");
  sub.set(zmq::sockopt::subscribe, "");
  sub.connect(pub.get(zmq::sockopt::last_endpoint));
  zmq::message_t part;
  // Wait for the subscription (slow joiner) before measuring.
  while (true) {
    send_frame(pub);
    if (sub.recv(part, zmq::recv_flags::dontwait)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  while (sub.recv(part, zmq::recv_flags::dontwait)) {}
  std::vector<double> us;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    send_frame(pub);
    for (int i = 0; i < 3; ++i) (void)sub.recv(part);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  report(state, us);
}
BENCHMARK(BM_LatencyBareZmq)->Iterations(5000)->Unit(benchmark::kMicrosecond);

void BM_LatencyEuroSimSubscriber(benchmark::State& state) {
  std::string error;
  auto pub = eurosim::net::TelemetryPublisher::bind({"tcp://127.0.0.1:*", false, 1000}, error);
  eurosim::net::SubscriberOptions o;
  o.endpoint = pub->endpoint();
  auto sub = eurosim::net::TelemetrySubscriber::start(o, error);
  std::vector<eurosim::net::ReceivedFrame> frames;
  while (sub->drain(frames) == 0) {
    pub->send(kFrame);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  sub->drain(frames);
  std::vector<double> us;
  for (auto _ : state) {
    frames.clear();
    const auto t0 = Clock::now();
    pub->send(kFrame);
    while (sub->drain(frames) == 0) std::this_thread::yield();  // the consumer polls; it never blocks
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  report(state, us);
}
BENCHMARK(BM_LatencyEuroSimSubscriber)->Iterations(5000)->Unit(benchmark::kMicrosecond);

}  // namespace
