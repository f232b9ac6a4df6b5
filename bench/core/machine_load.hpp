#pragma once
// How busy the machine was while a config was measured. On a shared machine another process
// that takes a core takes it from llvmpipe's rasteriser threads too, and frame times move with
// it; recording it per config lets a reader (and the run's own warning) tell a slow config
// from a crowded one. Linux's /proc; unknown (-1) where it cannot be read.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace texbench {

struct MachineLoad {
  double load_avg = -1;   // the 1-minute load average when the measuring ended
  double other_cpu = -1;  // cores' worth of CPU time other processes took while it was measured
  // The same on the CPUs this process may run on (its affinity): what took time from its own
  // threads. A run pinned away from a busy neighbour has other_cpu near 1 and this near 0.
  double other_cpu_own = -1;
};

// Other processes count as busy at or above this many cores (a quarter of one).
inline constexpr double kBusyOtherCpu = 0.25;

// Whether a config was measured busy: by the load on its own CPUs where that is known (a run
// pinned away from the load was not disturbed by it), by the machine's otherwise (runs written
// before other_cpu_own; -1 is unknown, never busy).
inline bool measuredBusy(double other_cpu, double other_cpu_own) {
  return (other_cpu_own >= 0 ? other_cpu_own : other_cpu) >= kBusyOtherCpu;
}
inline double busyFigure(double other_cpu, double other_cpu_own) {
  return other_cpu_own >= 0 ? other_cpu_own : other_cpu;
}

// The aggregate "cpu" line of /proc/stat in clock ticks: busy (user, nice, system, irq,
// softirq, steal; guest time is already inside user) and everything (idle and iowait added).
struct CpuTicks {
  std::uint64_t busy = 0, total = 0;
};
std::optional<CpuTicks> parseProcStat(std::string_view text);
// Each "cpuN" line of /proc/stat, by N (lines that do not parse are left out).
std::map<int, CpuTicks> parseProcStatCpus(std::string_view text);
// The first field of /proc/loadavg.
std::optional<double> parseLoadAvg(std::string_view text);

// Other processes' share of the machine over an interval: all CPUs' busy seconds less this
// process's own (every thread's), per second of wall time; never below 0 (the kernel's tick
// accounting and rusage disagree by a tick or two).
double otherCpu(double machine_busy_s, double own_cpu_s, double wall_s);

// A look at the machine before anything is measured (this process asleep for `seconds`): the
// cores other processes took, and each CPU's busy share (0..1) of the look. other_cpu is -1
// where /proc/stat cannot be read.
struct LoadLook {
  double other_cpu = -1;
  std::map<int, double> busy;
};
LoadLook lookAtLoad(double seconds);

// Configs measured while other processes took kBusyOtherCpu cores or more of the CPUs they ran
// on (measuredBusy), and the worst.
struct BusyTally {
  int busy = 0;
  double worst = 0;
  void add(double other_cpu, double other_cpu_own);
  // The one-line warning a run prints when any config was measured busy; "" when none was.
  std::string warning(int configs) const;
};

// Brackets the intervals a config was measured in: begin() and end() around each (one for a
// run alone; one per turn with texbench ab, whose other side is expected to run between them).
// `own_cpus`: the CPUs this process may run on (allowedCpus()), whose load is other_cpu_own.
class LoadMeter {
 public:
  explicit LoadMeter(std::vector<int> own_cpus) : own_cpus_(std::move(own_cpus)) {}
  void begin();
  void end();
  MachineLoad result() const;

 private:
  struct Reading {
    std::optional<CpuTicks> ticks;
    std::optional<std::uint64_t> own_cpus_busy;  // busy ticks of own_cpus_, summed
    double own_s = 0, wall_s = 0;
  };
  Reading read() const;
  std::vector<int> own_cpus_;
  Reading start_;
  double busy_s_ = 0, own_cpus_busy_s_ = 0, own_s_ = 0, wall_s_ = 0;
  bool known_ = true, own_known_ = true;
};

}  // namespace texbench
