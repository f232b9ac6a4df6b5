#pragma once
// The most memory one mesh or texture may take, checked from its computed size before anything
// is allocated, so an oversized request is refused with its size instead of exhausting memory.
#include <cstdint>
#include <string>

namespace texbench {

struct MemoryBudget {
  std::uint64_t bytes = std::uint64_t{1} << 30;  // 1 GiB: far above the default suite's needs
};

// "1.50 GiB", "12.0 MiB", "512 B".
std::string formatBytes(std::uint64_t bytes);

// A size as a user writes it: a number of bytes, or a number with KiB, MiB, GiB or TiB (K, M, G,
// T and KB.. taken as the same binary units), at least 1 MiB and at most 1 TiB. Throws
// UsageError naming `flag` and the forms it takes.
std::uint64_t parseBytes(const std::string& flag, const std::string& text);

// Throws UsageError "<what> needs <size>, above the <limit> limit; <advice>" when over budget.
void requireWithinBudget(std::uint64_t bytes, const MemoryBudget& budget, const std::string& what,
                         const std::string& advice);

}  // namespace texbench
