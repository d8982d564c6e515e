#include "cli/heap_policy.hpp"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "core/huge_pages.hpp"

namespace helix::cli {

namespace {

// How much of the heap is advised as huge pages up front: the peak of a 10 M-sample process is
// ~0.7 GB. Virtual until touched, so it costs no memory; beyond it pages are small again.
constexpr std::size_t kHugeHeapBytes = std::size_t{1} << 30;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kOwnAllocator = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kOwnAllocator = true;
#else
constexpr bool kOwnAllocator = false;
#endif
#else
constexpr bool kOwnAllocator = false;
#endif

// Grows the heap once, advises huge pages over the new part and frees it again: with mmap off
// and no trimming, every later block comes from this range, so a fresh process faults its
// stages' arrays in by 2 MiB instead of 4 KiB (the masks, union-finds, meshes and normals of a
// scan are tens of MB of small allocations that the grid's own huge-page allocator does not
// see). Where the heap cannot grow this far, nothing is reserved.
void advise_huge_heap() {
  const long ram_pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (ram_pages <= 0 || page <= 0) return;
  const auto ram = static_cast<std::size_t>(ram_pages) * static_cast<std::size_t>(page);
  const std::size_t bytes = std::min(kHugeHeapBytes, ram / 4);
  void* block = std::malloc(bytes);
  if (!block) return;
  advise_huge_pages(block, bytes);
  std::free(block);
}

}  // namespace

void keep_freed_memory_for_reuse() {
#if defined(M_MMAP_MAX) && defined(M_TRIM_THRESHOLD)
  // Both calls only tune glibc; a libc without them keeps its defaults (no failure to report).
  (void)::mallopt(M_MMAP_MAX, 0);
  (void)::mallopt(M_TRIM_THRESHOLD, -1);  // -1: as large as an int allows — never trim
  if (!kOwnAllocator) advise_huge_heap();
#endif
}

}  // namespace helix::cli
