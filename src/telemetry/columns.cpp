#include "telemetry/columns.hpp"

#include <charconv>
#include <cstdint>
#include <stdexcept>

#include "rig/control/controller.hpp"

namespace rig::telemetry {
namespace {

// The shortest round-trip form of a double is at most 24 characters
// ("-2.2250738585072014e-308"); a uint64 is at most 20. One more for the separator.
constexpr std::size_t kMaxFieldChars = 25;

// Appends fields to a row buffer already known to be large enough (checked once per row against
// max_row_chars(), so no field needs its own bounds check beyond to_chars' own).
class RowBuilder {
 public:
  explicit RowBuilder(std::span<char> out) noexcept
      : p_(out.data()), end_(out.data() + out.size()) {}

  void number(double v) noexcept {
    separator();
    p_ = std::to_chars(p_, end_, v).ptr;
  }
  void integer(std::uint64_t v) noexcept {
    separator();
    p_ = std::to_chars(p_, end_, v).ptr;
  }
  std::size_t finish(const char* begin) noexcept {
    *p_++ = '\n';
    return static_cast<std::size_t>(p_ - begin);
  }

 private:
  void separator() noexcept {
    if (!first_) *p_++ = ',';
    first_ = false;
  }
  char* p_;
  char* end_;
  bool first_ = true;
};

std::uint64_t invalid_mask(const ChannelSample& y) noexcept {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    if (y.fault[i] != Fault::none) mask |= std::uint64_t{1} << i;
  }
  return mask;
}

void check_name(const std::string& name, const char* what) {
  if (name.empty()) throw std::invalid_argument(std::string("telemetry: empty ") + what);
  if (name.find_first_of(",\"\r\n") != std::string::npos) {
    throw std::invalid_argument(std::string("telemetry: ") + what + " '" + name +
                                "' contains a character not allowed in a CSV header");
  }
}

}  // namespace

const char* unit_of(ControlledVariable v) noexcept {
  return v == ControlledVariable::force ? "N" : "m";
}

Columns::Columns(std::vector<ChannelLayout> channels) : channels_(std::move(channels)) {
  if (channels_.size() > kMaxChannels) {
    throw std::invalid_argument("telemetry: more than kMaxChannels channels");
  }
  names_ = {"t_s", "cycle", "latency_us", "compute_us", "state", "fault"};
  for (const auto& c : channels_) {
    check_name(c.name, "channel name");
    if (c.internal_names.size() > control::kMaxInternals) {
      throw std::invalid_argument("telemetry: channel '" + c.name +
                                  "' has more than kMaxInternals internal signals");
    }
    internal_counts_.push_back(c.internal_names.size());
    const std::string p = c.name + ".";
    const std::string u = unit_of(c.variable);
    for (const char* field : {"reference_", "error_"}) {
      names_.push_back(p + field + u);
    }
    for (const char* field :
         {"force_N", "position_m", "velocity_mps", "pressure_a_Pa", "pressure_b_Pa", "supply_Pa",
          "return_Pa", "far_end_position_m", "far_end_velocity_mps", "invalid_mask", "valve_V",
          "drive_speed_radps", "far_end_cmd_m"}) {
      names_.push_back(p + field);
    }
    for (const auto& internal : c.internal_names) {
      check_name(internal, "internal signal name");
      names_.push_back(p + internal);
    }
  }
}

std::string Columns::header() const {
  std::string out;
  for (const auto& n : names_) {
    if (!out.empty()) out += ',';
    out += n;
  }
  return out;
}

std::size_t Columns::max_row_chars() const noexcept {
  return names_.size() * kMaxFieldChars + 1;
}

std::size_t Columns::format_row(const Record& r, std::span<char> out) const noexcept {
  if (out.size() < max_row_chars()) return 0;
  RowBuilder row(out);
  row.number(r.t_s);
  row.integer(r.cycle);
  row.number(r.latency_us);
  row.number(r.compute_us);
  row.integer(r.state);
  row.integer(r.fault);
  for (std::size_t i = 0; i < internal_counts_.size(); ++i) {
    const ChannelRecord& c = r.ch[i];
    row.number(c.reference);
    row.number(c.error);
    row.number(c.y.force_N);
    row.number(c.y.position_m);
    row.number(c.y.velocity_mps);
    row.number(c.y.pressure_a_Pa);
    row.number(c.y.pressure_b_Pa);
    row.number(c.y.supply_Pa);
    row.number(c.y.return_Pa);
    row.number(c.y.far_end_position_m);
    row.number(c.y.far_end_velocity_mps);
    row.integer(invalid_mask(c.y));
    row.number(c.u.valve_V);
    row.number(c.u.drive_speed_radps);
    row.number(c.u.far_end.value);
    for (std::size_t k = 0; k < internal_counts_[i]; ++k) row.number(c.internals[k]);
  }
  return row.finish(out.data());
}

}  // namespace rig::telemetry
