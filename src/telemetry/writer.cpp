#include "telemetry/writer.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace rig::telemetry {
namespace {

constexpr std::size_t kBatchBytes = 256 * 1024;
constexpr auto kIdleSleep = std::chrono::milliseconds(2);

}  // namespace

Writer::Writer(Columns columns, std::size_t ring_capacity, std::size_t decimation)
    : columns_(std::move(columns)),
      ring_(ring_capacity),
      decimation_(std::max<std::size_t>(decimation, 1)),
      row_(columns_.max_row_chars()),
      batch_(std::max(kBatchBytes, columns_.max_row_chars())) {}

Writer::~Writer() {
  stop();
}

SetupResult Writer::start(const std::filesystem::path& csv,
                          std::vector<std::string> header_comments) {
  if (thread_.joinable() || file_ != nullptr) return SetupResult::failure("writer already started");
  std::error_code ec;
  if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path(), ec);
  if (ec)
    return SetupResult::failure("cannot create " + csv.parent_path().string() + ": " +
                                ec.message());
  file_ = std::fopen(csv.c_str(), "wb");
  if (file_ == nullptr) {
    return SetupResult::failure("cannot open " + csv.string() + ": " + std::strerror(errno));
  }
  std::string head;
  for (auto& c : header_comments) {
    std::replace(c.begin(), c.end(), '\n', ' ');
    std::replace(c.begin(), c.end(), '\r', ' ');
    head += "# " + c + "\n";
  }
  head += columns_.header() + "\n";
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size()) {
    std::fclose(file_);
    file_ = nullptr;
    return SetupResult::failure("cannot write " + csv.string());
  }
  stop_requested_.store(false, std::memory_order_relaxed);
  accepting_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
  return SetupResult::success();
}

bool Writer::push(const Record& record) noexcept {
  if (!accepting_.load(std::memory_order_relaxed)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const bool keep = decimation_phase_ == 0;
  if (++decimation_phase_ == decimation_) decimation_phase_ = 0;
  if (!keep) return true;
  if (ring_.try_push(record)) return true;
  dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void Writer::stop() {
  accepting_.store(false, std::memory_order_release);
  if (!thread_.joinable()) return;
  stop_requested_.store(true, std::memory_order_release);
  thread_.join();
}

void Writer::run() {
  for (;;) {
    // Read the flag before draining: whatever was pushed before stop() set it is then in the
    // ring and this final drain picks it up.
    const bool stopping = stop_requested_.load(std::memory_order_acquire);
    const std::size_t n = drain();
    if (stopping && n == 0) break;
    if (n == 0) {
      flush_batch();
      if (file_ != nullptr && std::fflush(file_) != 0) write_failed_.store(true);
      std::this_thread::sleep_for(kIdleSleep);
    }
  }
  flush_batch();
  if (std::fclose(file_) != 0) write_failed_.store(true);
  file_ = nullptr;
}

std::size_t Writer::drain() {
  std::size_t n = 0;
  Record r;
  while (ring_.try_pop(r)) {
    const std::size_t len = columns_.format_row(r, row_);
    if (batch_used_ + len > batch_.size()) flush_batch();
    std::memcpy(batch_.data() + batch_used_, row_.data(), len);
    batch_used_ += len;
    ++batch_rows_;
    ++n;
  }
  return n;
}

void Writer::flush_batch() {
  if (batch_used_ == 0) return;
  if (std::fwrite(batch_.data(), 1, batch_used_, file_) == batch_used_) {
    written_.fetch_add(batch_rows_, std::memory_order_relaxed);
  } else {
    write_failed_.store(true);
  }
  batch_used_ = 0;
  batch_rows_ = 0;
}

}  // namespace rig::telemetry
