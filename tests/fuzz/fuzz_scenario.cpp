// libFuzzer target: the bytes as a comparison scenario (config/scenarios/*.yaml). load_scenario
// reads a file and resolves `rig: ../sim.yaml` against its folder, so each input is written into
// a private copy of config/ whose entries are links to the shipped files: the shipped rigs and
// their plants load as in the repository, and nothing is written into the source tree.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/scenario.hpp"
#include "fuzz_contract.hpp"

namespace fs = std::filesystem;

namespace {

// <tmp>/rig-fuzz-XXXXXX/config/{sim.yaml -> shipped, rigs -> shipped, scenarios/{links, input}}.
// Removed at exit; a crash leaves it behind in TMPDIR (scripts/fuzz.sh points TMPDIR into the
// build folder).
class Scratch {
 public:
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "rig-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) rig::fuzz::violation("mkdtemp failed: " + pattern);
    root_ = pattern;
    const fs::path shipped = fs::path(RIG_SOURCE_DIR) / "config";
    const fs::path config = root_ / "config";
    fs::create_directories(config / "scenarios");
    for (const auto& entry : fs::directory_iterator(shipped)) {
      if (entry.path().filename() != "scenarios") {
        fs::create_symlink(entry.path(), config / entry.path().filename());
      }
    }
    for (const auto& entry : fs::directory_iterator(shipped / "scenarios")) {
      fs::create_symlink(entry.path(), config / "scenarios" / entry.path().filename());
    }
    input_ = (config / "scenarios" / "fuzz-input.yaml").string();
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  [[nodiscard]] const std::string& input() const { return input_; }

 private:
  fs::path root_;
  std::string input_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const auto in = rig::fuzz::split_input(data, size);
  {
    std::ofstream out(scratch.input(), std::ios::binary | std::ios::trunc);
    out << in.text;
    if (!out) rig::fuzz::violation("cannot write " + scratch.input());
  }
  const auto scenario = rig::fuzz::unless_known_throw(
      [&] { return rig::app::load_scenario(scratch.input(), in.overrides); }, in.text);
  if (!scenario) return 0;
  rig::fuzz::trace(scenario->errors);
  if (scenario->ok()) {
    if (scenario->variants.empty()) rig::fuzz::violation("valid scenario without variants");
  } else {
    // A variant's rig errors may name any of its overrides (the scenario's own `set:` lists).
    std::vector<std::string> sets = in.overrides;
    for (const auto& v : scenario->variants) {
      sets.insert(sets.end(), v.sets.begin(), v.sets.end());
    }
    rig::fuzz::check_errors(scenario->errors, scratch.input(), sets);
  }
  return 0;
}
