#pragma once
// `tests:` of a rig file: named test profiles an operator starts by name (`rigctl start NAME`).
//
//   tests:
//     - name: sine_5kN
//       duration_s: 60            # optional: stops itself (the normal stop ramp) after 60 s of
//                                 # program time; absent = runs until `stop`
//       channels:
//         - name: force           # a channel of `channels:`
//           reference: {type: sine, amplitude: 5000, frequency_Hz: 1}
//           far_end: {...}        # optional, a prescribed far-end motion for this test
//
// A channel a profile does not name follows its own configured `reference:` (and `far_end:`),
// as in a start without a test; so does a named channel for whichever of the two it leaves out.
// Both take exactly what a channel's `reference:` takes (reference::make). A list of named
// entries, like `channels:`, rather than a map keyed by name: every key is then declared to the
// strict Reader (done() checks them, the JSON Schema describes them).
//
// Non-RT: allocates, at load time.

#include <memory>
#include <vector>

#include "rig/config.hpp"
#include "rt/channel.hpp"
#include "rt/test_profile.hpp"

namespace rig::app {

// The most profiles one rig file may name.
inline constexpr std::size_t kMaxTests = 64;
// The name a start uses for the channels' own references; no profile may take it.
inline constexpr const char* kDefaultTestName = "default";

// Reads `tests:` from the root map against the already-read `channels`. Errors (an unknown or
// repeated channel, a bad reference, a repeated or reserved test name) go to the root's
// context with their location; the profiles read so far are returned regardless.
std::vector<rt::TestProfile> read_test_profiles(config::Reader& root,
                                                const std::vector<rt::Channel>& channels);

}  // namespace rig::app
