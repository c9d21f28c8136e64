#pragma once
// Counts heap allocations made by the calling thread while a CountAllocations scope is alive, by
// replacing the global operator new of the test binary. Include this header from exactly ONE
// .cpp file of a test binary (it defines the replacement operators).

#include <atomic>
#include <cstdlib>
#include <new>

namespace rig::testing {

inline thread_local bool t_count_allocations = false;
inline std::atomic<long> g_allocations{0};

// While alive, allocations on this thread are counted; count() says how many so far.
class CountAllocations {
 public:
  CountAllocations() noexcept : start_(g_allocations.load()) { t_count_allocations = true; }
  ~CountAllocations() { t_count_allocations = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  [[nodiscard]] long count() const noexcept { return g_allocations.load() - start_; }

 private:
  long start_;
};

}  // namespace rig::testing

// The replacements pair malloc with free on purpose; GCC cannot see that they match.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (rig::testing::t_count_allocations) {
    rig::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop
