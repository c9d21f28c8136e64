#pragma once
// Optional keys. Workaround: Reader::value() returns a defined null node for a missing key, so
// r.number(key, range, fallback) reports "expected a number, got nothing" for a key that is
// simply absent. has() plus a required read behaves as the fallback form should; replace these
// with the Reader's own fallbacks once src/config/reader.cpp is fixed.

#include <string>
#include <string_view>

#include "rig/config.hpp"

namespace rig::reference::detail {

inline double number_or(config::Reader& r, std::string_view key, config::Range range,
                        double fallback) {
  return r.has(key) ? r.number(key, range) : fallback;
}

inline bool boolean_or(config::Reader& r, std::string_view key, bool fallback) {
  return r.has(key) ? r.boolean(key) : fallback;
}

inline std::string text_or(config::Reader& r, std::string_view key, std::string fallback) {
  return r.has(key) ? r.text(key) : fallback;
}

}  // namespace rig::reference::detail
