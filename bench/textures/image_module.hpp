#pragma once
// texbench's image module (image_codec.hpp), loaded the first time an image file is read or
// written, and kept for the life of the process: a command that touches no image file never
// maps OpenImageIO or the libraries it brings.
#include <string>
#include <vector>

#include "textures/image_codec.hpp"

namespace texbench {

// The module's file name.
inline constexpr const char* kImageModuleName = "libtexbench_image.so";

// Where the module is looked for, in order: TEXBENCH_IMAGE_MODULE when set (a path: tests, an
// unusual install), beside the running executable (an installed or copied texbench keeps it
// there), then where this build made it (the test executables live in other directories).
std::vector<std::string> imageModuleCandidates();

// The loaded module; the first call loads it (thread-safe). Throws ModuleError, one line naming
// the file, when it is missing, is not a regular file (a FIFO, a directory: refused before the
// loader opens it), does not load, or is of another build (its ABI number).
const TexbenchImageCodec& imageCodec();

// The module loaded now, for a command that will need it later (run --save-images writes its
// first image after the first config's measurement): a missing or broken module is refused
// before any work, one line, exit 1, rather than costing every config. Throws as imageCodec.
void requireImageModule();

}  // namespace texbench
