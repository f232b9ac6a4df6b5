#include "core/cpu_placement.hpp"

#include <sched.h>

#include <cstdlib>
#include <string>

#include "core/errors.hpp"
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
