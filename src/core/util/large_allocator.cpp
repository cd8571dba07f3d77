#include "src/core/util/large_allocator.h"

#include <sys/mman.h>

#include <cstdint>

namespace shadelab {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t mappedLength(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* allocateLarge(std::size_t bytes) {
  if (bytes < kLargeAllocation) return ::operator new(bytes);
  const std::size_t length = mappedLength(bytes);
  if (length < bytes || length + kHugePage < length) throw std::bad_alloc();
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
  munmap(p, mappedLength(bytes));
}

}  // namespace shadelab
