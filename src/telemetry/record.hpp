#pragma once
// One cycle's telemetry record: fixed size, trivially copyable, pushed by the RT thread into the
// SPSC ring and written to CSV by the writer thread.

#include <array>
#include <cstdint>
#include <type_traits>

#include "rig/control/controller.hpp"
#include "rig/signals.hpp"

namespace rig::telemetry {

struct ChannelRecord {
  double reference = 0.0;  // target value of the controlled variable (N or m)
  double error = 0.0;      // reference - measured controlled variable
  ChannelSample y;         // measured + estimated signals (with validity)
  ChannelCommand u;        // command after shaping (saturation), as written to the HAL
  std::array<double, control::kMaxInternals> internals{};  // controller internals
};

struct Record {
  double t_s = 0.0;
  std::uint64_t cycle = 0;
  double latency_us = 0.0;  // wake-up latency of this cycle
  double compute_us = 0.0;  // time from wake-up to the end of hal.write
  std::uint8_t state = 0;   // station state (safety::StationState)
  std::uint8_t fault = 0;   // latched fault code (safety::FaultCode), 0 = none
  std::array<ChannelRecord, kMaxChannels> ch{};
};
static_assert(std::is_trivially_copyable_v<Record>);

}  // namespace rig::telemetry
