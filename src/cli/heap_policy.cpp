#include "cli/heap_policy.hpp"

#include <malloc.h>

namespace helix::cli {

void keep_freed_memory_for_reuse() {
#if defined(M_MMAP_MAX) && defined(M_TRIM_THRESHOLD)
  // Both calls only tune glibc; a libc without them keeps its defaults (no failure to report).
  (void)::mallopt(M_MMAP_MAX, 0);
  (void)::mallopt(M_TRIM_THRESHOLD, -1);  // -1: as large as an int allows — never trim
#endif
}

}  // namespace helix::cli
