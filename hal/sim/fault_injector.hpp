#pragma once
// Turns the armed injections (sim/injection.hpp) into what one read() must do: signal tampers,
// plant faults and station effects. Arming is non-RT (it allocates); evaluate() is RT and only
// walks the pre-built list.

#include <array>
#include <cstdint>
#include <vector>

#include "rig/signals.hpp"
#include "sim/gaussian.hpp"
#include "sim/injection.hpp"
#include "sim/signal_chain.hpp"

namespace rig::sim {

struct ChannelEffects {
  double null_shift = 0.0;  // fraction of rated stroke, summed over active shifts
  bool stuck_spool = false;
  double specimen_scale = 1.0;  // product of active specimen failures
  std::array<SignalTamper, kSignalCount> signal{};
};

struct Effects {
  bool supply_loss = false;
  bool estop_open = false;
  bool read_error = false;
  double slow_read_s = 0.0;  // summed over active slow_read injections
  std::array<ChannelEffects, kMaxChannels> ch{};
};

class FaultInjector {
 public:
  explicit FaultInjector(std::uint64_t seed) noexcept : seed_(seed) {}

  // Non-RT. `resolved` must have passed resolve(). Each noise burst gets its own seeded stream
  // (by arming order), so a run is reproducible.
  void arm(const Injection& resolved);
  void clear() noexcept { armed_.clear(); }
  [[nodiscard]] std::size_t size() const noexcept { return armed_.size(); }

  // RT. Effects of a read() that integrates the plant over [t_start_s, t_end_s] and samples at
  // t_end_s. Plant and HPU faults take their state at t_start_s (they act on the coming
  // interval, so an onset on the loop's time grid starts exactly there); measurement and
  // station-input faults at the sampling instant t_end_s. A spike fires on the first read with
  // t_end_s >= at_s, once.
  void evaluate(double t_start_s, double t_end_s, Effects& out) noexcept;
  // RT. Whether a write() at time t_s (the last read's time) fails.
  [[nodiscard]] bool write_error(double t_s) const noexcept;

 private:
  struct Armed {
    Injection in;
    Gaussian noise;
    bool fired = false;
  };
  std::uint64_t seed_;
  std::vector<Armed> armed_;
};

}  // namespace rig::sim
