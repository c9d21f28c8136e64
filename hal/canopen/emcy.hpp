#pragma once
// Emergency messages (CiA 301 §7.2.7): COB-ID 0x80 + node, 8 bytes: error code (UNSIGNED16),
// error register (object 0x1001), 5 manufacturer-specific bytes. Error code 0x0000 means
// "error reset / no error" (the producer's fault went away). Pure codecs, RT-safe.

#include <array>
#include <cstdint>
#include <optional>

#include "canopen/can_bus.hpp"
#include "canopen/cob_id.hpp"

namespace rig::canopen {

struct Emcy {
  NodeId node = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};

  [[nodiscard]] bool is_reset() const noexcept { return error_code == 0; }
};

// Error register bits (object 0x1001).
namespace error_register {
inline constexpr std::uint8_t kGeneric = 0x01;
inline constexpr std::uint8_t kCurrent = 0x02;
inline constexpr std::uint8_t kVoltage = 0x04;
inline constexpr std::uint8_t kTemperature = 0x08;
inline constexpr std::uint8_t kCommunication = 0x10;
inline constexpr std::uint8_t kDeviceProfile = 0x20;
inline constexpr std::uint8_t kManufacturer = 0x80;
}  // namespace error_register

[[nodiscard]] CanFrame encode_emcy(const Emcy& emcy) noexcept;
// Empty unless the frame is an 8-byte EMCY of a node 1..127.
[[nodiscard]] std::optional<Emcy> decode_emcy(const CanFrame& frame) noexcept;

// A short text for the error code: the exact CiA 301 / CiA 402 meaning of common codes, else
// the meaning of its class (high byte or high nibble), e.g. "current" for 0x2xxx.
[[nodiscard]] const char* emcy_text(std::uint16_t error_code) noexcept;

}  // namespace rig::canopen
