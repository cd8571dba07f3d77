// large_allocator.h: large arrays come from 2 MiB-aligned mappings, and a freed mapping is
// kept for the next allocation of its length, the least recently kept giving way to newer
// ones. A kept mapping holds what it last held (a fresh one reads zero), which is how these
// tests see whether a mapping was reused.
#include "src/core/util/large_allocator.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace shadelab {
namespace {

constexpr std::size_t kMiB = std::size_t(1) << 20;

// Allocates `bytes`, checks the alignment, writes `mark` at both ends and frees it.
void leaveMark(std::size_t bytes, std::uint32_t mark) {
  auto* p = static_cast<std::uint32_t*>(allocateLarge(bytes));
  ASSERT_EQ(reinterpret_cast<std::uintptr_t>(p) % (2 * kMiB), 0u);
  p[0] = mark;
  p[bytes / sizeof(std::uint32_t) - 1] = mark;
  freeLarge(p, bytes);
}

// Whether the next allocation of `bytes` still holds `mark` at its start (then frees it).
bool holdsMark(std::size_t bytes, std::uint32_t mark) {
  auto* p = static_cast<std::uint32_t*>(allocateLarge(bytes));
  const bool held = p[0] == mark;
  freeLarge(p, bytes);
  return held;
}

TEST(LargeAllocator, AFreedMappingIsReusedByTheNextOfItsLength) {
  const std::size_t bytes = 3 * kMiB + 12;  // mapped as 4 MiB
  leaveMark(bytes, 0x5eed1234u);
  EXPECT_TRUE(holdsMark(bytes, 0x5eed1234u));
  // Another request rounding to the same 4 MiB takes it too.
  leaveMark(bytes, 0x0badcafeu);
  EXPECT_TRUE(holdsMark(4 * kMiB, 0x0badcafeu));
}

TEST(LargeAllocator, TheNewestFreedMappingIsKeptWhenTheCacheIsFull) {
  // Fill every slot with mappings of other lengths (what an envelope leaves behind), then
  // free one of a new length: it must still be kept, the oldest giving way.
  std::vector<std::pair<void*, std::size_t>> others;
  for (std::size_t k = 0; k < 24; ++k) {
    const std::size_t bytes = (10 + 2 * k) * kMiB;
    others.push_back({allocateLarge(bytes), bytes});
  }
  for (auto& [p, bytes] : others) freeLarge(p, bytes);
  const std::size_t bytes = 7 * kMiB;  // a length none of them has
  leaveMark(bytes, 0x600dfeedu);
  EXPECT_TRUE(holdsMark(bytes, 0x600dfeedu));
}

TEST(LargeAllocator, TheCacheStaysWithinItsBytes) {
  // Two mappings of 300 MB cannot both be kept (512 MB in all): the second freed is.
  const std::size_t big = 300 * kMiB;
  void* a = allocateLarge(big);
  void* b = allocateLarge(big);
  static_cast<std::uint32_t*>(a)[0] = 1;
  static_cast<std::uint32_t*>(b)[0] = 2;
  freeLarge(a, big);
  freeLarge(b, big);
  auto* again = static_cast<std::uint32_t*>(allocateLarge(big));
  EXPECT_EQ(again[0], 2u);
  auto* fresh = static_cast<std::uint32_t*>(allocateLarge(big));
  EXPECT_EQ(fresh[0], 0u);  // a new mapping: the first one was unmapped
  freeLarge(again, big);
  freeLarge(fresh, big);
}

TEST(LargeAllocator, SmallAllocationsComeFromTheHeap) {
  void* p = allocateLarge(1000);
  ASSERT_NE(p, nullptr);
  std::memset(p, 7, 1000);
  freeLarge(p, 1000);
}

}  // namespace
}  // namespace shadelab
