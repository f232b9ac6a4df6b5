#pragma once
// Relaxed cone maps kept on disk between the processes of one measurement: a cone map costs
// 1.4 s of setup on this project's 2-core machine (3 s pinned to one core), which every launch
// of `texbench ab` (each side, each repetition) and of `texbench run --repetitions` paid again
// for the same texture. The parent names a directory of its own for each executable it starts,
// so a map is only ever reused by the build that computed it.
#include <string>

#include "textures/float_image.hpp"

namespace texbench {

// The cone map of `height` (relaxedConeMap's), read from `dir` when an earlier process stored
// it there, else computed and stored (written whole or not at all). A file that does not hold
// what its name promises (cut short, another format) is computed again and replaced. Throws
// WriteError naming the file when it cannot be stored.
FloatImage cachedConeMap(const FloatImage& height, const std::string& dir);

// The file `cachedConeMap` keeps `height`'s map in: named by a hash of the height field's
// texels and of the format, so another texture never matches.
std::string coneMapCachePath(const FloatImage& height, const std::string& dir);

}  // namespace texbench
