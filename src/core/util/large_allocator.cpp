#include "src/core/util/large_allocator.h"

#include <sys/mman.h>

#include <array>
#include <cstdint>
#include <mutex>

namespace shadelab {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t mappedLength(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// A few freed mappings kept for the next allocation of the same length (a renderer's frame
// after frame, the catalogue's entry after entry), so that they keep their pages instead of
// faulting fresh ones in: at most kCachedMappings of them and kCachedBytes in all. When a
// freed mapping does not fit, the least recently kept ones make room for it: what was freed
// last is what the next frame asks for (an envelope's arrays, freed before the catalogue's
// renders, must not hold every slot while each render's image faults in fresh pages).
constexpr std::size_t kCachedMappings = 16;
constexpr std::size_t kCachedBytes = std::size_t(512) << 20;
struct Kept {
  void* p = nullptr;
  std::size_t length = 0;
  std::uint64_t age = 0;  // when it was kept (a counter)
};
struct Cache {
  std::mutex mutex;
  std::array<Kept, kCachedMappings> entries{};
  std::size_t bytes = 0;
  std::uint64_t clock = 0;
  ~Cache() {
    for (Kept& k : entries)
      if (k.p) munmap(k.p, k.length);
  }
  // Unmaps the oldest kept mapping; false when none is kept.
  bool evictOldest() {
    Kept* oldest = nullptr;
    for (Kept& k : entries)
      if (k.p && (!oldest || k.age < oldest->age)) oldest = &k;
    if (!oldest) return false;
    munmap(oldest->p, oldest->length);
    bytes -= oldest->length;
    *oldest = Kept{};
    return true;
  }
};
Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

void* allocateLarge(std::size_t bytes) {
  if (bytes < kLargeAllocation) return ::operator new(bytes);
  const std::size_t length = mappedLength(bytes);
  if (length < bytes || length + kHugePage < length) throw std::bad_alloc();
  {
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    Kept* newest = nullptr;  // the most recently kept of this length (its pages are warmest)
    for (Kept& k : c.entries)
      if (k.p && k.length == length && (!newest || k.age > newest->age)) newest = &k;
    if (newest) {
      void* p = newest->p;
      *newest = Kept{};
      c.bytes -= length;
      return p;
    }
  }
  // Map one huge page more than needed, then unmap the unaligned head and the tail, leaving
  // `length` bytes aligned to 2 MiB.
  void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1);
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t end = start + length + kHugePage;
  if (end > aligned + length) munmap(reinterpret_cast<void*>(aligned + length), end - (aligned + length));
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, length, MADV_HUGEPAGE);  // advice: ignored where huge pages are off
  return p;
}

void freeLarge(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kLargeAllocation) {
    ::operator delete(p);
    return;
  }
  const std::size_t length = mappedLength(bytes);
  {
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    if (length <= kCachedBytes) {
      auto freeSlot = [&]() -> Kept* {
        for (Kept& k : c.entries)
          if (!k.p) return &k;
        return nullptr;
      };
      while ((c.bytes + length > kCachedBytes || !freeSlot()) && c.evictOldest()) {
      }
      if (Kept* slot = freeSlot(); slot && c.bytes + length <= kCachedBytes) {
        *slot = {p, length, ++c.clock};
        c.bytes += length;
        return;
      }
    }
  }
  munmap(p, length);
}

}  // namespace shadelab
