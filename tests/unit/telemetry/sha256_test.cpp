#include "telemetry/sha256.hpp"

#include <gtest/gtest.h>

#include <string>

#include "telemetry/config_hash.hpp"

namespace rig::telemetry {
namespace {

// FIPS 180-2, appendix B.1-B.3 (the digests printed there).
constexpr const char* kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
constexpr const char* k448 = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";
constexpr const char* kMillionA =
    "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";

TEST(Sha256, MatchesFips180OneBlockMessageAbc) {
  EXPECT_EQ(sha256_hex("abc"), kAbc);
}

TEST(Sha256, MatchesFips180TwoBlock448BitMessage) {
  // 56 bytes: the padding's 1 bit and length no longer fit, so a second block is needed.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"), k448);
}

TEST(Sha256, MatchesFips180MillionAsFedInUnevenPieces) {
  Sha256 s;
  const std::string chunk(997, 'a');  // a prime length, so pieces straddle block boundaries
  std::size_t left = 1'000'000;
  while (left > 0) {
    const std::size_t n = std::min(left, chunk.size());
    s.update(std::string_view(chunk).substr(0, n));
    left -= n;
  }
  std::string hex;
  for (const auto b : s.finish()) {
    static constexpr char kHex[] = "0123456789abcdef";
    hex += kHex[b >> 4];
    hex += kHex[b & 0x0f];
  }
  EXPECT_EQ(hex, kMillionA);
}

TEST(ConfigHash, IsThePlainFileHashWithoutOverrides) {
  EXPECT_EQ(config_hash("abc", {}), kAbc);
}

TEST(ConfigHash, ChangesWithEachOverrideAndTheirOrder) {
  const std::string file = "controller: {type: pid, kp: 1}\n";
  const auto plain = config_hash(file, {});
  const auto a = config_hash(file, {"controller.kp=2"});
  const auto ab = config_hash(file, {"controller.kp=2", "run.duration_s=1"});
  const auto ba = config_hash(file, {"run.duration_s=1", "controller.kp=2"});
  EXPECT_NE(plain, a);
  EXPECT_NE(a, ab);
  EXPECT_NE(ab, ba);
  // The NUL separator keeps an override from being confused with trailing file bytes.
  EXPECT_NE(config_hash(file + "x=1", {}), config_hash(file, {"x=1"}));
  EXPECT_EQ(a, sha256_hex(file + std::string(1, '\0') + "controller.kp=2"));
}

}  // namespace
}  // namespace rig::telemetry
