#include "telemetry/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>

namespace rig::telemetry {
namespace {

TEST(SpscRing, PopsInTheOrderPushed) {
  SpscRing<int> ring(8);
  for (int i = 1; i <= 5; ++i) ASSERT_TRUE(ring.try_push(i));
  for (int i = 1; i <= 5; ++i) {
    int out = 0;
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, i);
  }
}

TEST(SpscRing, PopOnEmptyFailsAndLeavesOutputUntouched) {
  SpscRing<int> ring(4);
  int out = 42;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(out, 42);
  EXPECT_TRUE(ring.empty());
}

TEST(SpscRing, RoundsCapacityUpToPowerOfTwoAndUsesEverySlot) {
  SpscRing<int> ring(5);
  ASSERT_EQ(ring.capacity(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(ring.try_push(i)) << i;
  EXPECT_FALSE(ring.try_push(99));
  EXPECT_EQ(ring.size(), 8u);
  int out = -1;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 0);
  EXPECT_TRUE(ring.try_push(8));
  EXPECT_FALSE(ring.try_push(9));
}

TEST(SpscRing, KeepsOrderAcrossManyWrapArounds) {
  SpscRing<std::uint64_t> ring(4);
  std::uint64_t next_in = 0;
  std::uint64_t next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    const int n = 1 + round % 4;
    for (int i = 0; i < n; ++i) ASSERT_TRUE(ring.try_push(next_in++));
    for (int i = 0; i < n; ++i) {
      std::uint64_t out = 0;
      ASSERT_TRUE(ring.try_pop(out));
      ASSERT_EQ(out, next_out++);
    }
  }
}

// A payload larger than one atomic word, so that a torn read (slot reused too early) shows up
// as fields that disagree.
struct Item {
  std::uint64_t seq = 0;
  std::array<std::uint64_t, 7> check{};
};
Item make_item(std::uint64_t seq) {
  Item it;
  it.seq = seq;
  for (std::size_t k = 0; k < it.check.size(); ++k) it.check[k] = seq * 2654435761u + k;
  return it;
}
bool consistent(const Item& it) {
  return make_item(it.seq).check == it.check;
}

constexpr std::uint64_t kStressItems = 1'000'000;

TEST(SpscRing, TwoThreadsTransferEverySequencedItemWhenProducerRetries) {
  SpscRing<Item> ring(64);
  std::thread producer([&] {
    for (std::uint64_t s = 0; s < kStressItems; ++s) {
      const Item it = make_item(s);
      while (!ring.try_push(it)) std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t torn = 0;
  Item out;
  while (expected < kStressItems) {
    if (!ring.try_pop(out)) continue;
    ASSERT_EQ(out.seq, expected);
    torn += consistent(out) ? 0 : 1;
    ++expected;
  }
  producer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_FALSE(ring.try_pop(out));
}

TEST(SpscRing, TwoThreadsLoseOnlyTheItemsTheProducerSawRejected) {
  SpscRing<Item> ring(16);
  std::uint64_t drops = 0;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t s = 0; s < kStressItems; ++s) {
      if (!ring.try_push(make_item(s))) ++drops;
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  bool increasing = true;
  std::uint64_t torn = 0;
  Item out;
  for (;;) {
    const bool finished = done.load(std::memory_order_acquire);
    if (ring.try_pop(out)) {
      if (received > 0 && out.seq <= last) increasing = false;
      torn += consistent(out) ? 0 : 1;
      last = out.seq;
      ++received;
    } else if (finished) {
      break;
    }
  }
  producer.join();
  EXPECT_TRUE(increasing);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(received + drops, kStressItems);
}

}  // namespace
}  // namespace rig::telemetry
