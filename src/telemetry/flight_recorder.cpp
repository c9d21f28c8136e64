#include "telemetry/flight_recorder.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rig::telemetry {
namespace {

std::size_t records_in(double seconds, double period_s) {
  return static_cast<std::size_t>(std::llround(seconds / period_s));
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

}  // namespace

FlightRecorderConfig read_flight_recorder_config(config::Reader& r) {
  FlightRecorderConfig c;
  // An hour at 1 kHz is 3.6 GB: beyond that the window is a configuration error.
  c.seconds = r.number("seconds", config::Range::open_closed(0.0, 3600.0), c.seconds);
  c.post_trigger_s = r.number("post_trigger_s", config::Range::non_negative(), c.post_trigger_s);
  if (c.post_trigger_s >= c.seconds) {
    r.error("post_trigger_s", "must be less than seconds (" + std::to_string(c.seconds) +
                                  "): the window must hold the trigger");
  }
  r.done();
  return c;
}

FlightRecorder::FlightRecorder(std::size_t capacity, std::size_t post_trigger_records)
    : post_(post_trigger_records) {
  if (capacity == 0 || post_trigger_records >= capacity) {
    throw std::invalid_argument("flight recorder: need 0 <= post_trigger_records (" +
                                std::to_string(post_trigger_records) + ") < capacity (" +
                                std::to_string(capacity) + ")");
  }
  // Value-initialised: every page is touched now (and locked by mlockall), not on the RT path.
  slots_.resize(capacity);
}

FlightRecorder::FlightRecorder(const FlightRecorderConfig& config, double period_s)
    : FlightRecorder(records_in(config.seconds, period_s),
                     records_in(config.post_trigger_s, period_s)) {}

void FlightRecorder::record(const Record& r) noexcept {
  const Phase phase = phase_.load(std::memory_order_acquire);
  if (phase == Phase::frozen) {
    rearmed_ = true;
    return;
  }
  if (rearmed_) {  // first record after a rearm: the old window is history
    rearmed_ = false;
    filled_ = 0;
  }
  slots_[next_] = r;
  next_ = next_ + 1 == slots_.size() ? 0 : next_ + 1;
  if (filled_ < slots_.size()) ++filled_;
  if (phase == Phase::post_trigger && --post_left_ == 0) freeze();
}

void FlightRecorder::trigger() noexcept {
  if (phase_.load(std::memory_order_acquire) != Phase::armed) return;
  if (rearmed_) {  // rearmed but nothing recorded since: the window is empty
    rearmed_ = false;
    filled_ = 0;
  }
  trigger_after_record_ = filled_ > 0;
  const std::size_t last = next_ == 0 ? slots_.size() - 1 : next_ - 1;
  trigger_after_cycle_ = trigger_after_record_ ? slots_[last].cycle : 0;
  if (post_ == 0) {
    freeze();
    return;
  }
  post_left_ = post_;
  phase_.store(Phase::post_trigger, std::memory_order_relaxed);
}

void FlightRecorder::freeze() noexcept {
  phase_.store(Phase::frozen, std::memory_order_release);
}

bool FlightRecorder::rearm() noexcept {
  if (!frozen()) return false;
  phase_.store(Phase::armed, std::memory_order_release);
  return true;
}

std::vector<Record> FlightRecorder::window() const {
  std::vector<Record> out;
  if (!frozen()) return out;
  out.reserve(filled_);
  // The oldest valid slot is filled_ slots behind next_.
  const std::size_t n = slots_.size();
  const std::size_t first = (next_ + n - filled_) % n;
  for (std::size_t i = 0; i < filled_; ++i) out.push_back(slots_[(first + i) % n]);
  return out;
}

SetupResult FlightRecorder::dump(const std::filesystem::path& csv, const Columns& columns) const {
  if (!frozen()) return SetupResult::failure("flight recorder is not frozen");
  std::error_code ec;
  if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path(), ec);
  if (ec) {
    return SetupResult::failure("cannot create " + csv.parent_path().string() + ": " +
                                ec.message());
  }
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(csv.c_str(), "wb"));
  if (!file) {
    return SetupResult::failure("cannot open " + csv.string() + ": " + std::strerror(errno));
  }
  std::string head = "# flight_recorder ";
  head += trigger_after_record_ ? "trigger_after_cycle=" + std::to_string(trigger_after_cycle_)
                                : std::string("trigger_before_first_record");
  head += " post_trigger_records=" + std::to_string(post_) + " records=" + std::to_string(filled_) +
          "\n" + columns.header() + "\n";
  bool ok = std::fwrite(head.data(), 1, head.size(), file.get()) == head.size();
  std::vector<char> row(columns.max_row_chars());
  for (const Record& r : window()) {
    const std::size_t len = columns.format_row(r, row);
    ok = ok && std::fwrite(row.data(), 1, len, file.get()) == len;
  }
  ok = ok && std::fflush(file.get()) == 0;
  return ok ? SetupResult::success() : SetupResult::failure("cannot write " + csv.string());
}

}  // namespace rig::telemetry
