#pragma once
// JSON Schema from the Reader's own declarations (issue 8: editors complete and check rig files).
//
// Design. A Reader declares every key it reads (type, range, default, choices); done() refuses
// the rest. While a RecordingScope is alive, every document loaded gets a SchemaRecorder in its
// LoadContext and each Reader writes what it declares into a SchemaObject: one per map instance
// read, holding one SchemaDecl per declared key (with the scalar read, for discriminators, and
// the child maps read below it). Nothing is inferred from the YAML text, only from declarations.
//
// Which keys are read depends on discriminators (`type:` of a controller or reference,
// `hal.backend`, sim channel and injection `kind`, daq `driver`), so one document sees only
// one branch. The recorder therefore accumulates many documents and merges all maps recorded
// at the same place (key path with list indices dropped):
//   - a key's schema is the union of its declarations (loosest range, union of choices, a
//     default only when all agree; different kinds become anyOf);
//   - a key is required when every map there declared it without a default;
//   - additionalProperties: false, because done() refuses undeclared keys;
//   - when a discriminator key is read in every map there, the maps are grouped by its value
//     and emitted as `allOf: [{if: {properties: {type: {const: v}}}, then: {...}}]` (VS Code's
//     YAML extension evaluates if/then for completion and diagnostics, and reports the errors
//     of the one matching branch, where oneOf would report every branch). A value whose map
//     reported an error on the discriminator itself (unknown type, a controller that cannot
//     command this actuator) is no branch. The discriminator gets `enum` of the branch values.
//   - a key read by child_or_file (`plant: rigs/x.yaml` or an inline map) is anyOf [string,
//     object]; Reader::raw keys (a subtree read elsewhere) accept anything.
// The documents come from tools/rigd_schema (synthetic documents exploring every discriminator
// value from the registries, and every shipped YAML).
//
// Not expressible: cross-field checks (Reader::error after reading: stroke bounds, Nyquist,
// duplicate names), keys read only under has() that no recorded document contains, and
// dependencies on a discriminator in another map (a controller type allowed only for
// `actuator: drive`). Descriptions: the Reader has none, so the schema has none.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "rig/config.hpp"

namespace rig::config {

// A minimal JSON value: objects keep insertion order, so generated schemas are stable.
class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;  // null
  Json(bool v) : v_(v) {}
  Json(double v) : v_(v) {}
  Json(std::int64_t v) : v_(v) {}
  Json(int v) : v_(static_cast<std::int64_t>(v)) {}
  Json(std::string v) : v_(std::move(v)) {}
  Json(const char* v) : v_(std::string(v)) {}
  static Json object() { return Json(Object{}); }
  static Json array() { return Json(Array{}); }
  Json(Array v) : v_(std::move(v)) {}
  Json(Object v) : v_(std::move(v)) {}

  [[nodiscard]] bool is_object() const noexcept { return std::holds_alternative<Object>(v_); }
  [[nodiscard]] bool is_array() const noexcept { return std::holds_alternative<Array>(v_); }
  // Object member, inserted (as null) when missing. Turns a null into an object.
  Json& operator[](std::string_view key);
  [[nodiscard]] const Json* find(std::string_view key) const;
  [[nodiscard]] Json* find(std::string_view key);
  void push_back(Json v);  // turns a null into an array
  [[nodiscard]] const Array& items() const;
  [[nodiscard]] const Object& members() const;
  [[nodiscard]] std::string dump(int indent = 2) const;
  friend bool operator==(const Json& a, const Json& b) = default;

 private:
  void dump_to(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, double, std::int64_t, std::string, Array, Object> v_;
};

enum class SchemaKind : unsigned char {
  number,
  integer,
  boolean,
  text,
  numbers,
  texts,
  choice,
  raw,
  object,  // child / optional_child
  list,    // list of maps
  object_or_file,
};

struct SchemaObject;

// One declaration of one key in one map.
struct SchemaDecl {
  std::string key;
  SchemaKind kind = SchemaKind::raw;
  bool required = false;
  bool present = false;  // the key was in the map (a discriminator's value is meaningful)
  Range range;
  std::int64_t int_lo = 0;
  std::int64_t int_hi = 0;
  std::size_t min_size = 0;
  std::size_t max_size = 0;
  std::vector<std::string> choices;
  std::optional<Json> fallback;
  std::string value;  // the scalar read or defaulted to (text, choice)
  std::vector<std::shared_ptr<SchemaObject>> children;  // object: the map; list: each element
};

// One map read by one Reader.
struct SchemaObject {
  std::string path;  // the Reader's path, e.g. channels[0].controller
  std::vector<SchemaDecl> decls;
  std::vector<std::string> errored;  // keys an error was reported on

  // Records a declaration. A text or map read of a key already declared object_or_file is that
  // read's own detail and is folded into it (its map becomes the include's child).
  SchemaDecl& declare(SchemaDecl d);
  // A child map of `key` (declared as `kind`, object, list element or object_or_file).
  std::shared_ptr<SchemaObject> add_child(std::string_view key, std::string child_path);
  [[nodiscard]] bool has_error(std::string_view key) const;
  [[nodiscard]] const SchemaDecl* decl(std::string_view key) const;
};

class SchemaRecorder {
 public:
  // Keys that select which other keys of their map are read.
  explicit SchemaRecorder(std::vector<std::string> discriminators = {"type", "backend", "kind",
                                                                     "driver"});

  std::shared_ptr<SchemaObject> begin_document(const std::string& name);
  [[nodiscard]] const std::vector<std::shared_ptr<SchemaObject>>& documents() const noexcept {
    return documents_;
  }
  [[nodiscard]] const std::vector<std::string>& discriminators() const noexcept {
    return discriminators_;
  }

  // The merged object schema of the maps given (all read at the same place).
  [[nodiscard]] Json merge(const std::vector<const SchemaObject*>& maps) const;
  // Every map recorded as the child of an object_or_file key named `key`, anywhere.
  [[nodiscard]] std::vector<const SchemaObject*> includes(std::string_view key) const;

 private:
  [[nodiscard]] Json merge_plain(const std::vector<const SchemaObject*>& maps) const;
  [[nodiscard]] Json merge_key(const std::vector<const SchemaDecl*>& decls) const;
  std::vector<std::string> discriminators_;
  std::vector<std::shared_ptr<SchemaObject>> documents_;
};

// While alive, every document loaded (config::load, load_text) on this thread is recorded.
class RecordingScope {
 public:
  explicit RecordingScope(std::shared_ptr<SchemaRecorder> recorder);
  ~RecordingScope();
  RecordingScope(const RecordingScope&) = delete;
  RecordingScope& operator=(const RecordingScope&) = delete;

 private:
  std::shared_ptr<SchemaRecorder> previous_;
};

// The recorder of the innermost live RecordingScope of this thread (nullptr: none).
std::shared_ptr<SchemaRecorder> active_recorder();

// A whole schema document: `$schema` (draft-07) and `title` around an object schema.
Json schema_document(std::string_view title, Json object_schema);

// Sub-schemas the merge repeats verbatim (a reference's branches under every reference key, a
// daq channel under every input) are written once in the document's definitions and referenced.
//
// Identity is structural: every sub-schema in a schema position (draft-07: properties and
// definitions members, items, allOf/anyOf/oneOf elements, if/then/else, not,
// additionalProperties, ...) gets the id of its canonical text (keys sorted, sub-schemas by id),
// so `default`, `enum` and `const` values are compared but never factored. Outermost first
// (larger before smaller): an object sub-schema of at least `min_chars` compact characters that
// still occurs twice, counting the body of each definition once, becomes a definition, replaced
// by {"$ref": "#/<keyword>/<name>"} with no siblings (draft-07 ignores $ref's siblings).
//
// `<keyword>` follows the declared `$schema`: `definitions` up to draft-07, `$defs` from
// 2019-09. `<name>` comes from the first occurrence (document order): the property names on its
// path, a branch as `key.value` of its discriminator (`controller.pid`), the shortest unique
// tail of those, `-2`, `-3`... after a full path already taken; characters other than
// [A-Za-z0-9_.-] become `_`. Definitions are sorted by name, so the text is a function of the
// input only (the committed schema is compared byte for byte). Throws std::invalid_argument for
// a document that already has the definitions keyword.
inline constexpr std::size_t kMinFactoredChars = 160;
Json factor_definitions(const Json& document, std::size_t min_chars = kMinFactoredChars);

}  // namespace rig::config
