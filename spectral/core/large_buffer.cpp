#include "large_buffer.h"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace spectral {

void* allocateLargeBuffer(std::size_t bytes) {
  if (bytes < kHugePageBytes) return ::operator new(bytes);
  // Whole huge pages, aligned to one, so that the kernel can back all of it with them.
  const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  void* p = nullptr;
  if (posix_memalign(&p, kHugePageBytes, rounded) != 0) throw std::bad_alloc();
  madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure (no THP) changes nothing
  return p;
}

void releaseLargeBuffer(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePageBytes) ::operator delete(p);
  else std::free(p);
}

}  // namespace spectral
