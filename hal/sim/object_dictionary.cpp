#include "sim/object_dictionary.hpp"

#include <algorithm>
#include <stdexcept>

#include "canopen/bytes.hpp"

namespace rig::sim {

namespace ab = canopen::sdo_abort;
using canopen::CanFrame;
using canopen::Multiplexer;
using canopen::SdoRequest;
using canopen::SdoRequestType;

std::size_t od_type_size(OdType type) noexcept {
  switch (type) {
    case OdType::u8:
    case OdType::i8:
      return 1;
    case OdType::u16:
    case OdType::i16:
      return 2;
    case OdType::u32:
    case OdType::i32:
      return 4;
    case OdType::string:
      break;
  }
  return 0;
}

std::size_t OdEntry::size() const noexcept {
  return type == OdType::string ? text_len : od_type_size(type);
}

OdEntry& ObjectDictionary::add(Multiplexer mux, OdType type, OdAccess access, std::uint64_t initial,
                               bool mappable) {
  // Entries are handed out by pointer: the storage must never reallocate.
  if (entries_.size() == entries_.capacity()) {
    throw std::logic_error("object dictionary: more entries than its declared capacity");
  }
  OdEntry e;
  e.mux = mux;
  e.type = type;
  e.access = access;
  e.mappable = mappable;
  e.initial = initial;
  e.value = initial;
  entries_.push_back(e);
  return entries_.back();
}

OdEntry& ObjectDictionary::add_string(Multiplexer mux, OdAccess access, std::string_view initial) {
  OdEntry& e = add(mux, OdType::string, access, 0);
  e.initial_text_len = std::min(initial.size(), kOdStringMax);
  std::copy_n(initial.data(), e.initial_text_len, e.initial_text.begin());
  e.text = e.initial_text;
  e.text_len = e.initial_text_len;
  return e;
}

OdEntry* ObjectDictionary::find(Multiplexer mux) noexcept {
  for (auto& e : entries_) {
    if (e.mux == mux) return &e;
  }
  return nullptr;
}

const OdEntry* ObjectDictionary::find(Multiplexer mux) const noexcept {
  for (const auto& e : entries_) {
    if (e.mux == mux) return &e;
  }
  return nullptr;
}

bool ObjectDictionary::has_index(std::uint16_t index) const noexcept {
  return std::any_of(entries_.begin(), entries_.end(),
                     [index](const OdEntry& e) { return e.mux.index == index; });
}

std::uint32_t ObjectDictionary::check_access(Multiplexer mux, bool for_write) const noexcept {
  const OdEntry* e = find(mux);
  if (e == nullptr) return has_index(mux.index) ? ab::kNoSubIndex : ab::kNoObject;
  if (for_write && !e->writable()) return ab::kReadOnly;
  if (!for_write && !e->readable()) return ab::kWriteOnly;
  return 0;
}

std::uint32_t ObjectDictionary::read(Multiplexer mux, std::uint8_t* out, std::size_t capacity,
                                     std::size_t& len) const noexcept {
  if (const auto code = check_access(mux, false)) return code;
  const OdEntry& e = *find(mux);
  len = std::min(e.size(), capacity);
  if (e.type == OdType::string) {
    std::copy_n(e.text.begin(), len, out);
  } else {
    canopen::put_le(out, e.value, len);
  }
  return 0;
}

std::uint32_t ObjectDictionary::write(Multiplexer mux, const std::uint8_t* data,
                                      std::size_t len) noexcept {
  if (const auto code = check_access(mux, true)) return code;
  OdEntry& e = *find(mux);
  if (e.type == OdType::string) {
    if (len > kOdStringMax) return ab::kTypeLengthTooHigh;
    if (hook_ != nullptr) {
      if (const auto code = hook_->check_write(e, len)) return code;
    }
    std::copy_n(data, len, e.text.begin());
    e.text_len = len;
    if (hook_ != nullptr) hook_->written(e);
    return 0;
  }
  const std::size_t size = od_type_size(e.type);
  if (len > size) return ab::kTypeLengthTooHigh;
  if (len < size) return ab::kTypeLengthTooLow;
  return write_value(e, canopen::get_le(data, size));
}

void ObjectDictionary::store(OdEntry& e, std::uint64_t value) noexcept {
  const std::size_t bits = 8 * od_type_size(e.type);
  e.value = bits >= 64 ? value : value & ((std::uint64_t{1} << bits) - 1);
}

std::uint32_t ObjectDictionary::write_value(OdEntry& e, std::uint64_t value) noexcept {
  if (hook_ != nullptr) {
    if (const auto code = hook_->check_write(e, value)) return code;
  }
  store(e, value);
  if (hook_ != nullptr) hook_->written(e);
  return 0;
}

void ObjectDictionary::reset(std::uint16_t first, std::uint16_t last) noexcept {
  for (auto& e : entries_) {
    if (e.mux.index < first || e.mux.index > last) continue;
    e.value = e.initial;
    e.text = e.initial_text;
    e.text_len = e.initial_text_len;
  }
}

// ---- SDO server ----

CanFrame SdoServer::abort(Multiplexer mux, std::uint32_t code) noexcept {
  phase_ = Phase::idle;
  return canopen::sdo_server_abort(node_, mux, code);
}

bool SdoServer::handle(const CanFrame& request, double now_s, CanFrame& response) noexcept {
  last_s_ = now_s;
  const auto r = canopen::decode_sdo_request(request);
  if (!r) {
    // An 8-byte frame with a command specifier this server does not know (block transfer,
    // reserved): CiA 301 table 22 "command specifier not valid or unknown".
    if (request.len != 8) return false;
    const Multiplexer mux{canopen::get<std::uint16_t>(&request.data[1]), request.data[3]};
    response = abort(mux, ab::kInvalidCommand);
    return true;
  }
  switch (r->type) {
    case SdoRequestType::abort:
      phase_ = Phase::idle;
      return false;
    case SdoRequestType::download_initiate:
      response = download_initiate(*r);
      return true;
    case SdoRequestType::download_segment:
      response = download_segment(*r);
      return true;
    case SdoRequestType::upload_initiate:
      response = upload_initiate(*r);
      return true;
    case SdoRequestType::upload_segment:
      response = upload_segment(*r);
      return true;
  }
  return false;
}

bool SdoServer::poll(double now_s, CanFrame& response) noexcept {
  if (phase_ == Phase::idle || now_s - last_s_ <= timeout_s_) return false;
  response = abort(mux_, ab::kTimeout);
  return true;
}

CanFrame SdoServer::download_initiate(const SdoRequest& r) noexcept {
  // A new initiate ends whatever transfer was under way (the client gave up on it).
  phase_ = Phase::idle;
  if (r.expedited) {
    const OdEntry* e = od_.find(r.mux);
    std::size_t len = r.data_len;
    // Without size indication the data field is all 4 bytes; a numeric object takes its own
    // width from it (CiA 301: "the size of the data is not indicated").
    if (!r.size_indicated && e != nullptr && e->type != OdType::string) {
      len = std::min(len, od_type_size(e->type));
    }
    if (const auto code = od_.write(r.mux, r.data.data(), len)) return abort(r.mux, code);
    return canopen::sdo_download_initiate_response(node_, r.mux);
  }
  if (const auto code = od_.check_access(r.mux, true)) return abort(r.mux, code);
  if (r.size_indicated && r.size > kBufferMax) return abort(r.mux, ab::kTypeLengthTooHigh);
  phase_ = Phase::downloading;
  mux_ = r.mux;
  length_ = 0;
  expected_ = r.size;
  size_indicated_ = r.size_indicated;
  toggle_ = false;
  return canopen::sdo_download_initiate_response(node_, r.mux);
}

CanFrame SdoServer::download_segment(const SdoRequest& r) noexcept {
  if (phase_ != Phase::downloading) return abort(mux_, ab::kInvalidCommand);
  if (r.toggle != toggle_) return abort(mux_, ab::kToggleNotAlternated);
  if (length_ + r.data_len > kBufferMax || (size_indicated_ && length_ + r.data_len > expected_)) {
    return abort(mux_, ab::kTypeLengthTooHigh);
  }
  std::copy_n(r.data.begin(), r.data_len, buffer_.begin() + static_cast<std::ptrdiff_t>(length_));
  length_ += r.data_len;
  const bool toggle = toggle_;
  toggle_ = !toggle_;
  if (!r.last) return canopen::sdo_download_segment_response(node_, toggle);
  phase_ = Phase::idle;
  if (size_indicated_ && length_ != expected_) return abort(mux_, ab::kTypeLengthMismatch);
  if (const auto code = od_.write(mux_, buffer_.data(), length_)) return abort(mux_, code);
  return canopen::sdo_download_segment_response(node_, toggle);
}

CanFrame SdoServer::upload_initiate(const SdoRequest& r) noexcept {
  phase_ = Phase::idle;
  std::size_t len = 0;
  if (const auto code = od_.read(r.mux, buffer_.data(), buffer_.size(), len)) {
    return abort(r.mux, code);
  }
  if (len > 0 && len <= canopen::kSdoExpeditedMax) {
    return canopen::sdo_upload_expedited_response(node_, r.mux, buffer_.data(), len);
  }
  // Longer (or empty) objects go segmented; an empty string is one last segment of 0 bytes.
  phase_ = Phase::uploading;
  mux_ = r.mux;
  length_ = len;
  offset_ = 0;
  toggle_ = false;
  return canopen::sdo_upload_initiate_response(node_, r.mux, static_cast<std::uint32_t>(len));
}

CanFrame SdoServer::upload_segment(const SdoRequest& r) noexcept {
  if (phase_ != Phase::uploading) return abort(mux_, ab::kInvalidCommand);
  if (r.toggle != toggle_) return abort(mux_, ab::kToggleNotAlternated);
  const std::size_t n = std::min(canopen::kSdoSegmentMax, length_ - offset_);
  const bool last = offset_ + n >= length_;
  const CanFrame f = canopen::sdo_upload_segment_response(
      node_, toggle_, buffer_.data() + static_cast<std::ptrdiff_t>(offset_), n, last);
  offset_ += n;
  toggle_ = !toggle_;
  if (last) phase_ = Phase::idle;
  return f;
}

}  // namespace rig::sim
