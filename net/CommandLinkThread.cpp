#include "net/CommandLinkThread.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>

#include <zmq.hpp>

namespace eurosim::net {
namespace {

/// What the GUI thread and the worker share.
struct Mailbox {
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::pair<std::int64_t, std::string>> outbox;
  std::vector<telemetry::LinkReply> inbox;
  bool busy = false;      ///< the worker is waiting on a reply
  bool stopping = false;
};

void work(std::shared_ptr<Mailbox> box, std::unique_ptr<CommandClient> client) {
  std::unique_lock<std::mutex> lock(box->mutex);
  for (;;) {
    box->wake.wait(lock, [&] { return box->stopping || !box->outbox.empty(); });
    // Stopping: what is still queued goes out first (a last stop must reach the robot), then the worker ends.
    if (box->outbox.empty()) return;
    std::pair<std::int64_t, std::string> next = std::move(box->outbox.front());
    box->outbox.pop_front();
    box->busy = true;
    lock.unlock();
    CommandResult r = client->request(next.second);
    lock.lock();
    box->busy = false;
    box->inbox.push_back({next.first, r.ok, std::move(r.reply), std::move(r.error)});
  }
}

class ThreadLink final : public telemetry::CommandLink {
 public:
  ThreadLink(std::unique_ptr<CommandClient> client, std::string description)
      : box_(std::make_shared<Mailbox>()), description_(std::move(description)),
        worker_(work, box_, std::move(client)) {}

  ~ThreadLink() override {
    bool idle = false;
    {
      std::lock_guard<std::mutex> lock(box_->mutex);
      box_->stopping = true;
      idle = !box_->busy && box_->outbox.empty();
    }
    box_->wake.notify_one();
    // A worker waiting on a silent robot would hold the window for up to its reply timeout: it is left to
    // finish on its own (it owns the client and shares the mailbox).
    if (idle) worker_.join();
    else worker_.detach();
  }

  void send(std::int64_t id, std::string request) override {
    {
      std::lock_guard<std::mutex> lock(box_->mutex);
      box_->outbox.emplace_back(id, std::move(request));
    }
    box_->wake.notify_one();
  }

  void poll(std::vector<telemetry::LinkReply>& out) override {
    std::lock_guard<std::mutex> lock(box_->mutex);
    for (telemetry::LinkReply& r : box_->inbox) out.push_back(std::move(r));
    box_->inbox.clear();
  }

  std::string describe() const override { return description_; }

 private:
  std::shared_ptr<Mailbox> box_;
  std::string description_;
  std::thread worker_;
};

}  // namespace

std::unique_ptr<telemetry::CommandLink> connect_command_link(const CommandClientOptions& options, std::string& error) {
  std::unique_ptr<CommandClient> client;
  try {
    // Made here, so a bad endpoint is an error now; the socket then moves to the worker (thread start is a
    // full barrier, as ZeroMQ asks of a socket changing threads).
    client = std::make_unique<CommandClient>(options);
  } catch (const zmq::error_t& e) {
    error = options.endpoint + ": " + e.what();
    return nullptr;
  }
  return std::make_unique<ThreadLink>(std::move(client), options.endpoint + (options.curve ? " (CURVE)" : ""));
}

}  // namespace eurosim::net
