#include "app/control_protocol.hpp"

#include <charconv>
#include <cmath>

namespace rig::app::protocol {

namespace {

// yaml-cpp tags a quoted scalar "!" and a plain one "?": only plain scalars may be JSON's
// numbers, booleans and null.
bool plain(const YAML::Node& n) {
  return n.Tag() != "!";
}

bool is_null_scalar(const std::string& s) {
  return s == "null" || s == "~" || s.empty();
}

std::optional<double> as_number(const std::string& s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

void write(telemetry::JsonWriter& w, const YAML::Node& n) {
  if (n.IsMap()) {
    w.begin_object();
    for (const auto& kv : n) {
      w.key(kv.first.Scalar());
      write(w, kv.second);
    }
    w.end_object();
  } else if (n.IsSequence()) {
    w.begin_array();
    for (const auto& item : n) write(w, item);
    w.end_array();
  } else if (!n.IsDefined() || n.IsNull()) {
    w.null();
  } else {
    const std::string& s = n.Scalar();
    if (plain(n)) {
      std::int64_t i = 0;
      const char* end = s.data() + s.size();
      if (const auto [p, ec] = std::from_chars(s.data(), end, i); ec == std::errc() && p == end) {
        w.value(i);
        return;
      }
      if (const auto d = as_number(s)) {
        w.value(*d);
        return;
      }
      if (s == "true" || s == "false") {
        w.value(s == "true");
        return;
      }
      if (is_null_scalar(s)) {
        w.null();
        return;
      }
    }
    w.value(std::string_view(s));
  }
}

}  // namespace

std::string_view name(ErrorCode c) noexcept {
  switch (c) {
    case ErrorCode::bad_json:
      return "bad_json";
    case ErrorCode::unknown_command:
      return "unknown_command";
    case ErrorCode::bad_argument:
      return "bad_argument";
    case ErrorCode::refused:
      return "refused";
    case ErrorCode::unauthorised:
      return "unauthorised";
    case ErrorCode::not_implemented:
      return "not_implemented";
    case ErrorCode::busy:
      return "busy";
  }
  return "?";
}

std::string one_line(const telemetry::JsonWriter& w) {
  // Outside strings JsonWriter adds only newlines, indentation and the space after a key's
  // colon; inside them every quote is escaped, so a quote not preceded by a backslash toggles.
  const std::string& in = w.str();
  std::string out;
  out.reserve(in.size());
  bool in_string = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < in.size()) {
        out += in[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '\n' || c == ' ') continue;
    if (c == '"') in_string = true;
    out += c;
  }
  return out;
}

std::string members(const telemetry::JsonWriter& w) {
  const std::string obj = one_line(w);
  if (obj.size() <= 2) return {};
  return "," + obj.substr(1, obj.size() - 2);
}

std::string to_json(const YAML::Node& node) {
  telemetry::JsonWriter w;
  write(w, node);
  return one_line(w);
}

Parsed parse_request(std::string_view line) {
  Parsed out;
  YAML::Node body;
  try {
    body = YAML::Load(std::string(line));
  } catch (const YAML::Exception& e) {
    out.error = ParseError{ErrorCode::bad_json, "not JSON: " + std::string(e.msg), "null"};
    return out;
  }
  if (!body.IsMap()) {
    out.error = ParseError{ErrorCode::bad_json, "a request is one JSON object per line", "null"};
    return out;
  }
  Request r;
  r.id_json = body["id"] ? to_json(body["id"]) : "null";
  const YAML::Node v = body["v"];
  if (!v || !v.IsScalar() || v.Scalar() != std::to_string(kVersion)) {
    out.error =
        ParseError{ErrorCode::bad_argument,
                   "\"v\" must be " + std::to_string(kVersion) + " (protocol version)", r.id_json};
    return out;
  }
  const YAML::Node cmd = body["cmd"];
  if (!cmd || !cmd.IsScalar() || cmd.Scalar().empty()) {
    out.error = ParseError{ErrorCode::bad_argument, "\"cmd\" must name a command", r.id_json};
    return out;
  }
  r.cmd = cmd.Scalar();
  r.body = body;
  out.request = std::move(r);
  return out;
}

std::string ok_reply(const std::string& id_json, std::string_view fields) {
  std::string s = "{\"v\":" + std::to_string(kVersion) + ",\"id\":" + id_json + ",\"ok\":true";
  s += fields;
  s += "}\n";
  return s;
}

std::string error_reply(const std::string& id_json, ErrorCode code, std::string_view message) {
  return "{\"v\":" + std::to_string(kVersion) + ",\"id\":" + id_json +
         ",\"ok\":false,\"error\":{\"code\":\"" + std::string(name(code)) +
         "\",\"message\":" + telemetry::json_quote(message) + "}}\n";
}

std::optional<std::string> text_arg(const YAML::Node& body, const char* key, std::string& out,
                                    bool required) {
  const YAML::Node n = body[key];
  if (!n || n.IsNull()) {
    if (required) return std::string("missing argument \"") + key + "\"";
    return std::nullopt;
  }
  if (!n.IsScalar()) return std::string("\"") + key + "\" must be a string";
  out = n.Scalar();
  return std::nullopt;
}

std::optional<std::string> bool_arg(const YAML::Node& body, const char* key, bool& out) {
  const YAML::Node n = body[key];
  if (!n || n.IsNull()) return std::nullopt;
  if (!n.IsScalar() || !plain(n) || (n.Scalar() != "true" && n.Scalar() != "false")) {
    return std::string("\"") + key + "\" must be true or false";
  }
  out = n.Scalar() == "true";
  return std::nullopt;
}

std::optional<std::string> number_arg(const YAML::Node& body, const char* key, double& out) {
  const YAML::Node n = body[key];
  if (!n || n.IsNull()) return std::nullopt;
  const auto d = n.IsScalar() && plain(n) ? as_number(n.Scalar()) : std::nullopt;
  if (!d) return std::string("\"") + key + "\" must be a number";
  out = *d;
  return std::nullopt;
}

}  // namespace rig::app::protocol
