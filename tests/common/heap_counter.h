#pragma once
// Counts heap allocations, to test that control-tick code does not allocate. Include it in
// exactly ONE translation unit of a test executable: it defines the replacement operator new /
// delete and, with glibc and no sanitizer, malloc and its family, forwarding to glibc's own entry
// points (glibc exports them as __libc_* precisely so that a replacement can forward). Counting
// malloc is what sees Eigen's dynamic matrices, which allocate with std::malloc directly, and
// MuJoCo's default mju_malloc. Under a sanitizer, which interposes malloc itself, only operator
// new is counted (and, with mujoco_heap_hook.h, mju_malloc): HeapCounter::Available() is false
// then, and a test that needs malloc counted skips.

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LIPWALK_HEAP_COUNTER_SEES_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define LIPWALK_HEAP_COUNTER_SEES_MALLOC 0
#endif
#endif
#if !defined(LIPWALK_HEAP_COUNTER_SEES_MALLOC) && defined(__GLIBC__)
#define LIPWALK_HEAP_COUNTER_SEES_MALLOC 1
#endif
#if !defined(LIPWALK_HEAP_COUNTER_SEES_MALLOC)
#define LIPWALK_HEAP_COUNTER_SEES_MALLOC 0
#endif

namespace lipwalk::test_support {

inline std::atomic<long> heap_allocations{0};

inline void CountAllocation() { heap_allocations.fetch_add(1, std::memory_order_relaxed); }

// Allocations counted since the program started; a test takes the difference around its code.
inline long HeapAllocations() { return heap_allocations.load(std::memory_order_relaxed); }

// The same as a window: the allocations between Start() and Stop().
struct HeapCounter {
  static inline long start = 0;
  static void Start() { start = HeapAllocations(); }
  static long Stop() { return HeapAllocations() - start; }
  // Whether malloc (so Eigen) is counted, not only operator new.
  static constexpr bool Available() { return LIPWALK_HEAP_COUNTER_SEES_MALLOC != 0; }
};

namespace detail {

inline void* AllocateOrThrow(std::size_t size) {
  CountAllocation();
  void* memory = std::malloc(size == 0 ? 1 : size);
  if (memory == nullptr) throw std::bad_alloc();
  return memory;
}

inline void* AllocateAlignedOrThrow(std::size_t size, std::align_val_t alignment) {
  CountAllocation();
  void* memory = nullptr;
  const std::size_t align = std::max(static_cast<std::size_t>(alignment), sizeof(void*));
  if (::posix_memalign(&memory, align, size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return memory;
}

}  // namespace detail
}  // namespace lipwalk::test_support

void* operator new(std::size_t size) {
  return lipwalk::test_support::detail::AllocateOrThrow(size);
}
void* operator new[](std::size_t size) {
  return lipwalk::test_support::detail::AllocateOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return lipwalk::test_support::detail::AllocateOrThrow(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return lipwalk::test_support::detail::AllocateAlignedOrThrow(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return lipwalk::test_support::detail::AllocateAlignedOrThrow(size, alignment);
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete(void* memory, const std::nothrow_t&) noexcept { std::free(memory); }
void operator delete[](void* memory, const std::nothrow_t&) noexcept { std::free(memory); }
void operator delete(void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t, std::align_val_t) noexcept { std::free(memory); }

#if LIPWALK_HEAP_COUNTER_SEES_MALLOC
// Memory from the glibc functions not replaced here (valloc, pvalloc) is still glibc's and is
// freed correctly by free() below.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* memory);

void* malloc(std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* memory, std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  return __libc_realloc(memory, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memory, std::size_t alignment, std::size_t size) noexcept {
  lipwalk::test_support::CountAllocation();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* result = __libc_memalign(alignment, size);
  if (result == nullptr) return ENOMEM;
  *memory = result;
  return 0;
}
void free(void* memory) noexcept { __libc_free(memory); }
}  // extern "C"
#endif
