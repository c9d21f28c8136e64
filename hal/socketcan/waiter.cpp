#include "socketcan/waiter.hpp"

#include <time.h>

namespace rig::socketcan {

Waiter real_time_waiter() {
  return {[] {
            timespec ts{};
            clock_gettime(CLOCK_MONOTONIC, &ts);
            return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
          },
          [] {
            const timespec pause{0, 100'000};
            nanosleep(&pause, nullptr);
          }};
}

}  // namespace rig::socketcan
