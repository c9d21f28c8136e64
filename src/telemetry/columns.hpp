#pragma once
// The CSV column layout of one run, fixed at configure time, and the formatting of one Record as
// one CSV row.
//
// Columns, in order:
//   t_s, cycle, latency_us, compute_us, state, fault,
//   then per channel <name>.:
//     reference_<u>, error_<u>        u = N for a force channel, m for a position channel
//     force_N, position_m, velocity_mps, pressure_a_Pa, pressure_b_Pa, supply_Pa, return_Pa,
//     far_end_position_m, far_end_velocity_mps
//     invalid_mask                    see below
//     valve_V, drive_speed_radps, far_end_cmd_m
//     <internal names>                the controller's internal_names(), e.g. p_term_V
//
// invalid_mask is an unsigned integer: bit i is set when Signal i (rig/signals.hpp order: 0 force,
// 1 position, 2 pressure_a, 3 pressure_b, 4 supply, 5 return_line, 6 far_end_position) is not
// valid this cycle (its Fault is not none). 0 = every signal valid. The fault kind itself is not
// logged; the supervisor reports it.
//
// Numbers are written with std::to_chars in the shortest form that parses back to the same double
// (so a CSV round trip is exact); NaN and infinities come out as nan, inf, -inf.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "rig/signals.hpp"
#include "telemetry/record.hpp"

namespace rig::telemetry {

struct ChannelLayout {
  std::string name;  // e.g. "force"; becomes the column prefix
  ControlledVariable variable = ControlledVariable::force;
  std::vector<std::string> internal_names;  // at most control::kMaxInternals
};

// Unit suffix of a controlled variable's reference and error columns ("N" or "m").
[[nodiscard]] const char* unit_of(ControlledVariable v) noexcept;

class Columns {
 public:
  // Non-RT. Throws std::invalid_argument for more than kMaxChannels channels, more than
  // kMaxInternals internals, or a channel name that is empty or contains ',', '"' or a newline.
  explicit Columns(std::vector<ChannelLayout> channels);

  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  [[nodiscard]] std::size_t count() const noexcept { return names_.size(); }
  [[nodiscard]] std::size_t channel_count() const noexcept { return channels_.size(); }
  [[nodiscard]] const std::vector<ChannelLayout>& channels() const noexcept { return channels_; }
  // The header row, comma-separated, without the trailing newline.
  [[nodiscard]] std::string header() const;
  // Upper bound of the length of one formatted row, newline included.
  [[nodiscard]] std::size_t max_row_chars() const noexcept;

  // Allocation-free. Writes one row ending in '\n' into `out` and returns its length, or 0 when
  // `out` is shorter than max_row_chars().
  std::size_t format_row(const Record& record, std::span<char> out) const noexcept;

 private:
  std::vector<ChannelLayout> channels_;
  std::vector<std::size_t> internal_counts_;
  std::vector<std::string> names_;
};

}  // namespace rig::telemetry
