#include "core/allocator.hpp"

#include <malloc.h>

namespace texbench {

AllocatorSettings keepFreedMemory() {
  AllocatorSettings s;
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's allocator replaces glibc's: there is nothing of glibc's to set, and
  // LeakSanitizer's exit-time scan crashed in its tracer thread after glibc's arena was set up
  // beside it (texbench info on llvmpipe's 4.5 context, in the sanitizer build only).
  return s;
#endif
  s.mmap_threshold = std::size_t{32} << 20;  // glibc's ceiling for M_MMAP_THRESHOLD on 64-bit
  s.trim_threshold = std::size_t{1} << 30;
  // Setting either disables glibc's dynamic adjustment of both, which is the point.
  s.applied = mallopt(M_MMAP_THRESHOLD, static_cast<int>(s.mmap_threshold)) == 1 &&
              mallopt(M_TRIM_THRESHOLD, static_cast<int>(s.trim_threshold)) == 1;
  return s;
}

}  // namespace texbench
