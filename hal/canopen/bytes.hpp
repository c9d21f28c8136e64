#pragma once
// Little-endian field access in CAN payloads: CANopen (CiA 301 §7.1) sends every multi-byte
// value least significant byte first, whatever the host's byte order. Header-only, RT-safe.

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace rig::canopen {

// Writes the low `bytes` bytes of `value` at `out`, least significant first.
constexpr void put_le(std::uint8_t* out, std::uint64_t value, std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// Reads `bytes` bytes at `in` as an unsigned little-endian value.
constexpr std::uint64_t get_le(const std::uint8_t* in, std::size_t bytes) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  return v;
}

// Typed forms for the fixed-width integers of the object dictionary (UNSIGNED16, INTEGER32...).
template <class T>
constexpr void put(std::uint8_t* out, T value) noexcept {
  static_assert(std::is_integral_v<T>);
  put_le(out, static_cast<std::uint64_t>(static_cast<std::make_unsigned_t<T>>(value)), sizeof(T));
}
template <class T>
constexpr T get(const std::uint8_t* in) noexcept {
  static_assert(std::is_integral_v<T>);
  return static_cast<T>(static_cast<std::make_unsigned_t<T>>(get_le(in, sizeof(T))));
}

}  // namespace rig::canopen
