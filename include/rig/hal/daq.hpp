#pragma once
// The comedi-style device model every data-acquisition board is seen through (comedilib devices
// in hal/comedi, the register-level PCI-1716 backend in hal/pci1716): a device has subdevices of
// a kind (analog in/out, digital in/out/io), each with channels, ranges, a maxdata and the
// analog references it supports; an analog channel converts counts <-> volts through a
// calibration polynomial. hal/daq builds a rig::hal::Backend above any set of devices: it maps
// the rig's signals and commands to device channels and applies the engineering scaling of
// rig/hal/scaling.hpp.
//
// Life cycle of a Device: construct (non-RT, from its YAML map) -> open() -> configure(plan) ->
// write_safe() at once -> read()/write() each cycle (RT) -> safe() from any thread -> close().

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rig/status.hpp"

namespace rig::hal::daq {

enum class SubdeviceKind : std::uint8_t {
  analog_input,
  analog_output,
  digital_input,
  digital_output,
  digital_io,  // lines whose direction is configured (PCI-1723's 16 DIO)
  other,       // counters, calibration DACs...: listed by hwcheck, never used
};

// Analog reference of an input (comedi's AREF_GROUND, AREF_COMMON, AREF_DIFF, AREF_OTHER).
enum class Aref : std::uint8_t { ground, common, differential, other };

// A bitmask of Arefs a subdevice supports: bit (1 << Aref).
using ArefSet = std::uint8_t;
[[nodiscard]] constexpr ArefSet aref_bit(Aref a) noexcept {
  return static_cast<ArefSet>(1u << static_cast<unsigned>(a));
}

enum class RangeUnit : std::uint8_t { volt, milliampere, other };

// One selectable range of an analog subdevice.
struct Range {
  double min = 0.0;
  double max = 0.0;
  RangeUnit unit = RangeUnit::volt;
};

// comedi's calibration polynomial (comedi_polynomial_t): y = sum_i c[i] * (x - origin)^i,
// i = 0..order. For an input x is counts and y volts; for an output x is volts and y counts.
struct Polynomial {
  static constexpr std::size_t kMaxCoefficients = 4;  // COMEDI_MAX_NUM_POLYNOMIAL_COEFFICIENTS
  std::array<double, kMaxCoefficients> c{};
  double origin = 0.0;
  unsigned order = 0;
};
// RT. Horner's rule on (x - origin).
[[nodiscard]] double evaluate(const Polynomial& p, double x) noexcept;
// The nominal conversion of an ideal converter over `range` with `maxdata`, as comedi_to_phys
// does it: volts = min + (max - min) * counts / maxdata (and its inverse for outputs).
[[nodiscard]] Polynomial nominal_to_physical(const Range& range, std::uint32_t maxdata) noexcept;
[[nodiscard]] Polynomial nominal_from_physical(const Range& range, std::uint32_t maxdata) noexcept;

// Where a channel's counts <-> volts conversion came from (hwcheck prints it).
enum class Calibration : std::uint8_t {
  softcal,  // comedilib's software calibration file (comedi_get_softcal_converter)
  hardcal,  // the board's hardware calibration (comedi_get_hardcal_converter)
  nominal,  // no calibration: the ideal linear converter of the range
};

struct SubdeviceInfo {
  unsigned index = 0;
  SubdeviceKind kind = SubdeviceKind::other;
  unsigned channels = 0;
  std::uint32_t maxdata = 0;
  std::vector<Range> ranges;  // empty for digital subdevices
  ArefSet arefs = 0;
};

struct DeviceInfo {
  std::string driver;    // "comedi_test", "adv_pci1723", "pci1716 (rigd register backend)"
  std::string board;     // board name as the driver reports it
  std::string location;  // "/dev/comedi0", "0000:03:00.0 (I/O 0xe000, board ID 0)"
  std::vector<SubdeviceInfo> subdevices;
};

// One analog channel a plan uses. `subdevice` < 0 picks the first subdevice of the line's kind.
// The range is chosen by its limits (in the range's unit), matched to within 1e-6.
struct AnalogLine {
  int subdevice = -1;
  unsigned channel = 0;
  Range range{-10.0, 10.0, RangeUnit::volt};
  Aref aref = Aref::ground;
  double safe_value = 0.0;  // outputs only: written by write_safe() and safe(), in range units
};

// One digital line (a bit of a DI, DO or DIO subdevice).
struct DigitalLine {
  int subdevice = -1;
  unsigned channel = 0;
  bool safe_level = false;  // outputs only
};

// Everything one device does per cycle, in a fixed order: frames index lines in this order.
struct IoPlan {
  std::vector<AnalogLine> analog_inputs;
  std::vector<AnalogLine> analog_outputs;
  std::vector<DigitalLine> digital_inputs;
  std::vector<DigitalLine> digital_outputs;
};

inline constexpr std::size_t kMaxAnalogLines = 32;   // per device and direction
inline constexpr std::size_t kMaxDigitalLines = 32;  // per device and direction

// One cycle's inputs of a device, in plan order.
struct InputFrame {
  std::array<std::uint32_t, kMaxAnalogLines> counts{};  // raw converter counts
  std::array<double, kMaxAnalogLines> value{};          // calibrated, in the range's unit
  std::uint32_t digital = 0;                            // bit i = plan.digital_inputs[i]
};

// One cycle's outputs of a device, in plan order.
struct OutputFrame {
  std::array<double, kMaxAnalogLines> value{};  // in the range's unit, within the range
  std::uint32_t digital = 0;                    // bit i = plan.digital_outputs[i]
};

// What configure() resolved for one analog line (hwcheck prints it; saturation is judged on
// counts 0 and maxdata).
struct ResolvedAnalog {
  unsigned subdevice = 0;
  unsigned range_index = 0;
  std::uint32_t maxdata = 0;
  Calibration calibration = Calibration::nominal;
  Polynomial conversion;  // inputs: counts -> value; outputs: value -> counts
};

struct Resolved {
  std::vector<ResolvedAnalog> analog_inputs;
  std::vector<ResolvedAnalog> analog_outputs;
};

class Device {
 public:
  virtual ~Device() = default;

  // Non-RT. Opens the device (a /dev/comediN file, a PCI card's I/O BAR). Errors name the file
  // or card and the cause (missing, permission denied with the fix, wrong driver).
  [[nodiscard]] virtual SetupResult open() = 0;
  // Non-RT, after open(). What the device offers.
  [[nodiscard]] virtual DeviceInfo describe() const = 0;
  // Non-RT, after open(). Checks every line of the plan against describe() (subdevice kind,
  // channel count, range, aref support, at most kMax* lines), prepares the per-cycle batch and
  // fills `resolved`. An error names the line as "analog_inputs[2]" etc. so the caller can put
  // it at the YAML key. Does not write any output.
  [[nodiscard]] virtual SetupResult configure(const IoPlan& plan, Resolved& resolved) = 0;
  // Non-RT, after configure(). Writes every output line's safe value and returns what the
  // device reported.
  [[nodiscard]] virtual SetupResult write_safe() = 0;

  // RT. One batched read of every input line of the plan.
  [[nodiscard]] virtual StepStatus read(InputFrame& frame) noexcept = 0;
  // RT. One batched write of every output line of the plan.
  [[nodiscard]] virtual StepStatus write(const OutputFrame& frame) noexcept = 0;
  // Any thread, async-signal-safe (rig/hal/backend.hpp): writes the safe values precomputed by
  // configure() with plain syscalls, no lock, no allocation.
  virtual void safe() noexcept = 0;

  // Non-RT. Leaves outputs safe and releases the device.
  virtual void close() noexcept = 0;

  [[nodiscard]] virtual std::string_view name() const noexcept = 0;  // the YAML device name
};

[[nodiscard]] std::string_view kind_name(SubdeviceKind k) noexcept;
[[nodiscard]] std::string_view aref_name(Aref a) noexcept;
[[nodiscard]] std::string_view calibration_name(Calibration c) noexcept;

}  // namespace rig::hal::daq
