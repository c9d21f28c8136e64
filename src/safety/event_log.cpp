#include "safety/event_log.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <system_error>

#include "telemetry/json_writer.hpp"

namespace rig::safety {
namespace {

constexpr auto kIdleSleep = std::chrono::milliseconds(5);

// Appends `"key":` -- keys are identifiers, no escaping needed.
void key(std::string& out, std::string_view k) {
  out += out.size() > 1 ? ",\"" : "\"";
  out += k;
  out += "\":";
}

void number(std::string& out, std::string_view k, double v) {
  key(out, k);
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  // Shortest representation that round-trips.
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

void integer(std::string& out, std::string_view k, std::uint64_t v) {
  key(out, k);
  out += std::to_string(v);
}

void text(std::string& out, std::string_view k, std::string_view v) {
  key(out, k);
  out += telemetry::json_quote(v);
}

bool has_quantity(FaultCode c) {
  return c == FaultCode::limit || c == FaultCode::invalid_feedback;
}

}  // namespace

std::string event_json(const Event& e, const std::vector<std::string>& channel_names) {
  std::string out = "{";
  number(out, "t_s", e.t_s);
  integer(out, "cycle", e.cycle);
  text(out, "kind", name(e.kind));
  integer(out, "channel", e.channel);
  text(out, "channel_name", e.channel < channel_names.size() ? channel_names[e.channel] : "");
  switch (e.kind) {
    case EventKind::limit_tripped:
      text(out, "quantity", name(e.quantity));
      number(out, "value", e.value);
      number(out, "limit", e.limit);
      text(out, "action", name(e.action));
      break;
    case EventKind::limit_rearmed:
      text(out, "quantity", name(e.quantity));
      number(out, "value", e.value);
      break;
    case EventKind::signal_invalid:
      text(out, "quantity", name(e.quantity));
      text(out, "fault", name(e.fault));
      number(out, "value", e.value);
      break;
    case EventKind::signal_valid:
      text(out, "quantity", name(e.quantity));
      break;
    case EventKind::fault_latched:
      text(out, "code", code_name(e.code));
      if (has_quantity(e.code)) text(out, "quantity", name(e.quantity));
      number(out, "value", e.value);
      number(out, "limit", e.limit);
      text(out, "action", name(e.action));
      break;
    case EventKind::state_changed:
      text(out, "from", name(e.from));
      text(out, "to", name(e.to));
      break;
    case EventKind::command_accepted:
      text(out, "command", name(e.command));
      text(out, "from", name(e.from));
      text(out, "to", name(e.to));
      break;
    case EventKind::command_refused:
      text(out, "command", name(e.command));
      text(out, "from", name(e.from));
      text(out, "reason", e.reason != nullptr ? e.reason : "");
      break;
  }
  out += '}';
  return out;
}

EventLogWriter::~EventLogWriter() {
  stop();
}

SetupResult EventLogWriter::start(EventLog& log, const std::filesystem::path& jsonl,
                                  std::vector<std::string> channel_names, Callback on_event) {
  if (thread_.joinable()) return SetupResult::failure("event log writer already started");
  std::error_code ec;
  if (jsonl.has_parent_path()) std::filesystem::create_directories(jsonl.parent_path(), ec);
  if (ec) {
    return SetupResult::failure("cannot create " + jsonl.parent_path().string() + ": " +
                                ec.message());
  }
  file_ = std::fopen(jsonl.c_str(), "wb");
  if (file_ == nullptr) {
    return SetupResult::failure("cannot open " + jsonl.string() + ": " + std::strerror(errno));
  }
  log_ = &log;
  channel_names_ = std::move(channel_names);
  on_event_ = std::move(on_event);
  batch_.clear();
  batch_.reserve(log.capacity());
  stop_requested_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
  return SetupResult::success();
}

void EventLogWriter::stop() {
  if (!thread_.joinable()) return;
  stop_requested_.store(true, std::memory_order_release);
  thread_.join();
}

std::vector<Event> EventLogWriter::events() const {
  const std::lock_guard lock(events_mutex_);
  return events_;
}

std::uint64_t EventLogWriter::events_not_kept() const {
  const std::lock_guard lock(events_mutex_);
  return not_kept_;
}

void EventLogWriter::run() {
  for (;;) {
    // Read the flag before draining: whatever was pushed before stop() set it is in the ring
    // by then and this drain writes it.
    const bool stopping = stop_requested_.load(std::memory_order_acquire);
    const std::size_t n = drain();
    if (stopping && n == 0) break;
    if (n == 0) std::this_thread::sleep_for(kIdleSleep);
  }
  if (std::fclose(file_) != 0) write_failed_.store(true);
  file_ = nullptr;
}

void EventLogWriter::note(std::string json_line) {
  const std::lock_guard lock(notes_mutex_);
  notes_.push_back(std::move(json_line));
}

std::size_t EventLogWriter::drain() {
  const auto write = [this](std::string line) {
    line += '\n';
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) write_failed_.store(true);
  };
  batch_.clear();
  Event e;
  while (log_->pop(e)) {
    batch_.push_back(e);
    write(event_json(e, channel_names_));
  }
  std::vector<std::string> notes;
  {
    const std::lock_guard lock(notes_mutex_);
    notes.swap(notes_);
  }
  for (auto& n : notes) write(std::move(n));
  if (batch_.empty() && notes.empty()) return 0;
  if (std::fflush(file_) != 0) write_failed_.store(true);
  if (batch_.empty()) return notes.size();
  {
    const std::lock_guard lock(events_mutex_);
    const std::size_t room = keep_at_most_ - std::min(keep_at_most_, events_.size());
    const std::size_t kept = std::min(room, batch_.size());
    events_.insert(events_.end(), batch_.begin(),
                   batch_.begin() + static_cast<std::ptrdiff_t>(kept));
    not_kept_ += batch_.size() - kept;
  }
  if (on_event_) {
    for (const Event& b : batch_) on_event_(b);
  }
  return batch_.size() + notes.size();
}

}  // namespace rig::safety
