#pragma once
// PDO payloads (CiA 301 §7.2.2): the mapped objects laid end to end, least significant byte
// first, in mapping order. A PdoMap is the master's and the drive's shared view of one PDO's
// mapping (objects 0x1600.. / 0x1A00..). Header-only, RT-safe; whole-byte objects only (rigd
// maps UNSIGNED16 and INTEGER32 objects).

#include <array>
#include <cstddef>
#include <cstdint>

#include "canopen/bytes.hpp"
#include "canopen/can_bus.hpp"
#include "canopen/cia402.hpp"

namespace rig::canopen {

struct PdoEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint8_t bits = 0;  // 8, 16, 24, 32
  [[nodiscard]] constexpr std::uint32_t encoded() const noexcept {
    return cia402::mapping_entry(index, sub, bits);
  }
  [[nodiscard]] static constexpr PdoEntry decode(std::uint32_t entry) noexcept {
    return {static_cast<std::uint16_t>(entry >> 16), static_cast<std::uint8_t>(entry >> 8),
            static_cast<std::uint8_t>(entry)};
  }
};

inline constexpr std::size_t kPdoMaxEntries = 8;
inline constexpr std::size_t kPdoMaxBytes = 8;

struct PdoMap {
  std::array<PdoEntry, kPdoMaxEntries> entries{};
  std::size_t count = 0;

  [[nodiscard]] constexpr std::size_t bytes() const noexcept {
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) n += entries[i].bits / 8u;
    return n;
  }
  // Byte offset of entry i in the payload.
  [[nodiscard]] constexpr std::size_t offset(std::size_t i) const noexcept {
    std::size_t n = 0;
    for (std::size_t k = 0; k < i; ++k) n += entries[k].bits / 8u;
    return n;
  }
  // True when every entry is whole bytes and the payload fits one CAN frame.
  [[nodiscard]] constexpr bool valid() const noexcept {
    if (count > kPdoMaxEntries) return false;
    for (std::size_t i = 0; i < count; ++i) {
      if (entries[i].bits == 0 || entries[i].bits % 8u != 0) return false;
    }
    return bytes() <= kPdoMaxBytes;
  }
};

// Writes raw values (one per entry, truncated to the entry's width) into frame.data and sets
// frame.len to the mapping's length.
inline void pack(const PdoMap& map, const std::uint64_t* values, CanFrame& frame) noexcept {
  std::size_t at = 0;
  for (std::size_t i = 0; i < map.count; ++i) {
    const std::size_t n = map.entries[i].bits / 8u;
    put_le(&frame.data[at], values[i], n);
    at += n;
  }
  frame.len = static_cast<std::uint8_t>(at);
}

// Reads entry i of a received payload as an unsigned raw value; false when the frame is shorter
// than the mapping (a mis-configured producer).
inline bool unpack(const PdoMap& map, const CanFrame& frame, std::size_t i,
                   std::uint64_t& value) noexcept {
  const std::size_t at = map.offset(i);
  const std::size_t n = map.entries[i].bits / 8u;
  if (at + n > frame.len) return false;
  value = get_le(&frame.data[at], n);
  return true;
}

// Sign-extends a raw value of `bits` width (INTEGERn objects).
constexpr std::int64_t sign_extend(std::uint64_t raw, unsigned bits) noexcept {
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  raw &= mask;
  return static_cast<std::int64_t>((raw ^ sign) - sign);
}

}  // namespace rig::canopen
