#pragma once

#include <malloc.h>

namespace spp::util {

// Called once, before the first frame: glibc hands freed heap back to the OS
// after each frame and llvmpipe faults it in again; keeping 512 MiB of it
// made rendering about 3x faster. Process-wide, hence not the pipeline's to
// set: spp's main and the benchmarks that render call it.
inline void tuneAllocatorForFrames() { mallopt(M_TRIM_THRESHOLD, 512 << 20); }

}  // namespace spp::util
