#pragma once
// What every fuzz harness checks after a load (issue 5): the input ends in a valid configuration
// or in errors that each name a file:line:column (or the --set override they came from) and say
// what is wrong. A violation aborts, so libFuzzer records the input as a crash.

#include <cstddef>
#include <cstdint>
#include <ios>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rig/config.hpp"

namespace rig::fuzz {

// The fuzz input split into the YAML text (all of it: the override lines are YAML comments) and
// the `--set` overrides spelled in it as lines "#set key.path=value" (at most kMaxOverrides), so
// that mutations also reach the override paths and the includes they defer into.
struct Input {
  std::string text;
  std::vector<std::string> overrides;
};
inline constexpr std::size_t kMaxOverrides = 4;
Input split_input(const std::uint8_t* data, std::size_t size);

// Aborts with the offending error unless each one has a message and a `where` that is either
// "file:line:column" (line, column >= 1; file the input itself or a file that exists, i.e. an
// include) or "--set A" for one of the `overrides` applied. Errors of a finding listed in
// tests/fuzz/known_findings.txt (reported, not fixed yet) are let through.
void check_errors(const std::vector<config::Error>& errors, const std::string& input_file,
                  const std::vector<std::string>& overrides);

// True when tests/fuzz/known_findings.txt lists the finding `name` (reported, not fixed yet).
bool is_known(std::string_view name);

// True when `text` (the input: its #set lines, a scenario's set: lists) holds a key-path part of
// digits too large for unsigned long, ".99999999999999999999." or "[99999999999999999999]".
bool has_overflowing_index(std::string_view text);

// Runs `load` and returns what it returns. Two reported, not yet fixed findings make the loader
// throw; while one is listed as known, an input that hits it counts as handled (nullopt):
//   folder-read-throws      an include or rig file naming a folder: std::ios_base::failure
//   override-index-throws   --set a.99999999999999999999.b=1: std::out_of_range from stoul
// Every other exception escapes to libFuzzer as the bug it is.
template <class Load>
auto unless_known_throw(Load&& load, std::string_view input) -> std::optional<decltype(load())> {
  try {
    return load();
  } catch (const std::ios_base::failure&) {
    if (!is_known("folder-read-throws")) throw;
  } catch (const std::out_of_range&) {
    if (!is_known("override-index-throws") || !has_overflowing_index(input)) throw;
  }
  return std::nullopt;
}

// With RIG_FUZZ_VERBOSE=1 in the environment, prints the outcome of one input (to see what a seed
// or a reproducer exercises); otherwise does nothing.
void trace(const std::vector<config::Error>& errors);

// Aborts with `what` (the contract is broken even though nothing crashed).
[[noreturn]] void violation(const std::string& what);

}  // namespace rig::fuzz
