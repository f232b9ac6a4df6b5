#pragma once
// Where a run's threads may run: the CPUs (affinity, inherited by every thread and child made
// after it) and how many rasteriser threads llvmpipe starts (LP_NUM_THREADS, read when the
// driver loads). On a shared machine pinning both keeps a config's frames from moving with
// whatever else takes a core (docs/timing.md, "Busy machines").
#include <string_view>
#include <vector>

namespace texbench {

// "0", "0,2", "0-3", "0-1,3": ascending CPU numbers without repeats; throws UsageError naming
// `flag` on anything else.
std::vector<int> parseCpuList(std::string_view flag, std::string_view text);

// Restricts this process (and what it starts later) to `cpus`; throws EnvironmentError when
// the kernel refuses (a CPU this machine does not have or may not use).
void pinToCpus(const std::vector<int>& cpus);

// Sets LP_NUM_THREADS for the driver loaded after it (0: llvmpipe rasterises in the calling
// thread).
void setRasteriserThreads(int threads);

}  // namespace texbench
