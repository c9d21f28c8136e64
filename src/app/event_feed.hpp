#pragma once
// The recent supervisor events as JSON lines, for the control socket's `events` command: the
// event log's writer thread add()s each one (after writing it to events.jsonl), the socket
// thread reads what is new since its last look. Non-RT (a mutex between two ordinary threads).

#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace rig::app {

class EventFeed {
 public:
  explicit EventFeed(std::size_t keep = 1000) : keep_(keep) {}

  void add(std::string json_line);
  // Lines with sequence numbers >= `from` (the oldest kept if those are gone); `next` becomes
  // the number to ask from next time.
  [[nodiscard]] std::vector<std::string> since(std::uint64_t from, std::uint64_t& next) const;
  // The last `n` lines.
  [[nodiscard]] std::vector<std::string> recent(std::size_t n, std::uint64_t& next) const;

 private:
  std::size_t keep_;
  mutable std::mutex mutex_;
  std::deque<std::string> lines_;  // guarded; lines_[i] has sequence number first_ + i
  std::uint64_t first_ = 0;
};

}  // namespace rig::app
