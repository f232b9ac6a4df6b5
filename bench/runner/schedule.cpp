#include "runner/schedule.hpp"

namespace texbench {

std::vector<std::vector<std::size_t>> planChunks(const std::vector<std::uint64_t>& unit_bytes, std::uint64_t budget) {
  std::vector<std::vector<std::size_t>> chunks;
  std::uint64_t held = 0;
  for (std::size_t u = 0; u < unit_bytes.size(); ++u) {
    if (chunks.empty() || (!chunks.back().empty() && held + unit_bytes[u] > budget)) {
      chunks.emplace_back();
      held = 0;
    }
    chunks.back().push_back(u);
    held += unit_bytes[u];
  }
  return chunks;
}

}  // namespace texbench
