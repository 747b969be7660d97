#pragma once
// Counts heap allocations, to test that the control-tick code does not allocate. It interposes
// the C allocator (operator new and Eigen both end in malloc), forwarding to glibc's own entry
// points. Include it in exactly ONE translation unit of a test executable: it defines malloc.
// Under a sanitizer, which interposes malloc itself, counting is disabled and tests skip.

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define LIPWALK_HEAP_COUNTER_DISABLED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define LIPWALK_HEAP_COUNTER_DISABLED 1
#endif
#endif

namespace lipwalk::test_support {

// Allocations counted since the last Start(), while counting.
struct HeapCounter {
  static inline bool counting = false;
  static inline long allocations = 0;
  static void Note() {
    if (counting) ++allocations;
  }
  static void Start() {
    allocations = 0;
    counting = true;
  }
  static long Stop() {
    counting = false;
    return allocations;
  }
  static constexpr bool Available() {
#ifdef LIPWALK_HEAP_COUNTER_DISABLED
    return false;
#else
    return true;
#endif
  }
};

}  // namespace lipwalk::test_support

#ifndef LIPWALK_HEAP_COUNTER_DISABLED
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);

void* malloc(std::size_t size) noexcept {
  lipwalk::test_support::HeapCounter::Note();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  lipwalk::test_support::HeapCounter::Note();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  lipwalk::test_support::HeapCounter::Note();
  return __libc_realloc(pointer, size);
}
}
#endif
