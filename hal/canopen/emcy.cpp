#include "canopen/emcy.hpp"

#include <algorithm>

#include "canopen/bytes.hpp"

namespace rig::canopen {

CanFrame encode_emcy(const Emcy& emcy) noexcept {
  CanFrame f;
  f.id = emcy_id(emcy.node);
  f.len = 8;
  put<std::uint16_t>(&f.data[0], emcy.error_code);
  f.data[2] = emcy.error_register;
  std::copy(emcy.manufacturer.begin(), emcy.manufacturer.end(), &f.data[3]);
  return f;
}

std::optional<Emcy> decode_emcy(const CanFrame& f) noexcept {
  const CobInfo info = classify(f.id);
  if (info.function != Function::emcy || f.rtr || f.len != 8) return std::nullopt;
  Emcy e;
  e.node = info.node;
  e.error_code = get<std::uint16_t>(&f.data[0]);
  e.error_register = f.data[2];
  std::copy_n(&f.data[3], e.manufacturer.size(), e.manufacturer.begin());
  return e;
}

const char* emcy_text(std::uint16_t code) noexcept {
  switch (code) {
    case 0x0000:
      return "error reset or no error";
    case 0x1000:
      return "generic error";
    case 0x2310:
      return "continuous over-current";
    case 0x2320:
      return "short circuit at outputs";
    case 0x3210:
      return "DC link over-voltage";
    case 0x3220:
      return "DC link under-voltage";
    case 0x4210:
      return "excess temperature device";
    case 0x4310:
      return "excess temperature drive";
    case 0x5530:
      return "data storage (non-volatile memory) error";
    case 0x6010:
      return "software reset (watchdog)";
    case 0x7121:
      return "motor blocked";
    case 0x7305:
      return "incremental sensor 1 fault";
    case 0x8110:
      return "CAN overrun (objects lost)";
    case 0x8120:
      return "CAN in error passive mode";
    case 0x8130:
      return "life guard or heartbeat error";
    case 0x8140:
      return "recovered from bus off";
    case 0x8400:
      return "velocity speed controller (over-speed)";
    case 0x8611:
      return "following error";
    default:
      break;
  }
  switch (code >> 12) {
    case 0x2:
      return "current";
    case 0x3:
      return "voltage";
    case 0x4:
      return "temperature";
    case 0x5:
      return "device hardware";
    case 0x6:
      return "device software";
    case 0x7:
      return "additional modules";
    case 0x8:
      return "monitoring";
    case 0x9:
      return "external error";
    case 0xF:
      return (code >> 8) == 0xFF ? "device specific" : "additional functions";
    default:
      return "generic error";
  }
}

}  // namespace rig::canopen
