#pragma once
// Statistics over samples as pure free functions (no GL, no clock).
#include <span>

namespace texbench {

// The median; the mean of the middle two for an even count. Throws std::invalid_argument on
// an empty span.
double median(std::span<const double> samples);

}  // namespace texbench
