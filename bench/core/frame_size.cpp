#include "core/frame_size.hpp"

#include <string>

#include "core/errors.hpp"
#include "core/parse.hpp"

namespace texbench {

std::pair<int, int> parseFrameSize(std::string_view text) {
  const auto [w, h] = parseSize(text);
  if (w > kMaxFrameSide || h > kMaxFrameSide)
    throw UsageError("--size " + quoteValue(text) + " is above " + std::to_string(kMaxFrameSide) +
                     " pixels a side, more than any driver draws (Mesa's allow 16384 at most); give a smaller frame");
  return {w, h};
}

}  // namespace texbench
