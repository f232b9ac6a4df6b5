#pragma once
// The tests use the harness's own image differences (textures/image_diff.hpp): the oracles'
// tolerances and the gate's image check are then the same arithmetic.
#include "textures/image_diff.hpp"

namespace texbench::testing {

using texbench::compareImages;
using texbench::differenceImage;
using texbench::ImageDiff;
using texbench::kBackground;

}  // namespace texbench::testing
