#pragma once
// A minimal JSON emitter for the run report (non-RT). Strings are escaped per RFC 8259 (quote,
// backslash and every control character); numbers are written in the shortest form that parses
// back to the same double, and NaN or infinities -- which JSON cannot represent -- as null.
// Output is indented by two spaces per level.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rig::telemetry {

// The JSON string literal of `s`, quotes included.
std::string json_quote(std::string_view s);

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // Inside an object: the key of the next value.
  JsonWriter& key(std::string_view k);

  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double v);
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(bool v);
  JsonWriter& null();

  // Shorthand for key(k).value(v).
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    return key(k).value(v);
  }

  [[nodiscard]] const std::string& str() const noexcept { return out_; }

 private:
  void before_value();
  void open(char c);
  void close(char c);
  void newline();

  std::string out_;
  std::vector<bool> has_items_;  // one per open container
  bool after_key_ = false;
};

}  // namespace rig::telemetry
