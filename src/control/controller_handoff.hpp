#pragma once
// Hands a controller built off the RT thread (a `rigctl reload` that only retunes) to the RT
// thread, and the controller it replaces back, without locks or allocation on the RT side.
//
//   non-RT: offer(next)        - parks the new instance (fails while a previous one is in flight)
//   RT:     take(active, ...)  - at the top of a cycle, before step(): swaps the parked instance
//                                into `active`, calls bumpless_from() on it with the last command,
//                                and parks the old instance for disposal
//   non-RT: collect()          - returns the retired instance, freed by the caller
//
// One slot each way, so at most one swap is in flight per channel: offer() refuses until the
// previous swap is collected. Each slot is an atomic pointer (lock-free on every target rigd
// runs on); acquire/release publish the instance's construction to the RT thread and its last
// writes back.

#include <atomic>
#include <memory>

#include "rig/control/controller.hpp"

namespace rig::control {

class ControllerHandoff {
 public:
  ControllerHandoff() = default;
  ControllerHandoff(const ControllerHandoff&) = delete;
  ControllerHandoff& operator=(const ControllerHandoff&) = delete;
  ~ControllerHandoff();

  // Non-RT. Takes ownership of `next` and returns true, or leaves `next` with the caller and
  // returns false when a swap is still pending or its retired controller not yet collected.
  bool offer(std::unique_ptr<Controller>& next);
  // RT. Returns true when it swapped: `active` now holds the offered controller, already told
  // bumpless_from(last_output, y, ref); the old one waits for collect().
  bool take(std::unique_ptr<Controller>& active, double last_output, const ChannelSample& y,
            const ChannelReference& ref) noexcept;
  // Non-RT. The controller the last take() replaced (null if none or already collected).
  std::unique_ptr<Controller> collect();
  // Non-RT. True while an offered controller has not been taken yet.
  [[nodiscard]] bool pending() const noexcept;

 private:
  std::atomic<Controller*> pending_{nullptr};
  std::atomic<Controller*> retired_{nullptr};
};

}  // namespace rig::control
