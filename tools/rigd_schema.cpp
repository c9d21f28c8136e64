// rigd-schema: writes the JSON Schemas of rigd's YAML files, generated from the Reader's own
// declarations (rig/config_schema.hpp, tools/schema_explorer.hpp).
//
//   rigd-schema                   the rig-file schema on stdout
//   rigd-schema --write config    config/rigd.schema.json, rigd-scenario.schema.json and
//                                 rigd-plant.schema.json
//   rigd-schema --check config    exit 1 when a committed schema differs from the generated one
//   --source DIR                  the source tree whose shipped YAML joins the corpus
// A sub-schema repeated verbatim is written once under "definitions" and referenced by "$ref"
// (rig::config::factor_definitions).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "rig/config_schema.hpp"
#include "schema_explorer.hpp"

namespace {

using rig::config::Json;
using rig::config::SchemaObject;

struct Output {
  std::string file;
  Json schema;
};

bool is_scenario(const SchemaObject& doc) {
  return doc.decl("variants") != nullptr;
}

std::vector<Output> generate(const std::string& source_dir) {
  auto recorder = std::make_shared<rig::config::SchemaRecorder>();
  {
    rig::config::RecordingScope scope(recorder);
    const auto candidates = rig::tools::registry_candidates();
    for (const char* controlled : {"force", "position"}) {
      for (const char* actuator : {"valve", "drive"}) {
        std::vector<std::string> seed{std::string("channels.0.controlled=") + controlled,
                                      std::string("channels.0.actuator=") + actuator};
        if (std::string(actuator) == "drive")
          seed.emplace_back("channels.0.drive_speed_limit_radps=100");
        (void)rig::tools::explore_rigs(candidates, seed);
      }
    }
    (void)rig::tools::read_shipped(source_dir);
  }
  std::vector<const SchemaObject*> rigs;
  std::vector<const SchemaObject*> scenarios;
  for (const auto& d : recorder->documents())
    (is_scenario(*d) ? scenarios : rigs).push_back(d.get());

  Json rig = recorder->merge(rigs);
  Json scenario = recorder->merge(scenarios);
  // A variant's `controller:` is read raw and put in place of channels[0].controller.
  if (Json* variant = scenario["properties"]["variants"].find("items")) {
    if (const Json* controller =
            rig["properties"]["channels"]["items"]["properties"].find("controller")) {
      (*variant)["properties"]["controller"] = *controller;
    }
  }
  Json plant = recorder->merge(recorder->includes("plant"));
  // Factored per document, after the variant's controller was copied in: a $ref points into
  // its own document's definitions.
  const auto document = [](std::string_view title, Json schema) {
    return rig::config::factor_definitions(rig::config::schema_document(title, std::move(schema)));
  };
  return {
      {"rigd.schema.json", document("rigd rig file", std::move(rig))},
      {"rigd-scenario.schema.json", document("rigd comparison scenario", std::move(scenario))},
      {"rigd-plant.schema.json",
       document("rigd simulated plant (hal.sim.channels[i].plant)", std::move(plant))},
  };
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string source = RIG_SOURCE_DIR;
  std::string mode = "print";
  std::string dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--write" || a == "--check" || a == "--source") && i + 1 < argc) {
      (a == "--source" ? source : dir) = argv[++i];
      if (a != "--source") mode = a.substr(2);
    } else {
      std::cerr << "usage: rigd-schema [--source DIR] [--write DIR | --check DIR]\n";
      return 2;
    }
  }
  const auto outputs = generate(source);
  if (mode == "print") {
    std::cout << outputs.front().schema.dump() << "\n";
    return 0;
  }
  int status = 0;
  for (const auto& o : outputs) {
    const auto path = std::filesystem::path(dir) / o.file;
    const std::string text = o.schema.dump() + "\n";
    if (mode == "write") {
      std::ofstream(path) << text;
    } else if (read_file(path) != text) {
      std::cerr << path.string() << " is not what the Reader's declarations give now (a key was "
                << "added, removed or changed). Regenerate and commit it:\n"
                << "  " << argv[0] << " --write " << dir << "\n";
      status = 1;
    }
  }
  return status;
}
