#pragma once
// A CAN bus inside one process: every endpoint receives every frame the other endpoints send,
// in send order (as on a real bus, an endpoint does not receive its own frames). Fixed-capacity
// queues, no allocation after construction, single-threaded (the unit tests and the lock-stepped
// sim step the master and the drive in turn).

#include <cstddef>
#include <memory>
#include <vector>

#include "canopen/can_bus.hpp"

namespace rig::canopen {

class InProcessBus {
 public:
  class Endpoint final : public CanBus {
   public:
    bool send(const CanFrame& frame) noexcept override { return bus_->broadcast(this, frame); }
    bool receive(CanFrame& frame) noexcept override {
      if (count_ == 0) return false;
      frame = queue_[head_];
      head_ = (head_ + 1) % queue_.size();
      --count_;
      return true;
    }
    [[nodiscard]] std::size_t pending() const noexcept { return count_; }

   private:
    friend class InProcessBus;
    Endpoint(InProcessBus* bus, std::size_t capacity) : bus_(bus), queue_(capacity) {}
    bool push(const CanFrame& f) noexcept {
      if (count_ == queue_.size()) return false;
      queue_[(head_ + count_) % queue_.size()] = f;
      ++count_;
      return true;
    }
    InProcessBus* bus_;
    std::vector<CanFrame> queue_;
    std::size_t head_ = 0;
    std::size_t count_ = 0;
  };

  // Non-RT. A new endpoint whose receive queue holds `capacity` frames (older frames are kept;
  // a frame to a full queue is lost and counted in dropped()).
  Endpoint& attach(std::size_t capacity = 1024) {
    endpoints_.push_back(std::unique_ptr<Endpoint>(new Endpoint(this, capacity)));
    return *endpoints_.back();
  }
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_; }
  // Every frame sent on the bus, counted (a test's view of the traffic).
  [[nodiscard]] std::size_t frames() const noexcept { return frames_; }

 private:
  bool broadcast(const Endpoint* from, const CanFrame& f) noexcept {
    ++frames_;
    for (auto& e : endpoints_) {
      if (e.get() != from && !e->push(f)) ++dropped_;
    }
    return true;
  }
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::size_t dropped_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace rig::canopen
