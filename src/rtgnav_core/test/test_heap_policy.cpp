// keep_freed_heap_memory() against glibc's own accounting (mallinfo2): a block its
// defaults would map on its own comes from the heap, and freeing it keeps it there.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "rtgnav_core/heap_policy.hpp"

TEST(HeapPolicy, AFreedLargeBlockStaysInTheHeapForTheNextAllocation) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizer's allocator serves malloc here, not glibc's";
#endif
  ASSERT_TRUE(rtgnav::keep_freed_heap_memory());
  const size_t size = size_t(8) << 20;  // glibc's default threshold, 128 KiB, would map it alone
  const struct mallinfo2 before = mallinfo2();
  char* volatile block = static_cast<char*>(std::malloc(size));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, size);
  const struct mallinfo2 allocated = mallinfo2();
  EXPECT_EQ(allocated.hblkhd, before.hblkhd) << "mapped on its own";
  EXPECT_GE(allocated.uordblks, before.uordblks + size) << "not from the heap";
  std::free(block);
  const struct mallinfo2 freed = mallinfo2();
  EXPECT_EQ(freed.arena, allocated.arena) << "the heap was trimmed back to the kernel";
  EXPECT_GE(freed.fordblks, size) << "the block is not kept free for reuse";
}
