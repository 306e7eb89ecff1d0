#include "net/LiveSource.h"

#include "net/TelemetrySubscriber.h"

namespace eurosim::net {
namespace {

class SubscriberSource final : public telemetry::FrameSource {
 public:
  SubscriberSource(std::unique_ptr<TelemetrySubscriber> sub, std::string endpoint)
      : sub_(std::move(sub)), endpoint_(std::move(endpoint)) {}

  void poll(std::vector<telemetry::RecordedFrame>& out) override {
    received_.clear();
    sub_->drain(received_);
    for (ReceivedFrame& f : received_) out.push_back({f.received_s, std::move(f.frame)});
  }
  std::uint64_t dropped() const override { return sub_->counters().dropped; }
  std::uint64_t bad_framing() const override { return sub_->counters().bad_framing; }
  std::string describe() const override { return endpoint_; }

 private:
  std::unique_ptr<TelemetrySubscriber> sub_;
  std::string endpoint_;
  std::vector<ReceivedFrame> received_;
};

}  // namespace

std::unique_ptr<telemetry::FrameSource> connect_live(const std::string& endpoint, std::string& error) {
  SubscriberOptions o;
  o.endpoint = endpoint;
  std::unique_ptr<TelemetrySubscriber> sub = TelemetrySubscriber::start(o, error);
  if (!sub) return nullptr;
  return std::make_unique<SubscriberSource>(std::move(sub), endpoint);
}

}  // namespace eurosim::net
