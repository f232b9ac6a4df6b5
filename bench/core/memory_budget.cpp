#include "core/memory_budget.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace texbench {

std::string formatBytes(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  if (u == 0)
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(buf, sizeof buf, v < 10 ? "%.2f %s" : "%.1f %s", v, units[u]);
  return buf;
}

void requireWithinBudget(std::uint64_t bytes, const MemoryBudget& budget, const std::string& what,
                         const std::string& advice) {
  if (bytes <= budget.bytes) return;
  throw UsageError(what + " needs " + formatBytes(bytes) + ", above the " + formatBytes(budget.bytes) +
                   " limit; " + advice);
}

}  // namespace texbench
