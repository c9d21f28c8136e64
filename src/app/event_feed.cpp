#include "app/event_feed.hpp"

#include <algorithm>

namespace rig::app {

void EventFeed::add(std::string json_line) {
  const std::lock_guard lock(mutex_);
  lines_.push_back(std::move(json_line));
  while (lines_.size() > keep_) {
    lines_.pop_front();
    ++first_;
  }
}

std::vector<std::string> EventFeed::since(std::uint64_t from, std::uint64_t& next) const {
  const std::lock_guard lock(mutex_);
  const std::uint64_t begin = std::max(from, first_);
  next = first_ + lines_.size();
  std::vector<std::string> out;
  for (std::uint64_t s = begin; s < next; ++s) out.push_back(lines_[s - first_]);
  return out;
}

std::vector<std::string> EventFeed::recent(std::size_t n, std::uint64_t& next) const {
  std::uint64_t end = 0;
  {
    const std::lock_guard lock(mutex_);
    end = first_ + lines_.size();
  }
  return since(end > n ? end - n : 0, next);
}

}  // namespace rig::app
