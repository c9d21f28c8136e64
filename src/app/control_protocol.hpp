#pragma once
// The control socket's wire format, version 1 (README "Running it as a service"): one JSON
// object per line each way.
//
//   request  {"v":1,"id":<any JSON value>,"cmd":"<name>", ...arguments}
//   reply    {"v":1,"id":<the request's id>,"ok":true, ...results}
//            {"v":1,"id":<id>,"ok":false,"error":{"code":"<code>","message":"..."}}
//   stream   {"v":1,"t_s":..,"values":{...}}   (subscribe)   {"v":1,"event":{...}}   (events)
//
// Requests are parsed with yaml-cpp: JSON is YAML 1.2's flow syntax, so no second parser is
// needed. A line that is not a YAML/JSON mapping is bad_json. Quoted scalars are strings;
// plain ones are numbers, true/false or null, as in JSON. Non-RT.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>

#include "telemetry/json_writer.hpp"

namespace rig::app::protocol {

inline constexpr int kVersion = 1;
// A request line longer than this is refused (bad_json) and the rest of it discarded.
inline constexpr std::size_t kMaxLineBytes = 64 * 1024;

enum class ErrorCode : unsigned char {
  bad_json,
  unknown_command,
  bad_argument,
  refused,
  unauthorised,
  not_implemented,
  busy,  // the daemon's command queue is full; retry
};
[[nodiscard]] std::string_view name(ErrorCode c) noexcept;

struct Request {
  YAML::Node body;      // the whole object
  std::string id_json;  // the id re-encoded as JSON ("null" when absent)
  std::string cmd;
};

struct ParseError {
  ErrorCode code = ErrorCode::bad_json;
  std::string message;
  std::string id_json = "null";
};

// One request line (without its newline). Exactly one of the two is set.
struct Parsed {
  std::optional<Request> request;
  std::optional<ParseError> error;
};
[[nodiscard]] Parsed parse_request(std::string_view line);

// `node` as JSON text (scalars typed as in parse_request).
[[nodiscard]] std::string to_json(const YAML::Node& node);

// The members of `w`'s finished top-level object as ",\"k\": v,..." on one line ("" when the
// object is empty), to append after a reply's fixed head.
[[nodiscard]] std::string members(const telemetry::JsonWriter& w);
// `w`'s output on one line without insignificant whitespace.
[[nodiscard]] std::string one_line(const telemetry::JsonWriter& w);

// Reply lines, newline included. `fields` is members() output or hand-made ",\"k\":v".
[[nodiscard]] std::string ok_reply(const std::string& id_json, std::string_view fields = {});
[[nodiscard]] std::string error_reply(const std::string& id_json, ErrorCode code,
                                      std::string_view message);

// Argument readers: the value, or an error message naming the argument.
[[nodiscard]] std::optional<std::string> text_arg(const YAML::Node& body, const char* key,
                                                  std::string& out, bool required);
[[nodiscard]] std::optional<std::string> bool_arg(const YAML::Node& body, const char* key,
                                                  bool& out);
[[nodiscard]] std::optional<std::string> number_arg(const YAML::Node& body, const char* key,
                                                    double& out);

}  // namespace rig::app::protocol
