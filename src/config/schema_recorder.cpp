#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "rig/config_schema.hpp"

namespace rig::config {

// ---- Json ----------------------------------------------------------------------------------

Json& Json::operator[](std::string_view key) {
  if (std::holds_alternative<std::monostate>(v_)) v_ = Object{};
  auto& members = std::get<Object>(v_);
  for (auto& [k, v] : members) {
    if (k == key) return v;
  }
  members.emplace_back(std::string(key), Json());
  return members.back().second;
}

const Json* Json::find(std::string_view key) const {
  if (!is_object()) return nullptr;
  for (const auto& [k, v] : std::get<Object>(v_)) {
    if (k == key) return &v;
  }
  return nullptr;
}

Json* Json::find(std::string_view key) {
  return const_cast<Json*>(static_cast<const Json&>(*this).find(key));
}

void Json::push_back(Json v) {
  if (std::holds_alternative<std::monostate>(v_)) v_ = Array{};
  std::get<Array>(v_).push_back(std::move(v));
}

const Json::Array& Json::items() const {
  return std::get<Array>(v_);
}

const Json::Object& Json::members() const {
  return std::get<Object>(v_);
}

namespace {

void quote(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  out += '"';
}

template <class T>
void number_text(std::string& out, T v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? end : buf);
}

}  // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
  const auto newline = [&](int d) {
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  if (std::holds_alternative<std::monostate>(v_)) {
    out += "null";
  } else if (const bool* b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (const double* d = std::get_if<double>(&v_)) {
    if (!std::isfinite(*d)) throw std::invalid_argument("JSON has no non-finite numbers");
    number_text(out, *d);
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v_)) {
    number_text(out, *i);
  } else if (const std::string* s = std::get_if<std::string>(&v_)) {
    quote(out, *s);
  } else if (const Array* a = std::get_if<Array>(&v_)) {
    // Lists of scalars (enums, defaults) on one line; lists of schemas one per line.
    const bool flat = std::none_of(a->begin(), a->end(),
                                   [](const Json& j) { return j.is_array() || j.is_object(); });
    out += '[';
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k > 0) out += flat ? ", " : ",";
      if (!flat) newline(depth + 1);
      (*a)[k].dump_to(out, indent, depth + 1);
    }
    if (!flat && !a->empty()) newline(depth);
    out += ']';
  } else {
    const auto& o = std::get<Object>(v_);
    out += '{';
    for (std::size_t k = 0; k < o.size(); ++k) {
      if (k > 0) out += ',';
      newline(depth + 1);
      quote(out, o[k].first);
      out += ": ";
      o[k].second.dump_to(out, indent, depth + 1);
    }
    if (!o.empty()) newline(depth);
    out += '}';
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

// ---- SchemaObject --------------------------------------------------------------------------

SchemaDecl& SchemaObject::declare(SchemaDecl d) {
  for (auto& e : decls) {
    if (e.key == d.key && e.kind == SchemaKind::object_or_file &&
        (d.kind == SchemaKind::text || d.kind == SchemaKind::object)) {
      return e;
    }
  }
  decls.push_back(std::move(d));
  return decls.back();
}

std::shared_ptr<SchemaObject> SchemaObject::add_child(std::string_view key,
                                                      std::string child_path) {
  auto child = std::make_shared<SchemaObject>();
  child->path = std::move(child_path);
  for (auto it = decls.rbegin(); it != decls.rend(); ++it) {
    if (it->key == key) {
      it->children.push_back(child);
      return child;
    }
  }
  return child;  // not declared here (cannot happen through Reader): recorded nowhere
}

bool SchemaObject::has_error(std::string_view key) const {
  return std::find(errored.begin(), errored.end(), key) != errored.end();
}

const SchemaDecl* SchemaObject::decl(std::string_view key) const {
  for (const auto& d : decls) {
    if (d.key == key) return &d;
  }
  return nullptr;
}

// ---- SchemaRecorder ------------------------------------------------------------------------

SchemaRecorder::SchemaRecorder(std::vector<std::string> discriminators)
    : discriminators_(std::move(discriminators)) {}

std::shared_ptr<SchemaObject> SchemaRecorder::begin_document(const std::string& name) {
  auto doc = std::make_shared<SchemaObject>();
  doc->path = name;
  documents_.push_back(doc);
  return doc;
}

namespace {

constexpr double kUnbounded = 1e299;  // Range's lo/hi beyond this mean "no bound"

std::set<std::string> key_set(const std::vector<const SchemaObject*>& maps) {
  std::set<std::string> keys;
  for (const auto* m : maps) {
    for (const auto& d : m->decls) keys.insert(d.key);
  }
  return keys;
}

// A default only when every declaration has the same one.
std::optional<Json> common_default(const std::vector<const SchemaDecl*>& decls) {
  if (decls.empty() || !decls.front()->fallback) return std::nullopt;
  for (const auto* d : decls) {
    if (!d->fallback || !(*d->fallback == *decls.front()->fallback)) return std::nullopt;
  }
  return decls.front()->fallback;
}

// The loosest of the ranges: every value some declaration accepts is valid.
void put_range(Json& s, const std::vector<const SchemaDecl*>& decls) {
  Range r = decls.front()->range;
  for (const auto* d : decls) {
    if (d->range.lo < r.lo || (d->range.lo == r.lo && !d->range.lo_open)) {
      r.lo_open = d->range.lo == r.lo ? false : d->range.lo_open;
      r.lo = d->range.lo;
    }
    if (d->range.hi > r.hi || (d->range.hi == r.hi && !d->range.hi_open)) {
      r.hi_open = d->range.hi == r.hi ? false : d->range.hi_open;
      r.hi = d->range.hi;
    }
  }
  if (r.lo > -kUnbounded) s[r.lo_open ? "exclusiveMinimum" : "minimum"] = Json(r.lo);
  if (r.hi < kUnbounded) s[r.hi_open ? "exclusiveMaximum" : "maximum"] = Json(r.hi);
}

void put_sizes(Json& s, const std::vector<const SchemaDecl*>& decls, const char* min_key,
               const char* max_key) {
  std::size_t lo = decls.front()->min_size;
  std::size_t hi = decls.front()->max_size;
  for (const auto* d : decls) {
    lo = std::min(lo, d->min_size);
    hi = std::max(hi, d->max_size);
  }
  if (lo > 0) s[min_key] = Json(static_cast<std::int64_t>(lo));
  if (hi < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    s[max_key] = Json(static_cast<std::int64_t>(hi));
  }
}

// Reader::text reads any scalar as its text (`name: 1` is the name "1").
Json scalar_types() {
  Json types = Json::array();
  for (const char* t : {"string", "number", "boolean"}) types.push_back(Json(t));
  return types;
}

std::vector<const SchemaObject*> children_of(const std::vector<const SchemaDecl*>& decls) {
  std::vector<const SchemaObject*> out;
  for (const auto* d : decls) {
    for (const auto& c : d->children) out.push_back(c.get());
  }
  return out;
}

void collect_includes(const SchemaObject& m, std::string_view key,
                      std::vector<const SchemaObject*>& out) {
  for (const auto& d : m.decls) {
    if (d.kind == SchemaKind::object_or_file && d.key == key) {
      for (const auto& c : d.children) out.push_back(c.get());
    }
    for (const auto& c : d.children) collect_includes(*c, key, out);
  }
}

}  // namespace

std::vector<const SchemaObject*> SchemaRecorder::includes(std::string_view key) const {
  std::vector<const SchemaObject*> out;
  for (const auto& doc : documents_) collect_includes(*doc, key, out);
  return out;
}

Json SchemaRecorder::merge_key(const std::vector<const SchemaDecl*>& all) const {
  std::vector<SchemaKind> kinds;
  for (const auto* d : all) {
    if (std::find(kinds.begin(), kinds.end(), d->kind) == kinds.end()) kinds.push_back(d->kind);
  }
  Json alternatives = Json::array();
  for (const auto kind : kinds) {
    std::vector<const SchemaDecl*> decls;
    for (const auto* d : all) {
      if (d->kind == kind) decls.push_back(d);
    }
    Json s = Json::object();
    switch (kind) {
      case SchemaKind::number:
        s["type"] = "number";
        put_range(s, decls);
        break;
      case SchemaKind::integer: {
        s["type"] = "integer";
        std::int64_t lo = decls.front()->int_lo;
        std::int64_t hi = decls.front()->int_hi;
        for (const auto* d : decls) {
          lo = std::min(lo, d->int_lo);
          hi = std::max(hi, d->int_hi);
        }
        if (lo > std::numeric_limits<std::int64_t>::min()) s["minimum"] = Json(lo);
        if (hi < std::numeric_limits<std::int64_t>::max()) s["maximum"] = Json(hi);
        break;
      }
      case SchemaKind::boolean:
        s["type"] = "boolean";
        break;
      case SchemaKind::text:
        s["type"] = scalar_types();
        break;
      case SchemaKind::numbers: {
        s["type"] = "array";
        Json item = Json::object();
        item["type"] = "number";
        put_range(item, decls);
        s["items"] = std::move(item);
        put_sizes(s, decls, "minItems", "maxItems");
        break;
      }
      case SchemaKind::texts: {
        s["type"] = "array";
        Json item = Json::object();
        item["type"] = scalar_types();
        s["items"] = std::move(item);
        put_sizes(s, decls, "minItems", "maxItems");
        break;
      }
      case SchemaKind::choice: {
        Json names = Json::array();
        std::vector<std::string> seen;
        for (const auto* d : decls) {
          for (const auto& c : d->choices) {
            if (std::find(seen.begin(), seen.end(), c) != seen.end()) continue;
            seen.push_back(c);
            names.push_back(Json(c));
          }
        }
        s["enum"] = std::move(names);
        break;
      }
      case SchemaKind::raw:
        break;  // {}: anything, read elsewhere
      case SchemaKind::object: {
        const auto maps = children_of(decls);
        if (maps.empty()) {
          s["type"] = "object";
        } else {
          s = merge(maps);
        }
        break;
      }
      case SchemaKind::list: {
        s["type"] = "array";
        const auto maps = children_of(decls);
        if (maps.empty()) {
          Json item = Json::object();
          item["type"] = "object";
          s["items"] = std::move(item);
        } else {
          s["items"] = merge(maps);
        }
        put_sizes(s, decls, "minItems", "maxItems");
        break;
      }
      case SchemaKind::object_or_file: {
        const auto maps = children_of(decls);
        Json file = Json::object();
        file["type"] = "string";
        file["description"] = "a YAML file holding this map, relative to this file";
        Json inline_map = Json::object();
        if (maps.empty()) {
          inline_map["type"] = "object";
        } else {
          inline_map = merge(maps);
        }
        Json any = Json::array();
        any.push_back(std::move(file));
        any.push_back(std::move(inline_map));
        s["anyOf"] = std::move(any);
        break;
      }
    }
    if (kind != SchemaKind::object && kind != SchemaKind::list &&
        kind != SchemaKind::object_or_file) {
      if (auto d = common_default(decls)) s["default"] = std::move(*d);
    }
    alternatives.push_back(std::move(s));
  }
  if (alternatives.items().size() == 1) return alternatives.items().front();
  Json s = Json::object();
  s["anyOf"] = std::move(alternatives);
  return s;
}

Json SchemaRecorder::merge_plain(const std::vector<const SchemaObject*>& maps) const {
  std::vector<std::string> keys;
  for (const auto* m : maps) {
    for (const auto& d : m->decls) {
      if (std::find(keys.begin(), keys.end(), d.key) == keys.end()) keys.push_back(d.key);
    }
  }
  Json properties = Json::object();
  Json required = Json::array();
  for (const auto& key : keys) {
    std::vector<const SchemaDecl*> decls;
    bool always_required = true;
    for (const auto* m : maps) {
      bool required_here = false;
      for (const auto& d : m->decls) {
        if (d.key != key) continue;
        decls.push_back(&d);
        required_here = required_here || d.required;
      }
      always_required = always_required && required_here;
    }
    properties[key] = merge_key(decls);
    if (always_required) required.push_back(Json(key));
  }
  Json s = Json::object();
  s["type"] = "object";
  s["properties"] = std::move(properties);
  if (!required.items().empty()) s["required"] = std::move(required);
  s["additionalProperties"] = false;
  return s;
}

Json SchemaRecorder::merge(const std::vector<const SchemaObject*>& maps) const {
  for (const auto& key : discriminators_) {
    const bool everywhere = std::all_of(maps.begin(), maps.end(), [&](const SchemaObject* m) {
      const auto* d = m->decl(key);
      return d && (d->kind == SchemaKind::text || d->kind == SchemaKind::choice);
    });
    if (!everywhere) continue;
    // Maps by the discriminator's value, in order of first appearance; a map whose
    // discriminator was refused shows no valid branch.
    std::vector<std::pair<std::string, std::vector<const SchemaObject*>>> groups;
    for (const auto* m : maps) {
      if (m->has_error(key)) continue;
      const std::string& v = m->decl(key)->value;
      auto it =
          std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == v; });
      if (it == groups.end()) {
        groups.emplace_back(v, std::vector<const SchemaObject*>{});
        it = groups.end() - 1;
      }
      it->second.push_back(m);
    }
    if (groups.empty()) continue;
    const auto* first = maps.front()->decl(key);
    const bool shapes_differ = std::any_of(groups.begin(), groups.end(), [&](const auto& g) {
      return key_set(g.second) != key_set(groups.front().second);
    });
    // A choice that leaves the other keys alone is an ordinary enum.
    if (first->kind == SchemaKind::choice && !shapes_differ) continue;

    std::vector<const SchemaDecl*> decls;
    for (const auto* m : maps) decls.push_back(m->decl(key));
    const auto fallback = common_default(decls);
    const bool required =
        std::all_of(decls.begin(), decls.end(), [](const SchemaDecl* d) { return d->required; });

    Json values = Json::array();
    Json branches = Json::array();
    for (const auto& [value, group] : groups) {
      values.push_back(Json(value));
      Json condition = Json::object();
      condition["properties"][key]["const"] = Json(value);
      // An absent key takes the default, so the default's branch also matches without it.
      if (!(fallback && *fallback == Json(value))) {
        Json req = Json::array();
        req.push_back(Json(key));
        condition["required"] = std::move(req);
      }
      Json branch = Json::object();
      branch["if"] = std::move(condition);
      branch["then"] = merge_plain(group);
      branches.push_back(std::move(branch));
    }
    Json s = Json::object();
    s["type"] = "object";
    Json& disc = s["properties"][key];
    disc["enum"] = std::move(values);
    if (fallback) disc["default"] = *fallback;
    if (required) {
      Json req = Json::array();
      req.push_back(Json(key));
      s["required"] = std::move(req);
    }
    s["allOf"] = std::move(branches);
    return s;
  }
  return merge_plain(maps);
}

// ---- scope ---------------------------------------------------------------------------------

namespace {
thread_local std::shared_ptr<SchemaRecorder> active;
}  // namespace

RecordingScope::RecordingScope(std::shared_ptr<SchemaRecorder> recorder)
    : previous_(std::exchange(active, std::move(recorder))) {}

RecordingScope::~RecordingScope() {
  active = std::move(previous_);
}

std::shared_ptr<SchemaRecorder> active_recorder() {
  return active;
}

Json schema_document(std::string_view title, Json object_schema) {
  Json doc = Json::object();
  doc["$schema"] = "http://json-schema.org/draft-07/schema#";
  doc["title"] = Json(std::string(title));
  for (auto& [k, v] : object_schema.members()) doc[k] = v;
  return doc;
}

}  // namespace rig::config
