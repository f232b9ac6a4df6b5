#pragma once
// The run-wide interleave's schedule, pure: which units are prepared and measured together
// (chunks under the memory budget) and each round's order.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "timing/statistics.hpp"

namespace texbench {

// Consecutive units (in suite order) packed into the largest chunks whose prepared bytes stay
// within `budget`; a unit that alone exceeds it is a chunk of its own (it must be measured
// somehow, and alone is the least it can hold). Returns each chunk's unit indices.
std::vector<std::vector<std::size_t>> planChunks(const std::vector<std::uint64_t>& unit_bytes, std::uint64_t budget);

// A round's order: Fisher-Yates with the seeded generator, in place, so the same seed gives the
// same orders on every platform (both sides of texbench ab share it, so their turns line up).
template <class T>
void shuffleRound(std::span<T> items, SplitMix64& rng) {
  for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[rng.below(i)]);
}

}  // namespace texbench
