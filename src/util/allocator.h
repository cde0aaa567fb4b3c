#pragma once

#include <malloc.h>

namespace spp::util {

// Called once, before the first run or frame. Process-wide, hence not the
// pipeline's to set: spp's main and the benchmarks call it.
//  - Trim threshold: glibc hands freed heap back to the OS after each frame
//    and llvmpipe faults it in again; keeping 512 MiB of it made rendering
//    about 3x faster.
//  - Mmap threshold: setting the trim threshold turns off glibc's adaptive
//    mmap threshold, so every block over 128 KiB (a classification window:
//    50,000 samples, 2.8 MB) was mapped, faulted in page by page and unmapped
//    again, run after run; from the heap the Fig 6 sweep took 1.26 s instead
//    of 1.88 s, its kernel time 0.16 s instead of 0.74 s, with the same bytes
//    out (measured with this threshold alone).
inline void tuneAllocator() {
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest on 64-bit
}

}  // namespace spp::util
