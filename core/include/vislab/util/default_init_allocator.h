#pragma once
#include <sys/mman.h>

#include <cstdint>
#include <memory>
#include <new>

namespace vislab::util {

// Asks for transparent huge pages over the whole 2 MiB pages of a large block (>= 8 MiB), so filling it takes
// 512x fewer page faults (a 512^3 volume: 256 instead of 131072 faults and page clears).
inline void adviseHugePages(void* p, size_t bytes) {
  constexpr uintptr_t kPage = uintptr_t{2} << 20;
  if (bytes < (size_t{8} << 20)) return;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (e > a) ::madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);
}

// An allocator whose value-less construct() default-initialises: vector::resize(n) of floats or bytes
// then leaves the memory untouched (no memset) for a reader to fill. Large volumes are decoded straight
// into their storage, touching each page once; large blocks get huge pages (adviseHugePages).
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  using std::allocator<T>::allocator;
  T* allocate(size_t n) {
    T* p = std::allocator<T>::allocate(n);
    adviseHugePages(p, n * sizeof(T));
    return p;
  }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace vislab::util
