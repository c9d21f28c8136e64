#pragma once
// A single-writer seqlock for a trivially copyable snapshot: the RT thread store()s without ever
// waiting, readers on other threads retry until they copy a consistent version. The payload is
// held in relaxed atomic words (not a plain struct) so that a reader racing the writer reads
// torn words, which the sequence check rejects, instead of a data race (H.-J. Boehm, "Can
// seqlocks get along with programming language memory models?", 2012: the fence placement
// below is his figure 6).

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace rig::app {

template <class T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T> && std::is_default_constructible_v<T>);
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  // The one writer thread. Wait-free, allocation-free.
  void store(const T& value) noexcept {
    std::array<std::uint64_t, kWords> buf{};
    std::memcpy(buf.data(), &value, sizeof(T));
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);  // odd: a write is in progress
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(buf[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  // Any thread. False when the copy raced a store (retry).
  bool try_load(T& out) const noexcept {
    const std::uint64_t s1 = seq_.load(std::memory_order_acquire);
    if ((s1 & 1u) != 0) return false;
    std::array<std::uint64_t, kWords> buf{};
    for (std::size_t i = 0; i < kWords; ++i) buf[i] = words_[i].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) != s1) return false;
    std::memcpy(static_cast<void*>(&out), buf.data(), sizeof(T));
    return true;
  }

  // Non-RT readers: spins until a consistent copy (a store takes well under a microsecond).
  [[nodiscard]] T load() const noexcept {
    T out{};
    while (!try_load(out)) {
    }
    return out;
  }

  // How many stores so far (0: never published).
  [[nodiscard]] std::uint64_t version() const noexcept {
    return seq_.load(std::memory_order_acquire) / 2;
  }

 private:
  std::atomic<std::uint64_t> seq_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

}  // namespace rig::app
