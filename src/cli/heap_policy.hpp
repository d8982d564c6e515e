#pragma once
/// The process-wide heap policy of the helixscan executable (and of the benchmarks that time it).

namespace helix::cli {

/// Keeps freed heap memory in the process for the next allocation instead of handing it back to
/// the kernel. Every processing stage allocates arrays the size of the grid and frees them again
/// (masks, union-finds, normals, output clouds). glibc serves blocks above 32 MiB (its largest
/// mmap threshold: a 10 M-sample grid's channels are 40–80 MB) with a fresh mmap each time and
/// unmaps them on free, so each stage paid the page faults again, and page faults on this kind
/// of virtual machine cost microseconds each: the cost per sample grew from 1 M to 10 M samples
/// (bench_process, ns per stage per sample). With mmap off and no trimming, the heap grows to its
/// peak once and is reused. Peak memory is unchanged in kind (bench_process measures it); the
/// memory stays with the process until it exits, which is what a one-scan command and the server
/// (which keeps its last grids anyway) want. No effect under AddressSanitizer (its own allocator).
void keep_freed_memory_for_reuse();

}  // namespace helix::cli
