// Memory for large arrays (an envelope's candidates, a frame's samples), backed by transparent
// huge pages where the kernel offers them.
//
// Why: first touching fresh memory costs a page fault per 4 KiB page, and on the virtual
// machines this project runs on that is about 3 ms per megabyte, more than the work done in it
// (a 1024x1024 envelope touches some 40 MB). A 2 MiB-aligned mapping advised with
// MADV_HUGEPAGE faults once per 2 MiB instead (measured: 64 MB in ~5 ms instead of ~200 ms).
// Where transparent huge pages are off ("never"), the advice is ignored and this is an
// ordinary mapping.
//
// allocateLarge(bytes): at least kLargeAllocation bytes come from their own mapping (2 MiB
// aligned, its length rounded up to 2 MiB); smaller ones from operator new.
// freeLarge(p, bytes) with the same size returns either. LargeAllocator<T> does the same for
// std::vector; LargeBlock<T> is a fixed array of an implicit-lifetime type (trivially copyable,
// trivially destructible) left uninitialised, for arrays whose every element used is written
// before it is read. Throws std::bad_alloc when the system has no memory to give.
//
// A freed mapping is kept for the next allocation of the same length (up to 16 of them and
// 512 MB in all; the least recently kept make room for a newer one), so that frame after
// frame reuses its pages, as the heap would. Such memory holds what
// it last held (LargeAllocator's users initialise what they use; LargeBlock says so).
//
// What this does not do: promise huge pages (the kernel decides), or return kept mappings
// before the process ends.
#pragma once

#include <algorithm>
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace shadelab {

inline constexpr std::size_t kLargeAllocation = std::size_t(1) << 20;

void* allocateLarge(std::size_t bytes);
void freeLarge(void* p, std::size_t bytes) noexcept;

template <typename T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocateLarge(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { freeLarge(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
class LargeBlock {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  LargeBlock() = default;
  explicit LargeBlock(std::size_t n) : n_(n), p_(static_cast<T*>(allocateLarge(bytes(n)))) {}
  ~LargeBlock() {
    if (p_) freeLarge(p_, bytes(n_));
  }
  LargeBlock(LargeBlock&& o) noexcept : n_(std::exchange(o.n_, 0)), p_(std::exchange(o.p_, nullptr)) {}
  LargeBlock& operator=(LargeBlock&& o) noexcept {
    std::swap(n_, o.n_);
    std::swap(p_, o.p_);
    return *this;
  }
  LargeBlock(const LargeBlock&) = delete;
  LargeBlock& operator=(const LargeBlock&) = delete;
  std::size_t size() const { return n_; }
  T* data() const { return p_; }
  T& operator[](std::size_t i) const { return p_[i]; }

 private:
  static std::size_t bytes(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return std::max<std::size_t>(n, 1) * sizeof(T);
  }
  std::size_t n_ = 0;
  T* p_ = nullptr;
};

}  // namespace shadelab
