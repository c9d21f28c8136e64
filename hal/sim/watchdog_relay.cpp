#include "sim/watchdog_relay.hpp"

namespace rig::sim {

double read_watchdog_relay_timeout_s(config::Reader& r) {
  const double t = r.number("timeout_s", config::Range::closed(1.0e-4, 10.0));
  r.done();
  return t;
}

}  // namespace rig::sim
