#pragma once
// The simulated drive's object dictionary (CiA 301 §7.4) and the SDO server that gives the
// master access to it (CiA 301 §7.2.4). Entries are declared once at construction (non-RT);
// afterwards reads, writes and SDO transfers touch fixed storage only (RT-safe).
//
// A write through write() is checked in the order a real server checks it: object exists
// (0x06020000), sub-index exists (0x06090011), access (0x06010002 read only), length against
// the data type (0x06070012 too long, 0x06070013 too short), then the owner's OdHook may veto
// the value (value range, PDO mapping rules ...) before it is stored and reported as written.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "canopen/can_bus.hpp"
#include "canopen/cob_id.hpp"
#include "canopen/sdo.hpp"

namespace rig::sim {

enum class OdType : std::uint8_t { u8, u16, u32, i8, i16, i32, string };
enum class OdAccess : std::uint8_t { ro, rw, wo };

inline constexpr std::size_t kOdStringMax = 32;  // VISIBLE_STRING capacity, bytes

struct OdEntry {
  canopen::Multiplexer mux;
  OdType type = OdType::u8;
  OdAccess access = OdAccess::ro;
  bool mappable = false;      // may appear in a PDO mapping
  std::uint64_t value = 0;    // numeric types: the raw little-endian bits, zero-extended
  std::uint64_t initial = 0;  // restored by reset()
  std::array<char, kOdStringMax> text{};
  std::size_t text_len = 0;
  std::array<char, kOdStringMax> initial_text{};
  std::size_t initial_text_len = 0;

  // Bytes on the wire: the type's size, or the string's current length.
  [[nodiscard]] std::size_t size() const noexcept;
  [[nodiscard]] bool readable() const noexcept { return access != OdAccess::wo; }
  [[nodiscard]] bool writable() const noexcept { return access != OdAccess::ro; }
};

[[nodiscard]] std::size_t od_type_size(OdType type) noexcept;  // 0 for string

// The owner's view of writes: check_write may refuse a value with an abort code (0 = accept);
// written follows every accepted write (from SDO or an RPDO).
class OdHook {
 public:
  virtual ~OdHook() = default;
  [[nodiscard]] virtual std::uint32_t check_write(const OdEntry& entry,
                                                  std::uint64_t value) noexcept = 0;
  virtual void written(const OdEntry& entry) noexcept = 0;
};

class ObjectDictionary {
 public:
  // Non-RT. Declares an entry; `capacity` bounds the number of entries (storage never moves
  // afterwards, so entry pointers stay valid).
  explicit ObjectDictionary(std::size_t capacity = 96) { entries_.reserve(capacity); }
  OdEntry& add(canopen::Multiplexer mux, OdType type, OdAccess access, std::uint64_t initial,
               bool mappable = false);
  OdEntry& add_string(canopen::Multiplexer mux, OdAccess access, std::string_view initial);
  void set_hook(OdHook* hook) noexcept { hook_ = hook; }

  [[nodiscard]] OdEntry* find(canopen::Multiplexer mux) noexcept;
  [[nodiscard]] const OdEntry* find(canopen::Multiplexer mux) const noexcept;
  [[nodiscard]] bool has_index(std::uint16_t index) const noexcept;

  // SDO access. Both return 0 or the abort code. read copies at most `capacity` bytes.
  [[nodiscard]] std::uint32_t read(canopen::Multiplexer mux, std::uint8_t* out,
                                   std::size_t capacity, std::size_t& len) const noexcept;
  [[nodiscard]] std::uint32_t write(canopen::Multiplexer mux, const std::uint8_t* data,
                                    std::size_t len) noexcept;
  // Checks a write without storing (the SDO server asks before a segmented download).
  [[nodiscard]] std::uint32_t check_access(canopen::Multiplexer mux, bool for_write) const noexcept;

  // The application's own access (no access rights, no hook): raw numeric value.
  static void store(OdEntry& e, std::uint64_t value) noexcept;
  // A numeric value from an RPDO: the hook's check and written apply as for SDO; 0 or abort.
  [[nodiscard]] std::uint32_t write_value(OdEntry& e, std::uint64_t value) noexcept;

  // Every entry with first <= index <= last back to its initial value (NMT resets).
  void reset(std::uint16_t first, std::uint16_t last) noexcept;

 private:
  std::vector<OdEntry> entries_;
  OdHook* hook_ = nullptr;
};

// The SDO server of one node: expedited and segmented upload and download with toggle checks,
// aborts and a transfer timeout. One transfer at a time (as CiA 301's default SDO).
class SdoServer {
 public:
  static constexpr std::size_t kBufferMax = 64;

  SdoServer(ObjectDictionary& od, canopen::NodeId node, double timeout_s) noexcept
      : od_(od), node_(node), timeout_s_(timeout_s) {}

  // RT. One frame to 0x600 + node; true and `response` filled when the server answers (a
  // client abort gets no answer).
  [[nodiscard]] bool handle(const canopen::CanFrame& request, double now_s,
                            canopen::CanFrame& response) noexcept;
  // RT. True and an abort (0x05040000) in `response` when a segmented transfer waited longer
  // than the timeout for its next request.
  [[nodiscard]] bool poll(double now_s, canopen::CanFrame& response) noexcept;
  void reset() noexcept { phase_ = Phase::idle; }
  [[nodiscard]] bool busy() const noexcept { return phase_ != Phase::idle; }
  void set_node(canopen::NodeId node) noexcept { node_ = node; }

 private:
  enum class Phase : std::uint8_t { idle, downloading, uploading };
  canopen::CanFrame abort(canopen::Multiplexer mux, std::uint32_t code) noexcept;
  canopen::CanFrame download_initiate(const canopen::SdoRequest& r) noexcept;
  canopen::CanFrame download_segment(const canopen::SdoRequest& r) noexcept;
  canopen::CanFrame upload_initiate(const canopen::SdoRequest& r) noexcept;
  canopen::CanFrame upload_segment(const canopen::SdoRequest& r) noexcept;

  ObjectDictionary& od_;
  canopen::NodeId node_;
  double timeout_s_;
  Phase phase_ = Phase::idle;
  canopen::Multiplexer mux_{};
  std::array<std::uint8_t, kBufferMax> buffer_{};
  std::size_t length_ = 0;      // download: bytes received; upload: bytes in buffer_
  std::size_t offset_ = 0;      // upload: bytes sent
  std::uint32_t expected_ = 0;  // download: indicated size (0 = none)
  bool size_indicated_ = false;
  bool toggle_ = false;  // the toggle the next segment must carry
  double last_s_ = 0.0;
};

}  // namespace rig::sim
