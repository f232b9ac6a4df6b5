#include "gate/sequential.hpp"

#include <algorithm>
#include <stdexcept>

namespace texbench {

std::vector<int> lookSchedule(int least, int most) {
  if (least < 2 || most < least) throw std::invalid_argument("looks need 2 <= least <= most");
  std::vector<int> looks;
  // Half as many again each look: a unit still open after the first pairs of every unit (most of
  // the quick suite's budget) gets the next few pairs where the budget has room for them, not
  // only a doubling it may not.
  for (int n = least; n < most; n = (3 * n + 1) / 2) looks.push_back(n);
  looks.push_back(most);
  return looks;
}

Standing standing(const RatioEstimate& corrected, const RatioEstimate& plain, double threshold, double p_bound) {
  if ((corrected.low > 1 + threshold || corrected.high < 1 - threshold) && twoSidedP(corrected) <= p_bound)
    return Standing::past;
  if (plain.low > 1 - threshold && plain.high < 1 + threshold) return Standing::within;
  return Standing::open;
}

int nextLook(std::span<const int> looks, int pairs) {
  const auto it = std::upper_bound(looks.begin(), looks.end(), pairs);
  return it == looks.end() ? 0 : *it;
}

bool isLook(std::span<const int> looks, int pairs) { return std::binary_search(looks.begin(), looks.end(), pairs); }

}  // namespace texbench
