#pragma once
/// Transparent huge pages for big arrays (grid channels, sample buffers). On a virtual machine a
/// 4 KiB page fault costs microseconds: first-touching a 40 MB channel took longer than
/// preprocessing it (bench_preprocess), and filling 1 M samples took 116 ms with 4 KiB faults
/// against 12 ms with huge pages (bench_thesis_text). The advice changes no semantics; where THP
/// is off or "always" it is a no-op.

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace helix {

/// Advises huge pages for [data, data + bytes) when it is big enough to matter (≥ 4 MiB), e.g. a
/// std::vector's fresh reservation before it is filled.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(MADV_HUGEPAGE)
  constexpr std::size_t kMinBytes = std::size_t{4} << 20;  // below this, not worth a syscall
  constexpr std::uintptr_t kPage = 4096;
  if (bytes < kMinBytes || data == nullptr) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
  // Failure (EINVAL on kernels without THP) only loses the speed-up.
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// An allocator whose blocks of 4 MiB and more are 2 MiB-aligned (so whole huge pages fit) and
/// advised as huge pages.
template <class T>
struct LargeAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kThresholdBytes = std::size_t{4} << 20;

  LargeAllocator() noexcept = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThresholdBytes) return std::allocator<T>{}.allocate(n);
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    advise_huge_pages(p, rounded);
    return static_cast<T*>(p);
  }

  /// What a vector makes without a value (LargeVector<T>(n), resize(n)) is default-initialised:
  /// plain numbers are left as they are, for the first user to fill (in parallel, or by its
  /// decoding) instead of zeroing every byte first.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    std::construct_at(p, std::forward<Args>(args)...);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kThresholdBytes) {
      std::allocator<T>{}.deallocate(p, n);
      return;
    }
    std::free(p);
  }

  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose big buffers come in huge pages.
template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace helix
