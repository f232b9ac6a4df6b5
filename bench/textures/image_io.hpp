#pragma once
// Image files through OpenImageIO (PNG, JPEG, TGA, EXR and the rest it knows); the format
// follows the file name's extension. OpenImageIO is reached through texbench's image module,
// loaded on the first call (image_module.hpp): a missing or broken module is a ModuleError.
#include <functional>
#include <string>

#include "textures/float_image.hpp"
#include "textures/image.hpp"

namespace texbench {

// Writes atomically (a temporary beside the target, then a rename), so a failed or interrupted
// write never leaves a half-written file. Throws UsageError naming the path on failure.
void writeImage(const Image& image, const std::string& path);
// Floats: stored as half floats in EXR, as 16-bit integers in PNG (values clamped to [0, 1]).
void writeImage(const FloatImage& image, const std::string& path);

// Reads any format OpenImageIO knows into RGBA8 (grey to RGB, alpha 255 where missing).
// Throws UsageError naming the path when it is missing, unreadable or corrupt.
Image readImage(const std::string& path);

// Reads into floats with the file's own channels (8- and 16-bit files map to [0, 1]).
// `check_header(width, height, channels)` runs before any pixel is read and may throw, so
// that an image too large is refused before it is allocated.
FloatImage readFloatImage(const std::string& path,
                          const std::function<void(int, int, int)>& check_header = nullptr);

}  // namespace texbench
