// Storage for large per-pixel buffers (the film's sums, images): allocations of 2 MiB or more are
// aligned to 2 MiB and marked for transparent huge pages (madvise MADV_HUGEPAGE), so that a
// 1280 × 720 film is touched through a few dozen page faults instead of thousands. On a virtual
// machine every first touch of a 4 KiB page costs a trap; bench/frame_720.sh measured a fifth of
// a 720p frame's CPU time there. Where the kernel has huge pages off, the advice is ignored and
// nothing else changes. Smaller allocations go to operator new as usual.
#pragma once
#include <cstddef>
#include <vector>

namespace spectral {

// The allocation and release behind LargeBufferAllocator (large_buffer.cpp).
void* allocateLargeBuffer(std::size_t bytes);
void releaseLargeBuffer(void* p, std::size_t bytes) noexcept;
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateLargeBuffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { releaseLargeBuffer(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeBufferAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const LargeBufferAllocator<U>&) const noexcept { return false; }
};

template <class T>
using LargeVector = std::vector<T, LargeBufferAllocator<T>>;

}  // namespace spectral
