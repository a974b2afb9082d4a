#include "rtgnav_core/heap_policy.hpp"

#include <malloc.h>

namespace rtgnav {

bool keep_freed_heap_memory() {
  // 32 MiB is the largest mmap threshold glibc accepts on 64 bits (half its heap size).
  const int mmap_threshold_bytes = 32 << 20;
  const int trim_threshold_bytes = 256 << 20;
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, mmap_threshold_bytes) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, trim_threshold_bytes) == 1;
  return mmap_set && trim_set;
}

}  // namespace rtgnav
