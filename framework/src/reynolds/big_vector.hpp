// Vectors for the solver's large arrays, backed by transparent huge pages where the
// kernel offers them (madvise mode). On 513 x 513 grids the working set (~150 MB) is
// streamed every Krylov iteration: with 4 KB pages the TLB misses and the first-touch
// page faults (slow in virtual machines) cost ~20% of a solve (measured: a cold femto
// solve 1.26 s -> 0.97 s with huge pages).
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace hdisim::reynolds {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  static constexpr std::size_t kHuge = std::size_t(2) << 20;

  // Through operator new (aligned for the large ones), so allocation counters and
  // replacements see these arrays too.
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) return static_cast<T*>(::operator new(bytes));
    // Whole huge pages, so the tail is not shared with other data.
    void* p = ::operator new(rounded(bytes), std::align_val_t{kHuge});
    madvise(p, rounded(bytes), MADV_HUGEPAGE);  // advice only: failure is harmless
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge)
      ::operator delete(p);
    else
      ::operator delete(p, std::align_val_t{kHuge});
  }
  static std::size_t rounded(std::size_t bytes) { return (bytes + kHuge - 1) / kHuge * kHuge; }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

// v resized to n unless it has that size already: work arrays kept between solves.
template <class V>
void fit(V& v, std::size_t n) {
  if (v.size() != n) v.resize(n);
}

}  // namespace hdisim::reynolds
