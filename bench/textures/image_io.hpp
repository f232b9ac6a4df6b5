#pragma once
// Image files through OpenImageIO; the format follows the file name's extension.
#include <string>

#include "textures/image.hpp"

namespace texbench {

// Writes atomically (a temporary beside the target, then a rename), so a failed or interrupted
// write never leaves a half-written file. Throws UsageError naming the path on failure.
void writeImage(const Image& image, const std::string& path);

// Reads any format OpenImageIO knows into RGBA8 (missing channels filled: grey to RGB, alpha
// 255). Throws UsageError naming the path when it is missing, unreadable or corrupt.
Image readImage(const std::string& path);

}  // namespace texbench
