// libFuzzer target: the bytes as a rig file (issue 5). The input is named as if it lay in config/,
// so the shipped plant includes (`plant: rigs/paper000.yaml`) resolve and mutations explore them.

#include <cstddef>
#include <cstdint>

#include "app/rig_setup.hpp"
#include "fuzz_contract.hpp"

namespace {

const std::string kInputName = RIG_SOURCE_DIR "/config/fuzz-input.yaml";

// A setup without errors must be complete enough to run: the loop dereferences all of these.
void check_valid(const rig::app::RigSetup& setup) {
  if (!setup.backend) rig::fuzz::violation("valid setup without a backend");
  if (setup.channels.empty()) rig::fuzz::violation("valid setup without channels");
  for (const auto& c : setup.channels) {
    if (!c.controller) rig::fuzz::violation("valid channel '" + c.name + "' without controller");
    if (!c.reference) rig::fuzz::violation("valid channel '" + c.name + "' without reference");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = rig::fuzz::split_input(data, size);
  const auto setup = rig::fuzz::unless_known_throw(
      [&] { return rig::app::load_rig_text(in.text, kInputName, in.overrides); }, in.text);
  if (!setup) return 0;
  rig::fuzz::trace(setup->errors);
  if (setup->ok()) {
    check_valid(*setup);
  } else {
    rig::fuzz::check_errors(setup->errors, kInputName, in.overrides);
  }
  return 0;
}
