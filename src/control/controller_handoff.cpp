#include "control/controller_handoff.hpp"

namespace rig::control {

ControllerHandoff::~ControllerHandoff() {
  delete pending_.exchange(nullptr);
  delete retired_.exchange(nullptr);
}

bool ControllerHandoff::offer(std::unique_ptr<Controller>& next) {
  if (!next) return false;
  // The retired slot must be free before take() can fill it; the RT side never empties it.
  if (retired_.load(std::memory_order_acquire) != nullptr) return false;
  Controller* expected = nullptr;
  if (!pending_.compare_exchange_strong(expected, next.get(), std::memory_order_release,
                                        std::memory_order_relaxed)) {
    return false;
  }
  (void)next.release();
  return true;
}

bool ControllerHandoff::take(std::unique_ptr<Controller>& active, double last_output,
                             const ChannelSample& y, const ChannelReference& ref) noexcept {
  Controller* next = pending_.exchange(nullptr, std::memory_order_acquire);
  if (next == nullptr) return false;
  next->bumpless_from(last_output, y, ref);
  Controller* old = active.release();
  active.reset(next);
  retired_.store(old, std::memory_order_release);
  return true;
}

std::unique_ptr<Controller> ControllerHandoff::collect() {
  return std::unique_ptr<Controller>(retired_.exchange(nullptr, std::memory_order_acquire));
}

bool ControllerHandoff::pending() const noexcept {
  return pending_.load(std::memory_order_acquire) != nullptr;
}

}  // namespace rig::control
