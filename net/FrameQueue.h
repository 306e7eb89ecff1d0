#pragma once
/// A bounded, thread-safe hand-over of received frames from a socket thread to a consumer (the live view's
/// frame loop): pushing never waits for the consumer and draining never waits for the socket, so neither
/// side can stall the other. When the consumer falls behind, new frames are dropped and counted.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace eurosim::net {

template <class T>
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}

  /// Adds `item`, or drops it (and counts it) when the queue holds `capacity` items.
  bool push(T&& item) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (items_.size() >= capacity_) {
      ++dropped_;
      return false;
    }
    items_.push_back(std::move(item));
    if (items_.size() > high_water_) high_water_ = items_.size();
    return true;
  }

  /// Moves up to `max` of the oldest items to the end of `out`; returns how many.
  std::size_t drain(std::vector<T>& out, std::size_t max = SIZE_MAX) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::size_t n = 0;
    while (!items_.empty() && n < max) {
      out.push_back(std::move(items_.front()));
      items_.pop_front();
      ++n;
    }
    return n;
  }

  std::size_t capacity() const { return capacity_; }
  std::uint64_t dropped() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }
  /// The most items ever held at once (never above capacity: the memory bound).
  std::size_t high_water() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return high_water_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<T> items_;
  std::uint64_t dropped_ = 0;
  std::size_t high_water_ = 0;
};

}  // namespace eurosim::net
