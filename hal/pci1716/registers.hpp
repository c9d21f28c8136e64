#pragma once
// The PCI-1716's register map as rigd uses it. Authority: "PCI-1710 series User's Manual,
// Appendix C" (summarised for rigd in the register table and the A/D range-code table); every
// constant below names the row it comes from. Offsets are bytes from BASE, the start of the
// card's I/O BAR (BAR 2); registers are 16-bit words unless marked (byte).

#include <array>
#include <cstddef>
#include <cstdint>

namespace rig::pci1716 {

inline constexpr std::uint16_t kVendorId = 0x13fe;  // Advantech
inline constexpr std::uint16_t kDeviceId = 0x1716;
inline constexpr unsigned kIoBar = 2;           // "the registers are in the I/O BAR (BAR 2)"
inline constexpr std::uint16_t kIoLength = 32;  // "32 bytes"

namespace reg {
// Appendix C register table, one row per constant.
inline constexpr std::uint16_t kAdData = 0;     // R: A/D FIFO pop; W: software trigger
inline constexpr std::uint16_t kAdRange = 2;    // W: range of the mux START channel
inline constexpr std::uint16_t kMux = 4;        // W: start (7..0), stop (15..8)
inline constexpr std::uint16_t kStatus = 6;     // R: status
inline constexpr std::uint16_t kControl = 6;    // W: control
inline constexpr std::uint16_t kClearIrq = 8;   // W (byte)
inline constexpr std::uint16_t kClearFifo = 9;  // W (byte)
inline constexpr std::uint16_t kDa0 = 10;       // W: D/A channel 0 data
inline constexpr std::uint16_t kDa1 = 12;       // W: D/A channel 1 data
inline constexpr std::uint16_t kDaRef = 14;     // W: D/A reference control
inline constexpr std::uint16_t kDi = 16;        // R: DI 0..15
inline constexpr std::uint16_t kDo = 16;        // W: DO 0..15
inline constexpr std::uint16_t kBoardId = 20;   // R: bits 3..0 = DIP switch
}  // namespace reg

// BASE+6 read (status).
inline constexpr std::uint16_t kStatusFifoEmpty = 1u << 8;  // FE
inline constexpr std::uint16_t kStatusFifoHalf = 1u << 9;   // FH
inline constexpr std::uint16_t kStatusFifoFull = 1u << 10;  // FF: overrun, samples lost
inline constexpr std::uint16_t kStatusIrq = 1u << 11;

// BASE+6 write (control). "Only one of SW / PACER / EXT may be set."
inline constexpr std::uint16_t kControlSoftwareTrigger = 1u << 0;  // SW
inline constexpr std::uint16_t kControlPacer = 1u << 1;
inline constexpr std::uint16_t kControlExternal = 1u << 2;

// BASE+2 (range control): bits 2..0 gain code, bit 4 B/U (1 = unipolar), bit 5 S/D.
inline constexpr std::uint16_t kRangeUnipolar = 1u << 4;
inline constexpr std::uint16_t kRangeDifferential = 1u << 5;

// BASE+4: bits 7..0 start channel, bits 15..8 stop channel.
[[nodiscard]] constexpr std::uint16_t mux_word(unsigned start, unsigned stop) noexcept {
  return static_cast<std::uint16_t>(((stop & 0xFFu) << 8) | (start & 0xFFu));
}

// BASE+14 for D/A channel c: bit 2c = internal reference value (1 = 10 V), bit 2c+1 = source
// (1 = external). rigd always uses the internal reference.
[[nodiscard]] constexpr std::uint16_t da_ref_10V_bit(unsigned channel) noexcept {
  return static_cast<std::uint16_t>(1u << (2u * channel));
}
[[nodiscard]] constexpr std::uint16_t da_ref_external_bit(unsigned channel) noexcept {
  return static_cast<std::uint16_t>(1u << (2u * channel + 1u));
}
[[nodiscard]] constexpr std::uint16_t da_data_register(unsigned channel) noexcept {
  return channel == 0 ? reg::kDa0 : reg::kDa1;
}

inline constexpr unsigned kAdChannels = 16;
inline constexpr unsigned kDaChannels = 2;
inline constexpr unsigned kDigitalChannels = 16;
inline constexpr std::uint32_t kMaxData = 65535;  // 16-bit converters
// The manual's data convention divides by 2^16, not by maxdata: V = min + counts*(max-min)/65536
// for the A/D, V = code/65536*Vref for the D/A (so +FS itself is never reached, +FS - 1 LSB is
// 0xFFFF).
inline constexpr double kCodeSpan = 65536.0;
inline constexpr double kConversionTime_s = 4.0e-6;  // 250 kS/s
inline constexpr unsigned kFifoDepth = 1024;

// A/D range-code table (Appendix C, BASE+2 bits B/U and G2..G0), in the table's order; this
// order is also the range index describe() reports. The other codes are reserved.
struct AdRange {
  double min_V;
  double max_V;
  std::uint16_t code;  // B/U and G2..G0; S/D is added per channel
};
inline constexpr std::array<AdRange, 9> kAdRanges{{
    {-5.0, 5.0, 0x00},
    {-2.5, 2.5, 0x01},
    {-1.25, 1.25, 0x02},
    {-0.625, 0.625, 0x03},
    {-10.0, 10.0, 0x04},
    {0.0, 10.0, kRangeUnipolar | 0x00},
    {0.0, 5.0, kRangeUnipolar | 0x01},
    {0.0, 2.5, kRangeUnipolar | 0x02},
    {0.0, 1.25, kRangeUnipolar | 0x03},
}};
// The range unused channels inside a scan span are set to: the widest, so no stray input
// drives the converter far out of range while it is sampled and discarded.
inline constexpr std::size_t kIdleRangeIndex = 4;

// D/A output ranges with the internal reference (BASE+14): 0..5 V (bit 0) and 0..10 V (bit 1).
// The bipolar and current outputs are jumper-set and invisible to software: not offered.
struct DaRange {
  double max_V;
  bool ten_volt;
};
inline constexpr std::array<DaRange, 2> kDaRanges{{{5.0, false}, {10.0, true}}};

}  // namespace rig::pci1716
