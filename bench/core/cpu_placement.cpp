#include "core/cpu_placement.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/errors.hpp"
#include "core/machine_load.hpp"
#include "core/parse.hpp"

namespace texbench {
namespace {

int cpuNumber(std::string_view flag, std::string_view list, std::string_view item) {
  const double v = parseNumber(std::string(flag), std::string(item));
  if (v < 0 || v >= CPU_SETSIZE || v != static_cast<int>(v))
    throw UsageError(std::string(flag) + " " + quoteValue(std::string(list), 60) + ": '" + std::string(item) +
                     "' is not a CPU number (0 to " + std::to_string(CPU_SETSIZE - 1) + ")");
  return static_cast<int>(v);
}

}  // namespace

std::vector<int> parseCpuList(std::string_view flag, std::string_view text) {
  std::vector<int> cpus;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string_view item = text.substr(pos, comma - pos);
    const std::size_t dash = item.find('-');
    const int first = cpuNumber(flag, text, item.substr(0, dash));
    const int last = dash == std::string_view::npos ? first : cpuNumber(flag, text, item.substr(dash + 1));
    if (last < first || (!cpus.empty() && first <= cpus.back()))
      throw UsageError(std::string(flag) + " " + quoteValue(std::string(text), 60) +
                       ": CPUs in ascending order without repeats, e.g. 0-1,3");
    for (int c = first; c <= last; ++c) cpus.push_back(c);
    pos = comma + 1;
  }
  return cpus;
}

std::optional<Placement> choosePlacement(const std::vector<int>& allowed, const std::map<int, double>& busy,
                                         double other_cpu) {
  if (other_cpu < kBusyOtherCpu || allowed.size() < 2) return std::nullopt;
  const int taken = static_cast<int>(std::ceil(other_cpu - kBusyOtherCpu));
  const int keep = std::max(1, static_cast<int>(allowed.size()) - std::max(taken, 1));
  std::vector<int> order = allowed;
  const auto share = [&](int cpu) {
    const auto it = busy.find(cpu);
    return it == busy.end() ? 0.0 : it->second;
  };
  // The least busy first; among equals the lower number (stable over the ascending list).
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return share(a) < share(b); });
  Placement p;
  p.cpus.assign(order.begin(), order.begin() + keep);
  std::sort(p.cpus.begin(), p.cpus.end());
  p.lp_threads = keep == 1 ? 0 : keep;
  return p;
}

DuetCpus chooseDuetCpus(const std::vector<int>& allowed, const std::map<int, double>& busy, double other_cpu) {
  DuetCpus d;
  if (allowed.size() < 2) {
    d.refused = "it needs two CPUs and this process may use " +
                (allowed.empty() ? std::string("none it can name") : "one (CPU " + cpuListText(allowed) + ")");
    return d;
  }
  const auto share = [&](int cpu) {
    const auto it = busy.find(cpu);
    return it == busy.end() ? 0.0 : it->second;
  };
  std::vector<int> order = allowed;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return share(a) < share(b); });
  std::vector<int> two(order.begin(), order.begin() + 2);
  std::sort(two.begin(), two.end());
  const double taken = busy.empty() ? other_cpu : share(two[0]) + share(two[1]);
  if (other_cpu >= 0 && taken >= kBusyOtherCpu) {
    char seen[32];
    std::snprintf(seen, sizeof seen, "%.2f", taken);
    d.refused = "other processes took " + std::string(seen) + " cores of CPUs " + cpuListText(two) +
                " before the first config, and the two sides would share them";
    return d;
  }
  d.cpus = two;
  return d;
}

std::vector<int> allowedCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

std::string cpuListText(const std::vector<int>& cpus) {
  std::string out;
  for (std::size_t i = 0; i < cpus.size();) {
    std::size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(cpus[i]) + (j > i ? "-" + std::to_string(cpus[j]) : "");
    i = j + 1;
  }
  return out;
}

void pinToCpus(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    throw EnvironmentError("--cpus: the kernel refused the CPU list (a CPU this machine lacks or may not use; "
                           "see nproc and taskset -p $$)");
}

void setRasteriserThreads(int threads) { setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1); }

}  // namespace texbench
