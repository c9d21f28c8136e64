#pragma once
// rig::hal::Backend "composite": several backends driving one rig, e.g. paper 002's main EHA
// whose servo drive is on CAN (hal/socketcan: position only) while its load cell, chamber
// pressures and the load simulator's servovalve are on A/D and D/A boards (hal/daq). YAML:
//   hal:
//     backend: composite
//     composite:
//       parts:
//         - {backend: daq, daq: {...}}             # exactly what hal.daq takes
//         - {backend: socketcan, socketcan: {...}}
// A part is any backend but another composite (src/app/backends.cpp reads it).
//
// open(): opens the parts in list order. When one fails, it and the parts already open are
//   made safe and closed, and the reason names the part ("hal.composite.parts[1] (socketcan):
//   ..."). Each part leaves its own outputs safe, so all are. Then every part is read once (a
//   read writes no output) to learn which signals it provides -- those it does not mark
//   Fault::missing; two parts providing the same signal of the same channel is an error that
//   names both (a silent shadow would hide a wiring mistake), and the parts are closed.
// read(): every part reads into its own Sample (members sized at construction, so nothing is
//   allocated per cycle); per channel and signal the result is the first part's, in list
//   order, whose fault is not missing -- value and fault, the velocity estimate going with its
//   position -- or missing when no part has it. The e-stop chain is closed only while every
//   part says so (a part without e-stop lines leaves it closed). Error when any part errors.
// write(): the same CommandSet to every part, each writing what it maps (the daq its valves
//   and station roles, socketcan its drives); error when any part errors, every part written.
// safe(), reset_faults(), close(): every open part. fault_detail(): each part's, prefixed with
//   its name, "; "-joined. safe() keeps the Backend contract (any thread, async-signal-safe):
//   it reads one atomic per part and calls the part's safe().

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rig/hal/backend.hpp"

namespace rig::composite {

inline constexpr std::size_t kMaxParts = 4;

struct Part {
  std::string name;  // for messages: "hal.composite.parts[1] (socketcan)"
  std::unique_ptr<hal::Backend> backend;
};

class CompositeBackend final : public hal::Backend {
 public:
  // 1..kMaxParts parts, none null (std::invalid_argument otherwise).
  explicit CompositeBackend(std::vector<Part> parts);
  ~CompositeBackend() override;

  [[nodiscard]] SetupResult open() override;
  void close() noexcept override;
  [[nodiscard]] StepStatus read(Sample& sample) noexcept override;
  [[nodiscard]] StepStatus write(const CommandSet& command) noexcept override;
  void safe() noexcept override;
  void reset_faults() noexcept override;
  [[nodiscard]] std::string fault_detail() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "composite"; }

  [[nodiscard]] std::size_t parts() const noexcept { return parts_.size(); }
  [[nodiscard]] const Part& part(std::size_t i) const noexcept { return parts_[i]; }

 private:
  void reset_samples() noexcept;
  void shut(std::size_t count) noexcept;  // safe() and close() the first `count` parts
  [[nodiscard]] SetupResult check_overlap();

  std::vector<Part> parts_;
  std::vector<Sample> samples_;  // one per part, what it read last
  std::array<std::atomic<bool>, kMaxParts> open_{};
};

}  // namespace rig::composite
