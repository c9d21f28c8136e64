#include "fuzz_contract.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace rig::fuzz {

namespace {

bool is_positive_integer(std::string_view s) {
  return !s.empty() && s.size() < 10 && s.front() != '0' &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "file:line:column", read from the right because a file name may hold ':'.
bool names_a_position(const std::string& where, const std::string& input_file) {
  const auto col_sep = where.rfind(':');
  if (col_sep == std::string::npos || col_sep == 0) return false;
  const auto line_sep = where.rfind(':', col_sep - 1);
  if (line_sep == std::string::npos || line_sep == 0) return false;
  const std::string_view w(where);
  if (!is_positive_integer(w.substr(line_sep + 1, col_sep - line_sep - 1)) ||
      !is_positive_integer(w.substr(col_sep + 1))) {
    return false;
  }
  const std::string file = where.substr(0, line_sep);
  std::error_code ec;
  return file == input_file || std::filesystem::is_regular_file(file, ec);
}

bool names_an_override(const std::string& where, const std::vector<std::string>& overrides) {
  constexpr std::string_view kPrefix = "--set ";
  if (!where.starts_with(kPrefix)) return false;
  const std::string assignment = where.substr(kPrefix.size());
  return std::find(overrides.begin(), overrides.end(), assignment) != overrides.end();
}

// "a[0].b" -> "a.0.b", as the reader matches override paths.
std::string dotted(const std::string& path) {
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

// Findings reported but not fixed yet, by name, each recognising the errors it produces so the
// fuzzer looks past them. tests/fuzz/known_findings.txt lists the names in force; delete a line
// once its finding is fixed and the harness checks that case strictly again.
bool whole_file_error(const config::Error& e, const std::string& input_file,
                      const std::vector<std::string>&) {
  // An empty document or a top-level scalar/list: the error names the file only.
  return e.where == input_file && e.message.starts_with("the top level must be a map");
}

bool override_created_map(const config::Error& e, const std::string&,
                          const std::vector<std::string>& overrides) {
  // `--set a.b=1` with no `a` in the file creates map `a`; errors about `a` (unknown key) or
  // inside it (a.c: required key is missing) have no mark to show and do not name the override.
  const std::string key = dotted(e.key);
  const auto dot = key.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot);
  return std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
    const std::string path = dotted(o.substr(0, o.find('=')));
    return path.starts_with(key + ".") || (!parent.empty() && path.starts_with(parent + "."));
  });
}

bool missing_rig_file(const config::Error& e, const std::string&, const std::vector<std::string>&) {
  // A scenario's `rig:` naming no file: the error names the missing file, not the scenario line.
  return e.key.empty() && e.message.starts_with("cannot open file");
}

bool override_through_alias(const config::Error& e, const std::string&,
                            const std::vector<std::string>& overrides) {
  // `--set channels.0.controller.x=1` where channels[1].controller is an alias (*c) of channel
  // 0's map: the override lands in the shared node, so channel 1 changes too, and its error about
  // the key has no mark and does not name the override. Recognised by the key's last part.
  const std::string key = dotted(e.key);
  const std::string last = key.substr(key.rfind('.') + 1);
  return std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
    const std::string path = dotted(o.substr(0, o.find('=')));
    return path != key && path.substr(path.rfind('.') + 1) == last;
  });
}

using ErrorMatcher = bool (*)(const config::Error&, const std::string&,
                              const std::vector<std::string>&);
struct KnownFinding {
  std::string_view name;
  ErrorMatcher matches;  // null: a finding the harness itself checks for (is_known)
};
constexpr KnownFinding kKnown[] = {
    {"whole-file-error", whole_file_error}, {"override-created-map", override_created_map},
    {"missing-rig-file", missing_rig_file}, {"override-through-alias", override_through_alias},
    {"folder-read-throws", nullptr},        {"override-index-throws", nullptr},
};

const std::vector<const KnownFinding*>& active_findings() {
  static const std::vector<const KnownFinding*> active = [] {
    std::vector<const KnownFinding*> out;
    std::ifstream in(RIG_SOURCE_DIR "/tests/fuzz/known_findings.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line.front() == '#') continue;
      const auto* it = std::find_if(std::begin(kKnown), std::end(kKnown),
                                    [&](const KnownFinding& k) { return k.name == line; });
      if (it == std::end(kKnown)) violation("known_findings.txt names no finding: " + line);
      out.push_back(it);
    }
    return out;
  }();
  return active;
}

bool is_known_error(const config::Error& e, const std::string& input_file,
                    const std::vector<std::string>& overrides) {
  const auto& active = active_findings();
  return std::any_of(active.begin(), active.end(), [&](const KnownFinding* k) {
    return k->matches != nullptr && k->matches(e, input_file, overrides);
  });
}

}  // namespace

Input split_input(const std::uint8_t* data, std::size_t size) {
  Input in;
  in.text.assign(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kMarker = "#set ";
  std::size_t start = 0;
  while (start < in.text.size() && in.overrides.size() < kMaxOverrides) {
    auto end = in.text.find('\n', start);
    if (end == std::string::npos) end = in.text.size();
    const std::string_view line(in.text.data() + start, end - start);
    if (line.starts_with(kMarker)) in.overrides.emplace_back(line.substr(kMarker.size()));
    start = end + 1;
  }
  return in;
}

bool is_known(std::string_view name) {
  const auto& active = active_findings();
  return std::any_of(active.begin(), active.end(),
                     [&](const KnownFinding* k) { return k->name == name; });
}

bool has_overflowing_index(std::string_view input) {
  // Read as the loader reads paths ("a[0]7.b" is a.07.b); ULONG_MAX = 18446744073709551615 has
  // 20 digits, and leading zeros do not overflow.
  const std::string text = dotted(std::string(input));
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '.') continue;
    std::size_t j = i + 1;
    while (j < text.size() && text[j] == '0') ++j;
    const std::size_t first = j;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
    const std::string_view digits = std::string_view(text).substr(first, j - first);
    const bool ends_part = j < text.size() && (text[j] == '.' || text[j] == '=');
    if (ends_part && (digits.size() > 20 ||
                      (digits.size() == 20 && digits > std::string_view("18446744073709551615")))) {
      return true;
    }
  }
  return false;
}

void trace(const std::vector<config::Error>& errors) {
  static const bool verbose = [] {
    const char* v = std::getenv("RIG_FUZZ_VERBOSE");
    return v != nullptr && std::string_view(v) == "1";
  }();
  if (!verbose) return;
  if (errors.empty()) std::fprintf(stderr, "valid\n");
  for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.str().c_str());
}

void violation(const std::string& what) {
  std::fprintf(stderr, "fuzz contract violated: %s\n", what.c_str());
  std::abort();
}

void check_errors(const std::vector<config::Error>& errors, const std::string& input_file,
                  const std::vector<std::string>& overrides) {
  for (const auto& e : errors) {
    if (e.message.empty()) violation("error without a message: " + e.str());
    if (!names_a_position(e.where, input_file) && !names_an_override(e.where, overrides) &&
        !is_known_error(e, input_file, overrides)) {
      violation("error names neither file:line:column nor an override: " + e.str());
    }
  }
}

}  // namespace rig::fuzz

// LeakSanitizer's hook: yaml-cpp (not instrumented, not ours) leaks its read-ahead buffer when a
// read throws part-way (folder-read-throws); its allocations are not rigd's leaks to report.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libyaml-cpp.so\n";
}
