#pragma once
// An allocator whose blocks start on a cache line, for arrays cut into
// per-particle records of whole lines (a record read at random then costs
// the lines it needs, not one more where it straddles a boundary). Blocks of
// 2 MiB and more start on a 2 MiB boundary and are offered to the kernel for
// huge pages: an event reads random places of arrays of many megabytes, and
// with 4 KiB pages most such reads would miss the TLB too.
#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace granular {

constexpr std::size_t kCacheLine = 64;
constexpr std::size_t kHugePage = std::size_t{2} << 20;

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  static std::size_t alignment(std::size_t bytes) { return bytes >= kHugePage ? kHugePage : kCacheLine; }
  static std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T), align = alignment(bytes);
    if (align == kCacheLine) return static_cast<T*>(::operator new (bytes, std::align_val_t{kCacheLine}));
    void* p = ::operator new (rounded(bytes), std::align_val_t{kHugePage});
    madvise(p, rounded(bytes), MADV_HUGEPAGE);  // a hint: without it, the same memory in small pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) { ::operator delete (p, std::align_val_t{alignment(n * sizeof(T))}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

// A vector of per-particle records in such blocks.
template <class T>
using ParticleArray = std::vector<T, CacheLineAllocator<T>>;

}  // namespace granular
