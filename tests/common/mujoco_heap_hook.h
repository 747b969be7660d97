#pragma once
// With heap_counter.h, in the one file of a test executable that links MuJoCo: every mju_malloc
// goes through the counter (also under the sanitizers, where malloc itself is not counted), and
// is freed by the matching free. Installed before main().

#include <mujoco/mujoco.h>

#include <cstddef>
#include <cstdlib>

#include "heap_counter.h"

namespace lipwalk::test_support::detail {

inline void* MujocoMalloc(std::size_t size) {
  CountAllocation();
  // MuJoCo's own mju_malloc returns 64-byte aligned blocks, and mj_makeModel relies on it: it
  // lays out the mjModel buffer assuming that alignment ("mjModel buffer size mismatch" else).
  void* memory = nullptr;
  if (::posix_memalign(&memory, 64, size == 0 ? 64 : size) != 0) return nullptr;
  return memory;
}

inline void MujocoFree(void* memory) { std::free(memory); }

[[maybe_unused]] inline const bool mujoco_hooked = [] {
  mju_user_malloc = MujocoMalloc;
  mju_user_free = MujocoFree;
  return true;
}();

}  // namespace lipwalk::test_support::detail
