#pragma once
#include <memory>
#include <new>

namespace vislab::util {

// An allocator whose value-less construct() default-initialises: vector::resize(n) of floats or bytes
// then leaves the memory untouched (no memset) for a reader to fill. Large volumes are decoded straight
// into their storage, touching each page once.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  using std::allocator<T>::allocator;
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
