#include "app/test_profiles.hpp"

#include <limits>
#include <string>

#include "rig/reference.hpp"

namespace rig::app {

namespace {

using config::Range;

std::string channel_list(const std::vector<rt::Channel>& channels) {
  std::string out;
  for (const auto& c : channels) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

// One `channels:` entry of a profile: which channel, and its trajectories for this test.
void read_profile_channel(config::Reader& r, const std::vector<rt::Channel>& channels,
                          rt::TestProfile& profile, std::vector<bool>& named) {
  const std::string name = r.text("name");
  std::size_t index = channels.size();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (channels[i].name == name) index = i;
  }
  auto ref = r.optional_child("reference");
  auto far = r.optional_child("far_end");
  // Read either way, so a bad reference is reported even under a misspelt channel name.
  auto reference = ref ? reference::make(*ref) : nullptr;
  auto far_end = far ? reference::make(*far) : nullptr;
  if (!ref && !far) r.error("reference", "a test's channel needs a reference or a far_end");
  r.done();
  if (index == channels.size()) {
    if (!name.empty()) {
      r.error("name", "unknown channel '" + name + "' (channels: " + channel_list(channels) + ")");
    }
    return;
  }
  if (named[index]) {
    r.error("name", "channel '" + name + "' is named twice in this test");
    return;
  }
  named[index] = true;
  profile.reference[index] = std::move(reference);
  profile.far_end[index] = std::move(far_end);
}

}  // namespace

std::vector<rt::TestProfile> read_test_profiles(config::Reader& root,
                                                const std::vector<rt::Channel>& channels) {
  std::vector<rt::TestProfile> out;
  auto tests = root.list("tests", 0, kMaxTests);
  for (auto& t : tests) {
    rt::TestProfile p;
    p.name = t.text("name");
    if (p.name == kDefaultTestName) {
      t.error("name", std::string("'") + kDefaultTestName +
                          "' is reserved: it starts the channels' own references");
    }
    for (const auto& other : out) {
      if (!p.name.empty() && other.name == p.name) {
        t.error("name", "duplicate test name '" + p.name + "'");
      }
    }
    p.duration_s =
        t.number("duration_s", Range::positive(), std::numeric_limits<double>::infinity());
    std::vector<bool> named(channels.size(), false);
    for (auto& c : t.list("channels", 1, kMaxChannels)) {
      read_profile_channel(c, channels, p, named);
    }
    t.done();
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rig::app
