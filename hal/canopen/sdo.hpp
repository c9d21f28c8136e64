#pragma once
// SDO frame codecs, both ends (CiA 301 §7.2.4.3): expedited and segmented download (write to the
// server's object dictionary) and upload (read), and abort. Every SDO frame is 8 bytes; byte 0
// is the command specifier:
//   client -> server (COB 0x600 + node), ccs = bits 7..5:
//     1 initiate download  001x nnes  (n: bytes of 4 not holding data, valid when e = s = 1)
//     0 download segment   000t nnnc  (n: bytes of 7 not holding data, c: last segment)
//     2 initiate upload    0100 0000
//     3 upload segment     011t 0000
//   server -> client (COB 0x580 + node), scs = bits 7..5:
//     3 initiate download response  0110 0000
//     1 download segment response   001t 0000
//     2 initiate upload response    010x nnes
//     0 upload segment              000t nnnc
//   abort, either way: 1000 0000, index, sub-index, abort code (UNSIGNED32).
// In initiate frames bytes 1-2 are the index (LE) and byte 3 the sub-index; bytes 4-7 carry the
// expedited data or, when s = 1 and e = 0, the total size (UNSIGNED32) of a segmented transfer.
// Pure codecs, RT-safe.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "canopen/can_bus.hpp"
#include "canopen/cob_id.hpp"

namespace rig::canopen {

// An object dictionary address.
struct Multiplexer {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  friend constexpr bool operator==(Multiplexer, Multiplexer) = default;
};

inline constexpr std::size_t kSdoExpeditedMax = 4;  // data bytes in an expedited transfer
inline constexpr std::size_t kSdoSegmentMax = 7;    // data bytes in one segment

// SDO abort codes (CiA 301 table 22).
namespace sdo_abort {
inline constexpr std::uint32_t kToggleNotAlternated = 0x05030000;
inline constexpr std::uint32_t kTimeout = 0x05040000;
inline constexpr std::uint32_t kInvalidCommand = 0x05040001;
inline constexpr std::uint32_t kInvalidBlockSize = 0x05040002;
inline constexpr std::uint32_t kInvalidSequence = 0x05040003;
inline constexpr std::uint32_t kCrcError = 0x05040004;
inline constexpr std::uint32_t kOutOfMemory = 0x05040005;
inline constexpr std::uint32_t kUnsupportedAccess = 0x06010000;
inline constexpr std::uint32_t kWriteOnly = 0x06010001;
inline constexpr std::uint32_t kReadOnly = 0x06010002;
inline constexpr std::uint32_t kNoObject = 0x06020000;
inline constexpr std::uint32_t kCannotMap = 0x06040041;
inline constexpr std::uint32_t kPdoLengthExceeded = 0x06040042;
inline constexpr std::uint32_t kParameterIncompatible = 0x06040043;
inline constexpr std::uint32_t kInternalIncompatible = 0x06040047;
inline constexpr std::uint32_t kHardwareError = 0x06060000;
inline constexpr std::uint32_t kTypeLengthMismatch = 0x06070010;
inline constexpr std::uint32_t kTypeLengthTooHigh = 0x06070012;
inline constexpr std::uint32_t kTypeLengthTooLow = 0x06070013;
inline constexpr std::uint32_t kNoSubIndex = 0x06090011;
inline constexpr std::uint32_t kValueRange = 0x06090030;
inline constexpr std::uint32_t kValueTooHigh = 0x06090031;
inline constexpr std::uint32_t kValueTooLow = 0x06090032;
inline constexpr std::uint32_t kMaxBelowMin = 0x06090036;
inline constexpr std::uint32_t kResourceUnavailable = 0x060A0023;
inline constexpr std::uint32_t kGeneralError = 0x08000000;
inline constexpr std::uint32_t kCannotStore = 0x08000020;
inline constexpr std::uint32_t kCannotStoreLocalControl = 0x08000021;
inline constexpr std::uint32_t kCannotStoreDeviceState = 0x08000022;
inline constexpr std::uint32_t kNoDictionary = 0x08000023;
inline constexpr std::uint32_t kNoData = 0x08000024;
}  // namespace sdo_abort

// The CiA 301 meaning of an abort code; "unknown SDO abort code" for codes outside the table.
[[nodiscard]] const char* sdo_abort_text(std::uint32_t code) noexcept;

// ---- client side: requests the master sends (COB-ID 0x600 + node) ----

// Expedited download of 1..4 bytes with size indication.
[[nodiscard]] CanFrame sdo_download_expedited(NodeId node, Multiplexer mux,
                                              const std::uint8_t* data, std::size_t len) noexcept;
// Initiates a segmented download of `size` bytes (size indicated).
[[nodiscard]] CanFrame sdo_download_initiate(NodeId node, Multiplexer mux,
                                             std::uint32_t size) noexcept;
// One download segment of 0..7 bytes.
[[nodiscard]] CanFrame sdo_download_segment(NodeId node, bool toggle, const std::uint8_t* data,
                                            std::size_t len, bool last) noexcept;
[[nodiscard]] CanFrame sdo_upload_initiate(NodeId node, Multiplexer mux) noexcept;
[[nodiscard]] CanFrame sdo_upload_segment_request(NodeId node, bool toggle) noexcept;
// Abort sent by the client.
[[nodiscard]] CanFrame sdo_client_abort(NodeId node, Multiplexer mux, std::uint32_t code) noexcept;

// ---- server side: responses the drive sends (COB-ID 0x580 + node) ----

[[nodiscard]] CanFrame sdo_download_initiate_response(NodeId node, Multiplexer mux) noexcept;
[[nodiscard]] CanFrame sdo_download_segment_response(NodeId node, bool toggle) noexcept;
// Expedited upload response with 1..4 bytes, size indicated.
[[nodiscard]] CanFrame sdo_upload_expedited_response(NodeId node, Multiplexer mux,
                                                     const std::uint8_t* data,
                                                     std::size_t len) noexcept;
// Upload response that starts a segmented upload of `size` bytes.
[[nodiscard]] CanFrame sdo_upload_initiate_response(NodeId node, Multiplexer mux,
                                                    std::uint32_t size) noexcept;
[[nodiscard]] CanFrame sdo_upload_segment_response(NodeId node, bool toggle,
                                                   const std::uint8_t* data, std::size_t len,
                                                   bool last) noexcept;
[[nodiscard]] CanFrame sdo_server_abort(NodeId node, Multiplexer mux, std::uint32_t code) noexcept;

// ---- decoding ----

enum class SdoRequestType : std::uint8_t {
  download_initiate,  // expedited (data) or segmented (size)
  download_segment,
  upload_initiate,
  upload_segment,
  abort,
};

enum class SdoResponseType : std::uint8_t {
  download_initiate,  // confirms an initiate download
  download_segment,   // confirms a segment
  upload_initiate,    // expedited (data) or segmented (size)
  upload_segment,
  abort,
};

// The fields of one SDO frame; which are meaningful depends on the type.
template <class Type>
struct SdoMessage {
  Type type{};
  Multiplexer mux;         // initiate and abort
  bool expedited = false;  // initiate: data is in this frame
  bool size_indicated = false;
  std::uint32_t size = 0;                           // initiate, segmented with size indicated
  std::array<std::uint8_t, kSdoSegmentMax> data{};  // expedited data or a segment's bytes
  std::size_t data_len = 0;  // expedited without size indication: 4 (the whole field)
  bool toggle = false;       // segments
  bool last = false;         // segments: no more to follow
  std::uint32_t abort_code = 0;
};
using SdoRequest = SdoMessage<SdoRequestType>;
using SdoResponse = SdoMessage<SdoResponseType>;

// Empty when the frame is not a well-formed SDO request (wrong COB function, length not 8, an
// unknown command specifier such as block transfer). The node is the frame's.
[[nodiscard]] std::optional<SdoRequest> decode_sdo_request(const CanFrame& frame) noexcept;
[[nodiscard]] std::optional<SdoResponse> decode_sdo_response(const CanFrame& frame) noexcept;

}  // namespace rig::canopen
