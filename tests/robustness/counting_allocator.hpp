// A counting replacement of the global operator new/delete, for the alloc_*_test executables
// only (include it from exactly one .cpp of a test executable: it defines the operators).
//
//   deck::test::AllocCounter::Start();  ... per-frame calls ...  auto n = AllocCounter::Stop();
//
// Two levels are counted:
//  - `news()`: calls of any form of global operator new (everything C++ allocates: std::vector,
//    std::string, Eigen's dynamic matrices, ...);
//  - `mallocs()`: calls of malloc/calloc/realloc/posix_memalign/aligned_alloc/memalign, which
//    also sees OpenCV's cv::fastMalloc (cv::Mat buffers) and C libraries. This level replaces
//    glibc's malloc by forwarding to __libc_malloc, which cannot coexist with AddressSanitizer's
//    own malloc: under ASan (DECK_SANITIZE) only operator new is counted (`malloc_counted()` is
//    false), the release build counts both.
// While counting, the first few allocations keep their call stacks (glibc backtrace, which
// does not allocate once warmed up) so that a failing test can say who allocated.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define DECK_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DECK_TEST_COUNT_MALLOC 0
#endif
#endif
#ifndef DECK_TEST_COUNT_MALLOC
#define DECK_TEST_COUNT_MALLOC 1
#endif

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace deck::test {

class AllocCounter {
 public:
  static constexpr int kStacks = 6;
  static constexpr int kDepth = 24;

  static void Start() {
    void* warm[2];
    backtrace(warm, 2);  // loads libgcc's unwinder now, not inside a counted allocation
    news_.store(0);
    mallocs_.store(0);
    bytes_.store(0);
    stacks_ = 0;
    counting_.store(true);
  }
  static void Stop() { counting_.store(false); }
  static long news() { return news_.load(); }
  static long mallocs() { return mallocs_.load(); }
  static long bytes() { return bytes_.load(); }
  static bool malloc_counted() {
#if DECK_TEST_COUNT_MALLOC
    return true;
#else
    return false;
#endif
  }
  /// Checks that the replacement is in effect (a count of 0 must mean "no allocation", not
  /// "not hooked"): one operator new and one malloc are seen. Returns false otherwise.
  static bool SelfTest() {
    Start();
    int* volatile p = new int(7);
    void* volatile m = std::malloc(24);
    Stop();
    const bool ok = news() >= 1 && (!malloc_counted() || mallocs() >= 2);
    delete p;
    std::free(m);
    return ok;
  }
  /// Prints the recorded stacks to stderr (no allocation: backtrace_symbols_fd).
  static void PrintStacks() {
    for (int i = 0; i < stacks_; ++i) {
      std::fprintf(stderr, "--- allocation %d (%zu bytes):\n", i, sizes_[i]);
      std::fflush(stderr);
      backtrace_symbols_fd(frames_[i], depth_[i], STDERR_FILENO);
    }
  }
  static void OnNew() {
    if (counting_.load(std::memory_order_relaxed)) news_.fetch_add(1);
  }
  static void OnAlloc(std::size_t n) {
    if (!counting_.load(std::memory_order_relaxed)) return;
    mallocs_.fetch_add(1);
    bytes_.fetch_add(static_cast<long>(n));
    if (stacks_ < kStacks && !in_hook_) {
      in_hook_ = true;
      sizes_[stacks_] = n;
      depth_[stacks_] = backtrace(frames_[stacks_], kDepth);
      ++stacks_;
      in_hook_ = false;
    }
  }

 private:
  static inline std::atomic<bool> counting_{false};
  static inline std::atomic<long> news_{0};
  static inline std::atomic<long> mallocs_{0};
  static inline std::atomic<long> bytes_{0};
  static inline int stacks_ = 0;
  static inline bool in_hook_ = false;
  static inline void* frames_[kStacks][kDepth] = {};
  static inline int depth_[kStacks] = {};
  static inline std::size_t sizes_[kStacks] = {};
};

}  // namespace deck::test

#if DECK_TEST_COUNT_MALLOC
// malloc level: forward to glibc's implementation, counting.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(k * n);
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(n);
  return __libc_realloc(p, n);
}
void free(void* p) noexcept { __libc_free(p); }
int posix_memalign(void** out, std::size_t align, std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(n);
  void* p = __libc_memalign(align, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void* aligned_alloc(std::size_t align, std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(n);
  return __libc_memalign(align, n);
}
void* memalign(std::size_t align, std::size_t n) noexcept {
  deck::test::AllocCounter::OnAlloc(n);
  return __libc_memalign(align, n);
}
}
#endif

// The replaced operators: every form of new goes through malloc / posix_memalign, counted.
namespace deck_test_alloc_detail {
inline void* Allocate(std::size_t n) {
  deck::test::AllocCounter::OnNew();
#if !DECK_TEST_COUNT_MALLOC
  deck::test::AllocCounter::OnAlloc(n);  // records the stack (malloc itself is not hooked)
#endif
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
inline void* AllocateAligned(std::size_t n, std::size_t align) {
  deck::test::AllocCounter::OnNew();
#if !DECK_TEST_COUNT_MALLOC
  deck::test::AllocCounter::OnAlloc(n);
#endif
  void* p = nullptr;
  if (posix_memalign(&p, align < sizeof(void*) ? sizeof(void*) : align, n == 0 ? 1 : n) != 0)
    throw std::bad_alloc();
  return p;
}
}  // namespace deck_test_alloc_detail

void* operator new(std::size_t n) { return deck_test_alloc_detail::Allocate(n); }
void* operator new[](std::size_t n) { return deck_test_alloc_detail::Allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return deck_test_alloc_detail::Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return deck_test_alloc_detail::Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) {
  return deck_test_alloc_detail::AllocateAligned(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return deck_test_alloc_detail::AllocateAligned(n, static_cast<std::size_t>(a));
}
// The replaced new allocates with malloc, so free is the matching release.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
