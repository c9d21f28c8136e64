#include "app/scenario.hpp"

#include <cctype>
#include <filesystem>

namespace rig::app {

namespace {

// A folder name for a variant: lower-case letters and digits joined by '-'. Signs and percent
// are spelled out, so "C_v +25 %" and "C_v -25 %" stay apart.
std::string slug_of(const std::string& name) {
  std::string words;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool before_digit =
        i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]));
    if (c == '+') {
      words += " plus ";
    } else if (c == '-' && before_digit) {
      words += " minus ";
    } else if (c == '%') {
      words += " pct ";
    } else {
      words += c;
    }
  }
  std::string slug;
  for (char c : words) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      slug += static_cast<char>(std::tolower(u));
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return slug.empty() ? "variant" : slug;
}

// The `set:` list of "key.path=value" overrides (optional).
std::vector<std::string> read_sets(config::Reader& r) {
  auto sets = r.texts("set", 0, 1000, std::vector<std::string>{});
  for (const auto& set : sets) {
    if (set.find('=') == std::string::npos) r.error("set", "'" + set + "' is not key.path=value");
  }
  return sets;
}

// The rig file `rig:` names must be a readable file: checked here so that the error points at
// the scenario's `rig:` line (fuzz findings missing-rig-file, folder-read-throws); loading it
// later would name only the rig file.
void check_rig_file(config::Reader& root, const std::string& rig, const std::string& path) {
  std::error_code ec;
  if (rig.empty()) {
    root.error("rig", "names no rig file (empty string)");
  } else if (std::filesystem::is_directory(path, ec)) {
    root.error("rig", "cannot read '" + rig + "': is a directory");
  } else if (!std::filesystem::is_regular_file(path, ec)) {
    root.error("rig", "cannot open rig file " + path);
  }
}

}  // namespace

bool is_scenario_file(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    return root.IsMap() && root["variants"].IsDefined();
  } catch (const std::exception&) {  // YAML errors, and a folder or unreadable file
    return false;
  }
}

RigSetup variant_setup(const Scenario& s, const Variant& v) {
  return load_rig(s.rig_file, v.sets, v.nodes);
}

Scenario load_scenario(const std::string& file, const std::vector<std::string>& extra_sets) {
  Scenario s;
  s.file = file;
  auto doc = config::load(file, {});
  if (!doc.root) {
    s.errors = doc.context->errors;
    return s;
  }
  config::Reader& root = *doc.root;
  s.title = root.text("scenario");
  const auto errors_before = doc.context->errors.size();
  const std::string rig = root.text("rig");
  s.rig_file = (std::filesystem::path(file).parent_path() / rig).lexically_normal().string();
  if (doc.context->errors.size() == errors_before) check_rig_file(root, rig, s.rig_file);
  std::vector<std::string> common;
  if (const double d = root.number("duration_s", config::Range::positive(), 0.0); d > 0.0) {
    common.push_back("run.duration_s=" + std::to_string(d));
  }
  for (auto& set : read_sets(root)) common.push_back(std::move(set));
  s.step_analysis = root.choice<bool>("analysis", {{"none", false}, {"step", true}}, false);

  auto variants = root.list("variants", 1, 64);
  for (auto& vr : variants) {
    Variant v;
    v.name = vr.text("name");
    v.slug = slug_of(v.name);
    v.sets = common;
    for (auto& set : read_sets(vr)) v.sets.push_back(std::move(set));
    for (const auto& set : extra_sets) v.sets.push_back(set);
    if (vr.has("controller") && !vr.is_map("controller")) {
      vr.error("controller", "expected a controller map");
    }
    if (auto controller = vr.raw("controller")) {
      v.nodes.push_back({"channels.0.controller", *controller, file});
    }
    vr.done();
    for (const auto& other : s.variants) {
      if (other.slug == v.slug) vr.error("name", "two variants share the folder name " + v.slug);
    }
    s.variants.push_back(std::move(v));
  }
  root.done();
  s.errors = doc.context->errors;
  if (!s.errors.empty()) return s;

  for (const auto& v : s.variants) {
    const RigSetup setup = variant_setup(s, v);
    for (auto e : setup.errors) {
      e.message += " (variant '" + v.name + "')";
      s.errors.push_back(std::move(e));
    }
  }
  return s;
}

}  // namespace rig::app
