#pragma once
// Single-producer single-consumer ring: the RT loop pushes one Record per cycle, the telemetry
// writer thread pops. Lock-free and wait-free on both sides; the storage is allocated once in the
// constructor and never again.
//
// Indices are free-running 64-bit counters (they never wrap in practice: 2^64 cycles at 1 kHz
// are 585 million years); the slot is index & mask_, so the capacity is rounded up to a power of
// two. Full is tail - head == capacity, empty is tail == head: all slots are usable.
//
// Memory ordering: the producer writes the slot, then publishes tail_ with release; the consumer
// reads tail_ with acquire before reading the slot (and symmetrically for head_, so the producer
// never overwrites a slot the consumer is still copying). Each side also keeps a cached copy of
// the other side's index and reloads it only when the cache says full/empty, so in steady state
// a push or pop touches only its own cache line.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <type_traits>

namespace rig::telemetry {

// x86-64 and aarch64 cache line; std::hardware_destructive_interference_size is avoided because
// GCC warns that its value may differ between translation units (-Winterference-size).
inline constexpr std::size_t kCacheLineBytes = 64;

template <class T>
class SpscRing {
  static_assert(std::is_nothrow_copy_assignable_v<T> && std::is_nothrow_default_constructible_v<T>,
                "slots are copied on the RT path and must never throw");

 public:
  // Non-RT. Allocates max(1, capacity) rounded up to a power of two slots.
  explicit SpscRing(std::size_t capacity)
      : capacity_(round_up_pow2(capacity)),
        mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // RT, producer thread only. Never waits; false (item not stored) when the ring is full.
  bool try_push(const T& item) noexcept {
    const std::uint64_t tail = producer_.tail.load(std::memory_order_relaxed);
    if (tail - producer_.cached_head == capacity_) {
      producer_.cached_head = consumer_.head.load(std::memory_order_acquire);
      if (tail - producer_.cached_head == capacity_) return false;
    }
    slots_[tail & mask_] = item;
    producer_.tail.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer thread only. Never waits; false (out untouched) when the ring is empty.
  bool try_pop(T& out) noexcept {
    const std::uint64_t head = consumer_.head.load(std::memory_order_relaxed);
    if (head == consumer_.cached_tail) {
      consumer_.cached_tail = producer_.tail.load(std::memory_order_acquire);
      if (head == consumer_.cached_tail) return false;
    }
    out = slots_[head & mask_];
    consumer_.head.store(head + 1, std::memory_order_release);
    return true;
  }

  // Any thread; a snapshot that may be stale by the time it is used.
  [[nodiscard]] std::size_t size() const noexcept {
    const std::uint64_t head = consumer_.head.load(std::memory_order_acquire);
    const std::uint64_t tail = producer_.tail.load(std::memory_order_acquire);
    return static_cast<std::size_t>(tail - head);
  }
  [[nodiscard]] bool empty() const noexcept { return size() == 0; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }

 private:
  static std::size_t round_up_pow2(std::size_t n) {
    if (n > (std::size_t{1} << 40)) throw std::length_error("SpscRing: capacity too large");
    std::size_t c = 1;
    while (c < n) c <<= 1;
    return c;
  }

  // Written by the producer: its own index and its view of the consumer's.
  struct alignas(kCacheLineBytes) ProducerSide {
    std::atomic<std::uint64_t> tail{0};
    std::uint64_t cached_head = 0;
  };
  // Written by the consumer.
  struct alignas(kCacheLineBytes) ConsumerSide {
    std::atomic<std::uint64_t> head{0};
    std::uint64_t cached_tail = 0;
  };

  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  ProducerSide producer_;
  ConsumerSide consumer_;
};

}  // namespace rig::telemetry
