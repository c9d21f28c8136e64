#include "canopen/sdo.hpp"

#include <algorithm>

#include "canopen/bytes.hpp"

namespace rig::canopen {
namespace {

// Command specifiers (bits 7..5 of byte 0).
constexpr std::uint8_t kCcsDownloadSegment = 0;
constexpr std::uint8_t kCcsDownloadInitiate = 1;
constexpr std::uint8_t kCcsUploadInitiate = 2;
constexpr std::uint8_t kCcsUploadSegment = 3;
constexpr std::uint8_t kScsUploadSegment = 0;
constexpr std::uint8_t kScsDownloadSegment = 1;
constexpr std::uint8_t kScsUploadInitiate = 2;
constexpr std::uint8_t kScsDownloadInitiate = 3;
constexpr std::uint8_t kCsAbort = 4;

constexpr std::uint8_t kToggle = 0x10;
constexpr std::uint8_t kExpedited = 0x02;
constexpr std::uint8_t kSizeIndicated = 0x01;
constexpr std::uint8_t kLastSegment = 0x01;

CanFrame frame(std::uint32_t id, std::uint8_t command) noexcept {
  CanFrame f;
  f.id = id;
  f.len = 8;
  f.data[0] = command;
  return f;
}

CanFrame with_mux(std::uint32_t id, std::uint8_t command, Multiplexer mux) noexcept {
  CanFrame f = frame(id, command);
  put<std::uint16_t>(&f.data[1], mux.index);
  f.data[3] = mux.sub;
  return f;
}

std::uint8_t cs(std::uint8_t spec) noexcept {
  return static_cast<std::uint8_t>(spec << 5);
}

// Initiate frame with 1..4 bytes of expedited data, size indicated (n = 4 - len).
CanFrame expedited(std::uint32_t id, std::uint8_t spec, Multiplexer mux, const std::uint8_t* data,
                   std::size_t len) noexcept {
  len = std::clamp<std::size_t>(len, 1, kSdoExpeditedMax);
  const auto n = static_cast<std::uint8_t>((kSdoExpeditedMax - len) << 2);
  CanFrame f =
      with_mux(id, static_cast<std::uint8_t>(cs(spec) | n | kExpedited | kSizeIndicated), mux);
  std::copy_n(data, len, &f.data[4]);
  return f;
}

CanFrame sized(std::uint32_t id, std::uint8_t spec, Multiplexer mux, std::uint32_t size) noexcept {
  CanFrame f = with_mux(id, static_cast<std::uint8_t>(cs(spec) | kSizeIndicated), mux);
  put<std::uint32_t>(&f.data[4], size);
  return f;
}

// Segment with 0..7 bytes (n = 7 - len, bits 3..1).
CanFrame segment(std::uint32_t id, std::uint8_t spec, bool toggle, const std::uint8_t* data,
                 std::size_t len, bool last) noexcept {
  len = std::min(len, kSdoSegmentMax);
  const auto n = static_cast<std::uint8_t>((kSdoSegmentMax - len) << 1);
  CanFrame f = frame(id, static_cast<std::uint8_t>(cs(spec) | (toggle ? kToggle : 0) | n |
                                                   (last ? kLastSegment : 0)));
  if (len > 0) std::copy_n(data, len, &f.data[1]);
  return f;
}

CanFrame abort_frame(std::uint32_t id, Multiplexer mux, std::uint32_t code) noexcept {
  CanFrame f = with_mux(id, cs(kCsAbort), mux);
  put<std::uint32_t>(&f.data[4], code);
  return f;
}

template <class Msg>
void read_mux(const CanFrame& f, Msg& m) noexcept {
  m.mux.index = get<std::uint16_t>(&f.data[1]);
  m.mux.sub = f.data[3];
}

// Initiate with e/s/n flags: download initiate request, upload initiate response.
template <class Msg>
void read_initiate(const CanFrame& f, Msg& m) noexcept {
  read_mux(f, m);
  const std::uint8_t b = f.data[0];
  m.expedited = (b & kExpedited) != 0;
  m.size_indicated = (b & kSizeIndicated) != 0;
  if (m.expedited) {
    // Without size indication the whole 4-byte field is data (CiA 301: "d contains unspecified
    // number of bytes"); the receiver then knows the length from the object's type.
    m.data_len = m.size_indicated ? kSdoExpeditedMax - ((b >> 2) & 0x3u) : kSdoExpeditedMax;
    m.size = static_cast<std::uint32_t>(m.data_len);
    std::copy_n(&f.data[4], m.data_len, m.data.begin());
  } else if (m.size_indicated) {
    m.size = get<std::uint32_t>(&f.data[4]);
  }
}

template <class Msg>
void read_segment(const CanFrame& f, Msg& m) noexcept {
  const std::uint8_t b = f.data[0];
  m.toggle = (b & kToggle) != 0;
  m.last = (b & kLastSegment) != 0;
  m.data_len = kSdoSegmentMax - ((b >> 1) & 0x7u);
  std::copy_n(&f.data[1], m.data_len, m.data.begin());
}

template <class Msg>
void read_abort(const CanFrame& f, Msg& m) noexcept {
  read_mux(f, m);
  m.abort_code = get<std::uint32_t>(&f.data[4]);
}

bool sdo_shaped(const CanFrame& f, Function expected) noexcept {
  return classify(f.id).function == expected && !f.rtr && f.len == 8;
}

}  // namespace

const char* sdo_abort_text(std::uint32_t code) noexcept {
  using namespace sdo_abort;
  switch (code) {
    case kToggleNotAlternated:
      return "toggle bit not alternated";
    case kTimeout:
      return "SDO protocol timed out";
    case kInvalidCommand:
      return "client/server command specifier not valid or unknown";
    case kInvalidBlockSize:
      return "invalid block size";
    case kInvalidSequence:
      return "invalid sequence number";
    case kCrcError:
      return "CRC error";
    case kOutOfMemory:
      return "out of memory";
    case kUnsupportedAccess:
      return "unsupported access to an object";
    case kWriteOnly:
      return "attempt to read a write-only object";
    case kReadOnly:
      return "attempt to write a read-only object";
    case kNoObject:
      return "object does not exist in the object dictionary";
    case kCannotMap:
      return "object cannot be mapped to the PDO";
    case kPdoLengthExceeded:
      return "number and length of the objects to be mapped would exceed the PDO length";
    case kParameterIncompatible:
      return "general parameter incompatibility";
    case kInternalIncompatible:
      return "general internal incompatibility in the device";
    case kHardwareError:
      return "access failed due to a hardware error";
    case kTypeLengthMismatch:
      return "data type does not match, length of service parameter does not match";
    case kTypeLengthTooHigh:
      return "data type does not match, length of service parameter too high";
    case kTypeLengthTooLow:
      return "data type does not match, length of service parameter too low";
    case kNoSubIndex:
      return "sub-index does not exist";
    case kValueRange:
      return "value range of parameter exceeded";
    case kValueTooHigh:
      return "value of parameter written too high";
    case kValueTooLow:
      return "value of parameter written too low";
    case kMaxBelowMin:
      return "maximum value is less than minimum value";
    case kResourceUnavailable:
      return "resource not available: SDO connection";
    case kGeneralError:
      return "general error";
    case kCannotStore:
      return "data cannot be transferred or stored to the application";
    case kCannotStoreLocalControl:
      return "data cannot be transferred or stored to the application because of local control";
    case kCannotStoreDeviceState:
      return "data cannot be transferred or stored to the application because of the present "
             "device state";
    case kNoDictionary:
      return "object dictionary dynamic generation failed or no object dictionary is present";
    case kNoData:
      return "no data available";
    default:
      return "unknown SDO abort code";
  }
}

CanFrame sdo_download_expedited(NodeId node, Multiplexer mux, const std::uint8_t* data,
                                std::size_t len) noexcept {
  return expedited(sdo_rx_id(node), kCcsDownloadInitiate, mux, data, len);
}
CanFrame sdo_download_initiate(NodeId node, Multiplexer mux, std::uint32_t size) noexcept {
  return sized(sdo_rx_id(node), kCcsDownloadInitiate, mux, size);
}
CanFrame sdo_download_segment(NodeId node, bool toggle, const std::uint8_t* data, std::size_t len,
                              bool last) noexcept {
  return segment(sdo_rx_id(node), kCcsDownloadSegment, toggle, data, len, last);
}
CanFrame sdo_upload_initiate(NodeId node, Multiplexer mux) noexcept {
  return with_mux(sdo_rx_id(node), cs(kCcsUploadInitiate), mux);
}
CanFrame sdo_upload_segment_request(NodeId node, bool toggle) noexcept {
  return frame(sdo_rx_id(node),
               static_cast<std::uint8_t>(cs(kCcsUploadSegment) | (toggle ? kToggle : 0)));
}
CanFrame sdo_client_abort(NodeId node, Multiplexer mux, std::uint32_t code) noexcept {
  return abort_frame(sdo_rx_id(node), mux, code);
}

CanFrame sdo_download_initiate_response(NodeId node, Multiplexer mux) noexcept {
  return with_mux(sdo_tx_id(node), cs(kScsDownloadInitiate), mux);
}
CanFrame sdo_download_segment_response(NodeId node, bool toggle) noexcept {
  return frame(sdo_tx_id(node),
               static_cast<std::uint8_t>(cs(kScsDownloadSegment) | (toggle ? kToggle : 0)));
}
CanFrame sdo_upload_expedited_response(NodeId node, Multiplexer mux, const std::uint8_t* data,
                                       std::size_t len) noexcept {
  return expedited(sdo_tx_id(node), kScsUploadInitiate, mux, data, len);
}
CanFrame sdo_upload_initiate_response(NodeId node, Multiplexer mux, std::uint32_t size) noexcept {
  return sized(sdo_tx_id(node), kScsUploadInitiate, mux, size);
}
CanFrame sdo_upload_segment_response(NodeId node, bool toggle, const std::uint8_t* data,
                                     std::size_t len, bool last) noexcept {
  return segment(sdo_tx_id(node), kScsUploadSegment, toggle, data, len, last);
}
CanFrame sdo_server_abort(NodeId node, Multiplexer mux, std::uint32_t code) noexcept {
  return abort_frame(sdo_tx_id(node), mux, code);
}

std::optional<SdoRequest> decode_sdo_request(const CanFrame& f) noexcept {
  if (!sdo_shaped(f, Function::sdo_rx)) return std::nullopt;
  SdoRequest m;
  switch (f.data[0] >> 5) {
    case kCcsDownloadInitiate:
      m.type = SdoRequestType::download_initiate;
      read_initiate(f, m);
      return m;
    case kCcsDownloadSegment:
      m.type = SdoRequestType::download_segment;
      read_segment(f, m);
      return m;
    case kCcsUploadInitiate:
      m.type = SdoRequestType::upload_initiate;
      read_mux(f, m);
      return m;
    case kCcsUploadSegment:
      m.type = SdoRequestType::upload_segment;
      m.toggle = (f.data[0] & kToggle) != 0;
      return m;
    case kCsAbort:
      m.type = SdoRequestType::abort;
      read_abort(f, m);
      return m;
    default:
      return std::nullopt;  // block transfers (5, 6) are not supported
  }
}

std::optional<SdoResponse> decode_sdo_response(const CanFrame& f) noexcept {
  if (!sdo_shaped(f, Function::sdo_tx)) return std::nullopt;
  SdoResponse m;
  switch (f.data[0] >> 5) {
    case kScsDownloadInitiate:
      m.type = SdoResponseType::download_initiate;
      read_mux(f, m);
      return m;
    case kScsDownloadSegment:
      m.type = SdoResponseType::download_segment;
      m.toggle = (f.data[0] & kToggle) != 0;
      return m;
    case kScsUploadInitiate:
      m.type = SdoResponseType::upload_initiate;
      read_initiate(f, m);
      return m;
    case kScsUploadSegment:
      m.type = SdoResponseType::upload_segment;
      read_segment(f, m);
      return m;
    case kCsAbort:
      m.type = SdoResponseType::abort;
      read_abort(f, m);
      return m;
    default:
      return std::nullopt;
  }
}

}  // namespace rig::canopen
