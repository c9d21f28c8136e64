#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <unordered_map>

#include "rig/config.hpp"
#include "rig/config_schema.hpp"

namespace rig::config {

std::string Error::str() const {
  return where + ": " + key + ": " + message;
}

bool Range::contains(double v) const noexcept {
  if (!std::isfinite(v)) return false;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string Range::describe() const {
  std::ostringstream s;
  s.precision(10);
  const bool has_lo = lo > -1e299;
  const bool has_hi = hi < 1e299;
  if (has_lo && has_hi) {
    s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (has_lo) {
    s << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    s << (hi_open ? "< " : "<= ") << hi;
  } else {
    s << "finite";
  }
  return s.str();
}

namespace {

std::string mark_text(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string scalar_or_kind(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// "a[0].b" and "a.0.b" name the same key; overrides are matched on the dotted form.
std::string normalise_path(std::string path) {
  std::string out;
  for (char c : path) {
    if (c == '[') {
      out += '.';
    } else if (c != ']') {
      out += c;
    }
  }
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream s(normalise_path(path));
  std::string part;
  while (std::getline(s, part, '.')) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// An index part of an override path; nullopt when it does not fit a size_t (fuzz finding
// override-index-throws: std::stoul threw std::out_of_range out of the loader).
std::optional<std::size_t> parse_index(const std::string& s) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// A key path and the paths of the maps around it, innermost first: a.b.c, a.b, a.
std::vector<std::string> self_and_ancestors(const std::string& dotted) {
  std::vector<std::string> out{dotted};
  for (auto dot = dotted.rfind('.'); dot != std::string::npos && dot > 0;
       dot = dotted.rfind('.', dot - 1)) {
    out.push_back(dotted.substr(0, dot));
  }
  return out;
}

}  // namespace

Reader::Reader(YAML::Node node, std::string file, std::string path,
               std::shared_ptr<LoadContext> ctx)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), ctx_(std::move(ctx)) {
  if (ctx_ && ctx_->recorder && path_.empty()) record_ = ctx_->recorder->begin_document(file_);
}

SchemaDecl Reader::declaration(std::string_view key, bool required) const {
  SchemaDecl d;
  d.key = std::string(key);
  d.required = required;
  d.present = has(key);
  return d;
}

void Reader::record(SchemaDecl decl) {
  if (record_) record_->declare(std::move(decl));
}

void Reader::record_child(Reader& child, std::string_view key) const {
  if (record_) child.record_ = record_->add_child(key, child.path_);
}

std::string Reader::key_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (!key.empty() && key.front() == '[') return path_ + std::string(key);
  return path_ + "." + std::string(key);
}

std::string Reader::locate(const std::string& path, const YAML::Mark& mark) const {
  const std::string dotted = normalise_path(path);
  // The last matching override wins, as it was applied last.
  for (auto it = ctx_->overrides.rbegin(); it != ctx_->overrides.rend(); ++it) {
    if (dotted == it->path || dotted.starts_with(it->path + ".")) {
      return it->file.empty() ? it->origin : mark_text(it->file, mark);
    }
  }
  // No mark: a map an override created on its way (`--set foo.bar=1` without `foo` in the file),
  // or a key missing from one. The override below the nearest enclosing map is to blame.
  if (mark.is_null()) {
    for (const auto& p : self_and_ancestors(dotted)) {
      for (auto it = ctx_->overrides.rbegin(); it != ctx_->overrides.rend(); ++it) {
        if (it->path.starts_with(p + ".")) {
          return it->file.empty() ? it->origin : mark_text(it->file, mark);
        }
      }
    }
  }
  return mark_text(file_, mark);
}

std::string Reader::where(std::string_view key) const {
  const YAML::Node& map = node_;
  const YAML::Node n = map.IsMap() ? map[std::string(key)] : YAML::Node();
  return locate(key_path(key), map.IsMap() && n.IsDefined() ? n.Mark() : node_.Mark());
}

std::string Reader::locate_key(std::string_view key) const {
  return where(key) + ": " + key_path(key);
}

void Reader::fail(std::string_view key, std::string message) {
  // Recorded even when silent: a discriminator that failed marks its map as no schema branch.
  if (record_) record_->errored.emplace_back(key);
  if (silent_) return;
  ctx_->errors.push_back({where(key), key_path(key), std::move(message)});
}

void Reader::error(std::string_view key, std::string message) {
  fail(key, std::move(message));
}

std::optional<YAML::Node> Reader::value(std::string_view key, bool required) {
  declared_.emplace_back(key);
  const YAML::Node& map = node_;  // const access: a missing key must not be inserted
  YAML::Node n = map.IsMap() ? map[std::string(key)] : YAML::Node();
  if (!map.IsMap() || !n.IsDefined() || n.IsNull()) {
    if (required) fail(key, "required key is missing");
    return std::nullopt;
  }
  return n;
}

bool Reader::has(std::string_view key) const {
  const YAML::Node& map = node_;
  if (!map.IsMap()) return false;
  const YAML::Node n = map[std::string(key)];
  return n.IsDefined() && !n.IsNull();
}

bool Reader::is_map(std::string_view key) const {
  const YAML::Node& map = node_;
  return map.IsMap() && map[std::string(key)].IsMap();
}

double Reader::number(std::string_view key, Range range, std::optional<double> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::number;
    d.range = range;
    // JSON has no inf/NaN: such a default ("forever", "the kind's own") is described nowhere.
    if (fallback && std::isfinite(*fallback)) d.fallback = Json(*fallback);
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or(0.0);
  const YAML::Node& n = *found;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    fail(key, "expected a number, got " + scalar_or_kind(n));
    return fallback.value_or(0.0);
  }
  if (!range.contains(v)) {
    std::ostringstream s;
    s.precision(10);
    s << "must be " << range.describe() << " (got " << n.Scalar() << ")";
    fail(key, s.str());
    return fallback.value_or(std::clamp(std::isfinite(v) ? v : 0.0, range.lo, range.hi));
  }
  return v;
}

std::int64_t Reader::integer(std::string_view key, std::int64_t lo, std::int64_t hi,
                             std::optional<std::int64_t> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::integer;
    d.int_lo = lo;
    d.int_hi = hi;
    if (fallback) d.fallback = Json(*fallback);
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or(lo);
  const YAML::Node& n = *found;
  std::int64_t v = 0;
  if (!n.IsScalar() || !YAML::convert<std::int64_t>::decode(n, v)) {
    fail(key, "expected an integer, got " + scalar_or_kind(n));
    return fallback.value_or(lo);
  }
  if (v < lo || v > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                  n.Scalar() + ")");
    return std::clamp(v, lo, hi);
  }
  return v;
}

bool Reader::boolean(std::string_view key, std::optional<bool> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::boolean;
    if (fallback) d.fallback = Json(*fallback);
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or(false);
  const YAML::Node& n = *found;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(key, "expected true or false, got " + scalar_or_kind(n));
    return fallback.value_or(false);
  }
  return v;
}

std::string Reader::text(std::string_view key, std::optional<std::string> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::text;
    if (fallback) d.fallback = Json(*fallback);
    const YAML::Node& map = node_;
    const YAML::Node n = d.present ? map[std::string(key)] : YAML::Node();
    d.value = n.IsScalar() ? n.Scalar() : fallback.value_or("");
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or("");
  const YAML::Node& n = *found;
  if (!n.IsScalar()) {
    fail(key, "expected a string, got " + scalar_or_kind(n));
    return fallback.value_or("");
  }
  return n.Scalar();
}

std::vector<double> Reader::numbers(std::string_view key, Range range, std::size_t min_size,
                                    std::size_t max_size,
                                    std::optional<std::vector<double>> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::numbers;
    d.range = range;
    d.min_size = min_size;
    d.max_size = max_size;
    if (fallback) {
      Json list = Json::array();
      for (const double v : *fallback) list.push_back(Json(v));
      if (std::all_of(fallback->begin(), fallback->end(),
                      [](double v) { return std::isfinite(v); }))
        d.fallback = std::move(list);
    }
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or(std::vector<double>{});
  const YAML::Node& n = *found;
  if (!n.IsSequence()) {
    fail(key, "expected a list of numbers, got " + scalar_or_kind(n));
    return fallback.value_or(std::vector<double>{});
  }
  if (n.size() < min_size || n.size() > max_size) {
    fail(key, "expected " + std::to_string(min_size) + ".." + std::to_string(max_size) +
                  " numbers, got " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    const std::string element = std::string(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v)) {
      ctx_->errors.push_back({locate(key_path(element), n[i].Mark()), key_path(element),
                              "expected a number, got " + scalar_or_kind(n[i])});
    } else if (!range.contains(v)) {
      ctx_->errors.push_back({locate(key_path(element), n[i].Mark()), key_path(element),
                              "must be " + range.describe() + " (got " + n[i].Scalar() + ")"});
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Reader::texts(std::string_view key, std::size_t min_size,
                                       std::size_t max_size,
                                       std::optional<std::vector<std::string>> fallback) {
  if (record_) {
    auto d = declaration(key, !fallback);
    d.kind = SchemaKind::texts;
    d.min_size = min_size;
    d.max_size = max_size;
    if (fallback) {
      Json list = Json::array();
      for (const auto& v : *fallback) list.push_back(Json(v));
      d.fallback = std::move(list);
    }
    record(std::move(d));
  }
  const auto found = value(key, !fallback);
  if (!found) return fallback.value_or(std::vector<std::string>{});
  const YAML::Node& n = *found;
  if (!n.IsSequence()) {
    fail(key, "expected a list of strings, got " + scalar_or_kind(n));
    return fallback.value_or(std::vector<std::string>{});
  }
  if (n.size() < min_size || n.size() > max_size) {
    fail(key, "expected " + std::to_string(min_size) + ".." + std::to_string(max_size) +
                  " strings, got " + std::to_string(n.size()));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string element = std::string(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsScalar()) {
      if (!silent_) {
        ctx_->errors.push_back({locate(key_path(element), n[i].Mark()), key_path(element),
                                "expected a string, got " + scalar_or_kind(n[i])});
      }
      continue;
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::optional<YAML::Node> Reader::raw(std::string_view key) {
  if (record_) {
    auto d = declaration(key, false);
    d.kind = SchemaKind::raw;
    record(std::move(d));
  }
  return value(key, false);
}

int Reader::choice_index(std::string_view key, const std::vector<std::string_view>& names,
                         int fallback_index) {
  if (record_) {
    auto d = declaration(key, fallback_index < 0);
    d.kind = SchemaKind::choice;
    for (const auto& name : names) d.choices.emplace_back(name);
    const auto fallback_name = [&]() -> std::string {
      return fallback_index >= 0 ? std::string(names[static_cast<std::size_t>(fallback_index)])
                                 : "";
    };
    if (fallback_index >= 0) d.fallback = Json(fallback_name());
    const YAML::Node& map = node_;
    const YAML::Node n = d.present ? map[std::string(key)] : YAML::Node();
    d.value = n.IsScalar() ? n.Scalar() : fallback_name();
    record(std::move(d));
  }
  const auto found = value(key, fallback_index < 0);
  if (!found) return fallback_index;
  const YAML::Node& n = *found;
  const std::string got = n.IsScalar() ? n.Scalar() : "";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == got) return static_cast<int>(i);
  }
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  fail(key, "expected one of {" + list + "}, got " + scalar_or_kind(n));
  return fallback_index;
}

Reader Reader::child(std::string_view key) {
  return open_child(key, true);
}

Reader Reader::open_child(std::string_view key, bool required) {
  if (record_) {
    auto d = declaration(key, required);
    d.kind = SchemaKind::object;
    record(std::move(d));
  }
  const auto n = value(key, true);
  if (n && !n->IsMap()) fail(key, "expected a map, got " + scalar_or_kind(*n));
  const bool usable = n && n->IsMap();
  Reader r(usable ? *n : YAML::Node(YAML::NodeType::Map), file_, key_path(key), ctx_);
  r.silent_ = silent_ || !usable;
  record_child(r, key);
  return r;
}

std::optional<Reader> Reader::optional_child(std::string_view key) {
  if (!has(key)) {
    if (record_) {
      auto d = declaration(key, false);
      d.kind = SchemaKind::object;
      record(std::move(d));
    }
    declared_.emplace_back(key);
    return std::nullopt;
  }
  return open_child(key, false);
}

std::vector<Reader> Reader::list(std::string_view key, std::size_t min_size, std::size_t max_size) {
  if (record_) {
    auto d = declaration(key, min_size > 0);
    d.kind = SchemaKind::list;
    d.min_size = min_size;
    d.max_size = max_size;
    record(std::move(d));
  }
  const auto found = value(key, min_size > 0);
  std::vector<Reader> out;
  if (!found) return out;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) {
    fail(key, "expected a list, got " + scalar_or_kind(n));
    return out;
  }
  if (n.size() < min_size || n.size() > max_size) {
    fail(key, "expected " + std::to_string(min_size) + ".." + std::to_string(max_size) +
                  " entries, got " + std::to_string(n.size()));
  }
  for (std::size_t i = 0; i < n.size() && i < max_size; ++i) {
    const std::string element = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      ctx_->errors.push_back(
          {locate(element, n[i].Mark()), element, "expected a map, got " + scalar_or_kind(n[i])});
    }
    out.emplace_back(n[i].IsMap() ? n[i] : YAML::Node(YAML::NodeType::Map), file_, element, ctx_);
    out.back().silent_ = silent_ || !n[i].IsMap();
    record_child(out.back(), key);
  }
  return out;
}

namespace {
std::map<std::string, std::string>& embedded_files() {
  static std::map<std::string, std::string> files;
  return files;
}
}  // namespace

void register_embedded_file(const std::string& name, std::string text) {
  embedded_files()[name] = std::move(text);
}

namespace {
bool put(YAML::Node root, const std::string& path, const YAML::Node& value,
         const std::string& origin, LoadContext& ctx);
}  // namespace

Reader Reader::child_or_file(std::string_view key) {
  if (record_) {
    auto d = declaration(key, true);
    d.kind = SchemaKind::object_or_file;
    record(std::move(d));
  }
  const YAML::Node& map = node_;
  if (!has(key) || !map[std::string(key)].IsScalar()) return child(key);
  const std::string name = text(key);
  const auto base = std::filesystem::path(file_).parent_path();
  const std::string target = (base / name).lexically_normal().string();
  const auto embedded = embedded_files().find(target);
  const auto unreadable = [&] {
    Reader r(YAML::Node(YAML::NodeType::Map), target, key_path(key), ctx_);
    r.silent_ = true;
    record_child(r, key);
    return r;
  };
  // Checked before reading: a folder opens as a stream and then throws std::ios_base::failure on
  // the first read (fuzz finding folder-read-throws).
  std::error_code ec;
  if (name.empty()) {
    fail(key, "names no file (empty string)");
    return unreadable();
  }
  if (embedded == embedded_files().end() && std::filesystem::is_directory(target, ec)) {
    fail(key, "cannot read '" + name + "': is a directory");
    return unreadable();
  }
  try {
    YAML::Node loaded =
        embedded != embedded_files().end() ? YAML::Load(embedded->second) : YAML::LoadFile(target);
    if (!loaded.IsMap()) fail(key, "file " + target + " does not hold a YAML map");
    if (loaded.IsMap()) {
      const std::string here = normalise_path(key_path(key));
      for (auto& d : ctx_->deferred) {
        if (d.applied || d.prefix != here) continue;
        d.applied = true;
        (void)put(loaded, d.rest, d.value, d.origin, *ctx_);
      }
    }
    Reader r(loaded.IsMap() ? loaded : YAML::Node(YAML::NodeType::Map), target, key_path(key),
             ctx_);
    r.silent_ = silent_ || !loaded.IsMap();
    record_child(r, key);
    return r;
  } catch (const YAML::BadFile&) {
    fail(key, "cannot open file " + target);
  } catch (const YAML::Exception& e) {
    ctx_->errors.push_back({mark_text(target, e.mark), key_path(key), e.msg});
  } catch (const std::exception& e) {
    fail(key, "cannot read file " + target + ": " + e.what());
  }
  return unreadable();
}

void Reader::done() {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(declared_.begin(), declared_.end(), key) == declared_.end()) {
      ctx_->errors.push_back({locate(key_path(key), entry.first.Mark()), key_path(key),
                              "unknown key" + (path_.empty() ? "" : " in " + path_)});
    }
  }
}

namespace {

// True when `target` hangs below more than one parent in the tree of `root`: a YAML alias (*c)
// shares the anchored node instead of copying it, so a write into it would change every alias
// (fuzz finding override-through-alias). YAML::Clone would unshare it but drops every mark, and
// errors inside the copy would lose their line:column, so put() refuses such a write instead.
// Each node is walked once: aliases may repeat a node many times or even form a cycle. Nodes
// have no public identity to hash, so the visited ones are bucketed by their source offset
// (unique within one parsed text) and compared with is() within a bucket only.
bool is_shared(const YAML::Node& root, const YAML::Node& target) {
  int parents = 0;
  std::unordered_map<int, std::vector<YAML::Node>> visited{{root.Mark().pos, {root}}};
  std::vector<YAML::Node> todo{root};
  const auto visit = [&](const YAML::Node& child) {
    if (child.is(target)) ++parents;
    if (!child.IsMap() && !child.IsSequence()) return;
    auto& bucket = visited[child.Mark().pos];
    if (std::none_of(bucket.begin(), bucket.end(),
                     [&](const YAML::Node& v) { return v.is(child); })) {
      bucket.push_back(child);
      todo.push_back(child);
    }
  };
  while (!todo.empty() && parents < 2) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (n.IsMap()) {
      for (const auto& entry : n) visit(entry.second);
    } else {
      for (const auto& element : n) visit(element);
    }
  }
  return parents > 1;
}

std::string shared_message(const std::vector<std::string>& parts, std::size_t last) {
  std::string prefix;
  for (std::size_t k = 0; k <= last; ++k) prefix += (k == 0 ? "" : ".") + parts[k];
  return "'" + prefix +
         "' is shared through a YAML alias: an override would change every alias of it; write "
         "the map out instead of the alias";
}

// Puts `value` at `path` in the tree, creating maps on the way as needed. `origin` names the
// override in errors about the path itself.
bool put(YAML::Node root, const std::string& path, const YAML::Node& value,
         const std::string& origin, LoadContext& ctx) {
  const auto parts = split_path(path);
  if (parts.empty()) {
    ctx.errors.push_back({origin, path, "empty key path"});
    return false;
  }
  YAML::Node cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (cur.IsSequence() && is_index(parts[i])) {
      const auto index = parse_index(parts[i]);
      if (!index || *index >= cur.size()) {
        ctx.errors.push_back({origin, path, "list index " + parts[i] + " is out of range"});
        return false;
      }
      next.reset(cur[*index]);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (!cur[parts[i]].IsDefined() || cur[parts[i]].IsNull()) {
        cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      }
      next.reset(cur[parts[i]]);
      if (next.IsScalar()) {
        // Perhaps the name of an included file: apply the rest when it is loaded.
        std::string prefix, rest;
        for (std::size_t k = 0; k < parts.size(); ++k) {
          std::string& part = k <= i ? prefix : rest;
          part += (part.empty() ? "" : ".") + parts[k];
        }
        ctx.deferred.push_back({prefix, rest, value, origin, false});
        return true;
      }
    } else {
      ctx.errors.push_back({origin, path, "'" + parts[i] + "' is not a map or a list"});
      return false;
    }
    if (is_shared(root, next)) {
      ctx.errors.push_back({origin, path, shared_message(parts, i)});
      return false;
    }
    cur.reset(next);
  }
  if (cur.IsSequence() && is_index(parts.back())) {
    const auto index = parse_index(parts.back());
    if (!index || *index >= cur.size()) {
      ctx.errors.push_back({origin, path, "list index " + parts.back() + " is out of range"});
      return false;
    }
    // Assigning to an existing node rebinds that node, so a shared scalar is refused as well.
    if (is_shared(root, cur[*index])) {
      ctx.errors.push_back({origin, path, shared_message(parts, parts.size() - 1)});
      return false;
    }
    cur[*index] = value;
  } else if (cur.IsMap()) {
    const YAML::Node& map = cur;  // const access: looking must not insert the key
    if (const YAML::Node old = map[parts.back()]; old.IsDefined() && is_shared(root, old)) {
      ctx.errors.push_back({origin, path, shared_message(parts, parts.size() - 1)});
      return false;
    }
    cur[parts.back()] = value;
  } else {
    ctx.errors.push_back({origin, path, "cannot set a key below a scalar"});
    return false;
  }
  return true;
}

// Applies one "--set a.b.c=value". The value is parsed as YAML so numbers, booleans, lists and
// maps keep their types.
void apply_override(YAML::Node root, const std::string& assignment, LoadContext& ctx) {
  const auto eq = assignment.find('=');
  const std::string origin = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) {
    ctx.errors.push_back({origin, assignment, "expected key.path=value"});
    return;
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    ctx.errors.push_back({origin, path, "value is not valid YAML: " + e.msg});
    return;
  }
  if (put(root, path, value, origin, ctx)) {
    ctx.overrides.push_back({normalise_path(path), origin, ""});
  }
}

void apply_node_override(YAML::Node root, const NodeOverride& o, LoadContext& ctx) {
  const std::string origin = mark_text(o.file, o.value.Mark());
  if (put(root, o.path, o.value, origin, ctx)) {
    ctx.overrides.push_back({normalise_path(o.path), origin, o.file});
  }
}

Document finish_load(std::function<YAML::Node()> parse, const std::string& name,
                     const std::vector<std::string>& overrides,
                     const std::vector<NodeOverride>& node_overrides) {
  Document doc{std::make_shared<LoadContext>(), std::nullopt};
  YAML::Node root;
  try {
    root = parse();
  } catch (const YAML::BadFile&) {
    doc.context->errors.push_back({name, "", "cannot open file"});
    return doc;
  } catch (const YAML::Exception& e) {
    doc.context->errors.push_back({mark_text(name, e.mark), "", "YAML syntax error: " + e.msg});
    return doc;
  } catch (const std::exception& e) {
    // A folder opens, then its first read throws std::ios_base::failure (folder-read-throws).
    std::error_code ec;
    const bool folder = std::filesystem::is_directory(name, ec);
    doc.context->errors.push_back(
        {name, "",
         folder ? "cannot read: is a directory" : std::string("cannot read: ") + e.what()});
    return doc;
  }
  if (!root.IsMap()) {
    // An empty document has no mark of its own: the whole file is meant, from its start.
    const YAML::Mark mark = root.Mark().is_null() ? YAML::Mark() : root.Mark();
    doc.context->errors.push_back({mark_text(name, mark), "", "the top level must be a map"});
    return doc;
  }
  // Subtrees first, so that a --set can still adjust a key inside one.
  for (const auto& o : node_overrides) apply_node_override(root, o, *doc.context);
  for (const auto& o : overrides) apply_override(root, o, *doc.context);
  doc.context->recorder = active_recorder();
  doc.root.emplace(root, name, "", doc.context);
  return doc;
}

}  // namespace

Document load(const std::string& file, const std::vector<std::string>& overrides,
              const std::vector<NodeOverride>& node_overrides) {
  return finish_load([&] { return YAML::LoadFile(file); }, file, overrides, node_overrides);
}

Document load_text(const std::string& text, const std::string& name,
                   const std::vector<std::string>& overrides) {
  return finish_load([&] { return YAML::Load(text); }, name, overrides, {});
}

void report_unapplied_overrides(LoadContext& ctx) {
  for (auto& d : ctx.deferred) {
    if (d.applied) continue;
    d.applied = true;
    ctx.errors.push_back({d.origin, d.prefix + "." + d.rest,
                          "'" + d.prefix + "' is a value, not a map or an included file"});
  }
}

std::string report(const LoadContext& ctx) {
  std::string out;
  for (const auto& e : ctx.errors) out += e.str() + "\n";
  return out;
}

}  // namespace rig::config
