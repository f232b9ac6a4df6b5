#pragma once
// How the C library's allocator is set for the whole process, before any driver loads.
//
// llvmpipe allocates and frees buffers of several megabytes every frame (the draw module's
// vertex outputs, the rasteriser's scene bins). glibc gives freed memory back to the kernel
// when the top of the heap exceeds its trim threshold, or unmaps a chunk above its mmap
// threshold, and both thresholds move with what the process allocated and freed before
// (glibc's dynamic threshold). So whether every frame page-faults its buffers back in depended
// on which configs the process had drawn earlier: phong on the tess-256 plane drew in 88 ms
// alone in a process (384,111 minor faults, 1.89 s of system time in 4.7 s) and in 20.5 ms
// after gouraud on the same mesh (docs/timing.md, "Order effects"). With both thresholds fixed
// high, every config keeps its buffers from frame to frame whatever ran before: 20.3 to 21.0 ms
// either way.
#include <cstddef>

namespace texbench {

struct AllocatorSettings {
  std::size_t mmap_threshold = 0;  // bytes; chunks above it are mapped and unmapped on their own
  std::size_t trim_threshold = 0;  // bytes of free heap top kept before giving any back
  bool applied = false;            // false where the C library refused (the defaults stay)
};

// Fixes both thresholds (32 MiB, the largest glibc takes, and 1 GiB). Idempotent.
AllocatorSettings keepFreedMemory();

}  // namespace texbench
