#include "schema_explorer.hpp"

#include <algorithm>
#include <cctype>
#include <deque>
#include <filesystem>
#include <set>

#include "app/backends.hpp"
#include "app/rig_setup.hpp"
#include "app/scenario.hpp"
#include "rig/control/factory.hpp"
#include "rig/reference.hpp"
#ifdef RIG_HAVE_HAL_SIM
#include "sim/injection.hpp"
#endif

namespace rig::tools {

namespace {

// a.b[0].c -> a.b.0.c (the --set form); `indices` false drops them: a.b.c (the place).
std::string dotted(const std::string& path, bool indices) {
  std::string out;
  std::string part;
  const auto flush = [&] {
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) != 0;
    });
    if (!part.empty() && (indices || !index)) out += (out.empty() ? "" : ".") + part;
    part.clear();
  };
  for (const char c : path) {
    if (c == '.' || c == '[' || c == ']') {
      flush();
    } else {
      part += c;
    }
  }
  flush();
  return out;
}

// Unexplored parts of one document, as successors of its override list.
struct Walk {
  const Candidates& candidates;
  const std::vector<std::string>& discriminators;
  std::set<std::string>& visited;
  std::vector<std::string> structure;              // overrides adding absent maps and lists
  std::vector<std::vector<std::string>> branches;  // one extra override each

  void visit(const config::SchemaObject& m, bool root) {
    for (const auto& d : m.decls) {
      const std::string at = root ? d.key : m.path + "." + d.key;
      const std::string place = dotted(at, false);
      const bool map =
          d.kind == config::SchemaKind::object || d.kind == config::SchemaKind::object_or_file;
      const bool list = d.kind == config::SchemaKind::list;
      if ((map && !d.present) || (list && d.children.empty())) {
        if (visited.insert(place + "=structure").second) {
          structure.push_back(dotted(at, true) + (map ? "={}" : "=[{}]"));
        }
      }
      const bool discriminator =
          std::find(discriminators.begin(), discriminators.end(), d.key) != discriminators.end();
      if (discriminator &&
          (d.kind == config::SchemaKind::text || d.kind == config::SchemaKind::choice)) {
        std::vector<std::string> values = d.choices;
        if (const auto it = candidates.find(d.key); it != candidates.end()) {
          values.insert(values.end(), it->second.begin(), it->second.end());
        }
        for (const auto& v : values) {
          if (d.present && v == d.value) continue;
          if (visited.insert(place + "=" + v).second) {
            branches.push_back({dotted(at, true) + "=" + v});
          }
        }
      }
      for (const auto& c : d.children) visit(*c, false);
    }
  }
};

std::vector<std::string> yaml_files(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Candidates registry_candidates() {
  Candidates c;
  c["type"] = control::types();
  for (auto& t : reference::types()) c["type"].push_back(std::move(t));
  c["backend"] = app::backend_names();
#ifdef RIG_HAVE_HAL_SIM
  for (const auto k : sim::kInjectionKinds) c["kind"].emplace_back(sim::name(k));
#endif
#ifdef RIG_HAVE_HAL_DAQ
  for (const auto& [name, factory] : app::device_drivers()) c["driver"].push_back(name);
#endif
  return c;
}

std::size_t explore_rigs(const Candidates& candidates, const std::vector<std::string>& seed) {
  const auto recorder = config::active_recorder();
  std::set<std::string> visited;
  std::deque<std::vector<std::string>> todo{seed};
  std::size_t read = 0;
  constexpr std::size_t kMaxDocuments = 20000;  // a guard against a registry that never ends
  while (!todo.empty() && read < kMaxDocuments) {
    const auto overrides = std::move(todo.front());
    todo.pop_front();
    (void)app::load_rig_text("channels: [{}]\nhal: {}\n", "synthetic.yaml", overrides);
    ++read;
    Walk walk{candidates, recorder->discriminators(), visited, {}, {}};
    walk.visit(*recorder->documents().back(), true);
    if (!walk.structure.empty()) {
      auto next = overrides;
      next.insert(next.end(), walk.structure.begin(), walk.structure.end());
      todo.push_back(std::move(next));
    }
    for (const auto& b : walk.branches) {
      auto next = overrides;
      next.insert(next.end(), b.begin(), b.end());
      todo.push_back(std::move(next));
    }
  }
  return read;
}

std::vector<std::string> read_shipped(const std::string& source_dir) {
  const std::filesystem::path root(source_dir);
  std::vector<std::string> files;
  for (const auto* sub : {"config", "config/hardware", "config/scenarios", "tests/vm"}) {
    for (auto& f : yaml_files(root / sub)) files.push_back(std::move(f));
  }
  for (const auto& f : files) {
    if (app::is_scenario_file(f)) {
      (void)app::load_scenario(f);
    } else {
      (void)app::load_rig(f, {});
    }
  }
  return files;
}

}  // namespace rig::tools
