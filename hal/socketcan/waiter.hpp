#pragma once
// How the non-RT start-up calls wait for the bus: a clock and an idle step between polls. On a
// real bus idle sleeps briefly; in tests it steps the simulated drive and advances a fake clock,
// so blocking exchanges run single-threaded and deterministically.

#include <functional>

namespace rig::socketcan {

struct Waiter {
  std::function<double()> now_s;  // monotonic seconds
  std::function<void()> idle;     // called between polls while waiting
};

// CLOCK_MONOTONIC and a 100 us sleep.
[[nodiscard]] Waiter real_time_waiter();

}  // namespace rig::socketcan
