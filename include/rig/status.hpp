#pragma once
// Results that cross an interface. RT calls return a small enum; non-RT set-up calls return
// {ok, reason} instead of throwing, as realtime_tools' OS helpers do.

#include <cstdint>
#include <string>
#include <utility>

namespace rig {

// Outcome of one RT I/O call or controller step.
enum class StepStatus : std::uint8_t { ok, error };

struct SetupResult {
  bool ok = true;
  std::string reason;

  static SetupResult success() { return {}; }
  static SetupResult failure(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const noexcept { return ok; }
};

}  // namespace rig
