#pragma once
// Strict, declared YAML reading. A Reader walks one YAML map; each call declares one key with its
// type, range and default, reads it and validates it. Every problem becomes an Error naming the
// file, line, column and key path; reading goes on after an error so that all problems of a file
// are reported at once. done() reports every key that was never declared (typos, stale keys).
//
// Non-RT only: readers allocate and the YAML library throws internally.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rig::config {

class SchemaRecorder;  // rig/config_schema.hpp
struct SchemaObject;
struct SchemaDecl;

struct Error {
  std::string where;  // "file:line:column", or "--set key=value" for a command-line override
  std::string key;    // dotted key path, e.g. channels[0].controller.kp
  std::string message;
  [[nodiscard]] std::string str() const;
};

// Closed or open numeric interval a value must lie in.
struct Range {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;
  bool hi_open = false;
  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {0.0, 1e300, true, false}; }
  static constexpr Range non_negative() { return {0.0, 1e300, false, false}; }
  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  [[nodiscard]] bool contains(double v) const noexcept;
  [[nodiscard]] std::string describe() const;
};

// A whole YAML subtree put in place of a key before reading, e.g. a scenario variant's
// controller map. Its nodes keep the marks of the file they were parsed from, so errors inside
// it name that file's line and column.
struct NodeOverride {
  std::string path;  // a.b.0.c or a.b[0].c
  YAML::Node value;
  std::string file;  // the file `value` was parsed from
};

// Where an overridden key came from: a "--set k=v" (origin) or a subtree of another file (file).
struct OverrideOrigin {
  std::string path;  // normalised dotted path
  std::string origin;
  std::string file;
};

// An override of a key inside an included file (`plant: rigs/paper000.yaml`): it waits until
// child_or_file loads that file at `prefix`, then applies `rest` to it.
struct DeferredOverride {
  std::string prefix;  // normalised path of the key that names the file
  std::string rest;    // path inside the file
  YAML::Node value;
  std::string origin;
  bool applied = false;
};

// State shared by all readers of one load: the error list and the overrides.
struct LoadContext {
  std::vector<Error> errors;
  std::vector<OverrideOrigin> overrides;
  std::vector<DeferredOverride> deferred;
  // Set while a config::RecordingScope is alive: every declaration is recorded as JSON Schema.
  std::shared_ptr<SchemaRecorder> recorder;
};

// After reading: an override into a key that named no included file reached nothing. Reports
// each as an error (call once, when the whole document has been read).
void report_unapplied_overrides(LoadContext& ctx);

class Reader {
 public:
  Reader(YAML::Node node, std::string file, std::string path, std::shared_ptr<LoadContext> ctx);

  // Scalars. Without a fallback the key is required.
  double number(std::string_view key, Range range, std::optional<double> fallback = {});
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi,
                       std::optional<std::int64_t> fallback = {});
  bool boolean(std::string_view key, std::optional<bool> fallback = {});
  std::string text(std::string_view key, std::optional<std::string> fallback = {});
  std::vector<double> numbers(std::string_view key, Range range, std::size_t min_size,
                              std::size_t max_size,
                              std::optional<std::vector<double>> fallback = {});

  std::vector<std::string> texts(std::string_view key, std::size_t min_size, std::size_t max_size,
                                 std::optional<std::vector<std::string>> fallback = {});
  // Declares `key` and returns its node untouched (a subtree handed on to be read elsewhere).
  std::optional<YAML::Node> raw(std::string_view key);

  // One of a fixed set of names, mapped to a value (an enum, usually).
  template <class T>
  T choice(std::string_view key, std::initializer_list<std::pair<std::string_view, T>> options,
           std::optional<T> fallback = {}) {
    std::vector<std::string_view> names;
    for (const auto& [name, value] : options) names.push_back(name);
    const auto index = choice_index(key, names, fallback ? index_of(options, *fallback) : -1);
    return index < 0 ? (fallback ? *fallback : options.begin()->second)
                     : (options.begin() + index)->second;
  }

  [[nodiscard]] bool has(std::string_view key) const;
  // For keys that take either a scalar or a map (e.g. `window: all` or `window: {last_periods:
  // 3}`).
  [[nodiscard]] bool is_map(std::string_view key) const;
  // A required (or, with optional_child, optional) nested map.
  Reader child(std::string_view key);
  std::optional<Reader> optional_child(std::string_view key);
  // A sequence of maps; each element is a Reader with path key[i].
  std::vector<Reader> list(std::string_view key, std::size_t min_size, std::size_t max_size);
  // A nested map given inline, or as a string naming another YAML file (relative to this one).
  Reader child_or_file(std::string_view key);

  // Records a validation error found by the caller (cross-field checks), at the key's position.
  void error(std::string_view key, std::string message);
  // Reports every key present in the map but never declared. Call once after reading.
  void done();

  // "file:line:column: key.path" of `key` in this map: for errors found after reading, when a
  // device is opened (the channel the board does not have), so they still point into the file.
  [[nodiscard]] std::string locate_key(std::string_view key) const;

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] bool ok() const noexcept { return ctx_->errors.empty(); }
  [[nodiscard]] const std::shared_ptr<LoadContext>& context() const noexcept { return ctx_; }

 private:
  template <class T>
  static int index_of(std::initializer_list<std::pair<std::string_view, T>> options,
                      const T& value) {
    int i = 0;
    for (const auto& option : options) {
      if (option.second == value) return i;
      ++i;
    }
    return -1;
  }
  int choice_index(std::string_view key, const std::vector<std::string_view>& names,
                   int fallback_index);
  std::optional<YAML::Node> value(std::string_view key, bool required);
  std::string key_path(std::string_view key) const;
  std::string where(std::string_view key) const;
  // file:line:column of a node at `dotted_path`, honouring overrides.
  std::string locate(const std::string& path, const YAML::Mark& mark) const;
  void fail(std::string_view key, std::string message);
  // Recording mode (rig/config_schema.hpp): no-ops unless the load has a SchemaRecorder.
  void record(SchemaDecl decl);
  [[nodiscard]] SchemaDecl declaration(std::string_view key, bool required) const;
  void record_child(Reader& child, std::string_view key) const;
  Reader open_child(std::string_view key, bool required);  // required: for the schema only

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<LoadContext> ctx_;
  std::vector<std::string> declared_;
  // A reader of a map that is missing or could not be loaded: its problem is already reported
  // once, so it and its children stay silent instead of listing every key inside as missing.
  bool silent_ = false;
  std::shared_ptr<SchemaObject> record_;  // this map's record, when recording
};

// A parsed YAML document with overrides applied, ready for reading.
struct Document {
  std::shared_ptr<LoadContext> context;
  std::optional<Reader> root;  // empty when the file could not be read or parsed
};

// Loads `file`, applies `--set key.path=value` overrides (list elements by index: a.0.b or
// a[0].b), and returns the root reader. Syntax errors land in context->errors.
Document load(const std::string& file, const std::vector<std::string>& overrides,
              const std::vector<NodeOverride>& node_overrides = {});
// Same, from text (tests, and the embedded default configuration).
Document load_text(const std::string& text, const std::string& name,
                   const std::vector<std::string>& overrides);

// Files compiled into the binary (the embedded default configuration and the plant files it
// names). A document loaded with load_text under a name "<embedded>/x.yaml" resolves the file
// references of child_or_file against this table first.
void register_embedded_file(const std::string& name, std::string text);

// Every error of a load, one per line, for printing.
std::string report(const LoadContext& ctx);

}  // namespace rig::config
