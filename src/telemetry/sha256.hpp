#pragma once
// SHA-256 (FIPS 180-4, unchanged from FIPS 180-2), for the configuration hash in telemetry headers,
// metrics.json and `rigd serve`'s status. Written here because no crypto library is among rigd's
// dependencies; it identifies a configuration, it does not authenticate anything. Non-RT.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace rig::telemetry {

class Sha256 {
 public:
  Sha256() noexcept;
  void update(std::string_view bytes) noexcept;
  // The digest of everything update()d; the object must not be updated afterwards.
  [[nodiscard]] std::array<std::uint8_t, 32> finish() noexcept;

 private:
  void compress(const std::uint8_t* block) noexcept;

  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> block_{};
  std::size_t used_ = 0;      // bytes waiting in block_
  std::uint64_t length_ = 0;  // message length so far, bytes
};

// Lower-case hex of the SHA-256 of `bytes` (64 characters).
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

}  // namespace rig::telemetry
