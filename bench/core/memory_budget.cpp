#include "core/memory_budget.hpp"

#include <cctype>
#include <cstdio>
#include <stdexcept>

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

std::uint64_t parseBytes(const std::string& flag, const std::string& text) {
  const std::string usage = flag + " '" + text + "': give a size such as 512MiB, 2GiB or a number of bytes (1 MiB to 1 TiB)";
  std::size_t end = 0;
  while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
  if (end == 0) throw UsageError(usage);
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(text.substr(0, end), &used);
    if (used != end) throw UsageError(usage);
  } catch (const std::logic_error&) {
    throw UsageError(usage);
  }
  std::string unit = text.substr(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  else throw UsageError(usage);
  const double bytes = v * scale;
  if (!(bytes >= 1024.0 * 1024 && bytes <= 1024.0 * 1024 * 1024 * 1024)) throw UsageError(usage);
  return static_cast<std::uint64_t>(bytes);
}

void requireWithinBudget(std::uint64_t bytes, const MemoryBudget& budget, const std::string& what,
                         const std::string& advice) {
  if (bytes <= budget.bytes) return;
  throw UsageError(what + " needs " + formatBytes(bytes) + ", above the " + formatBytes(budget.bytes) +
                   " limit; " + advice);
}

}  // namespace texbench
