#pragma once
// Where a run's threads may run: the CPUs (affinity, inherited by every thread and child made
// after it) and how many rasteriser threads llvmpipe starts (LP_NUM_THREADS, read when the
// driver loads). On a shared machine pinning both keeps a config's frames from moving with
// whatever else takes a core (docs/timing.md, "Busy machines").
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace texbench {

// "0", "0,2", "0-3", "0-1,3": ascending CPU numbers without repeats; throws UsageError naming
// `flag` on anything else.
std::vector<int> parseCpuList(std::string_view flag, std::string_view text);

// --cpus auto (run's and ab's default): where the look before the first config (lookAtLoad)
// saw other processes take kBusyOtherCpu cores or more, the run keeps to the CPUs they leave:
// as many as the machine has less the cores they took (rounded up from a quarter past a whole
// one: 0.3 and 1.2 take one, 1.3 two), at least one, the least busy of the look; llvmpipe then
// draws with as many threads as CPUs kept, in the calling thread where one is kept. Beside one
// spinning core on two, that is texbench on one core and the spinner left the other: issue 29
// saw unpinned runs of a paired ratio spread by up to 16.9% and pinned ones by 2.1% at most
// (docs/timing.md, "Busy machines", has both and this default's figures). None where the
// machine is quiet, the look failed, or there is one CPU to use.
struct Placement {
  std::vector<int> cpus;
  int lp_threads = 0;
};
std::optional<Placement> choosePlacement(const std::vector<int>& allowed, const std::map<int, double>& busy,
                                         double other_cpu);

// texbench ab --duet: the two CPUs its sides draw on at the same time, one each, or why they
// cannot. It needs two CPUs from `allowed` with nothing else on them: the two least busy of the
// look before the first config (`busy`, each CPU's share taken by other processes; among equals
// the lower number), refused where they took kBusyOtherCpu cores or more between them (or the
// machine's `other_cpu` where the look has no CPU's figures). A look that failed (other_cpu < 0)
// refuses nothing.
struct DuetCpus {
  std::vector<int> cpus;  // two, ascending; empty when refused
  std::string refused;    // why not, a clause: "it needs two CPUs and this process may use one (CPU 0)"
};
DuetCpus chooseDuetCpus(const std::vector<int>& allowed, const std::map<int, double>& busy, double other_cpu);

// The CPUs this process may run on now (sched_getaffinity), ascending.
std::vector<int> allowedCpus();

// "0", "0-1,3": a CPU list as --cpus takes it.
std::string cpuListText(const std::vector<int>& cpus);

// Restricts this process (and what it starts later) to `cpus`; throws EnvironmentError when
// the kernel refuses (a CPU this machine does not have or may not use).
void pinToCpus(const std::vector<int>& cpus);

// Sets LP_NUM_THREADS for the driver loaded after it (0: llvmpipe rasterises in the calling
// thread).
void setRasteriserThreads(int threads);

}  // namespace texbench
