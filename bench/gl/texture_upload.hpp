#pragma once
// Textures into GL with explicit internal formats, mipmapped, trilinear, repeating. Images are
// stored top row first; the upload reverses the rows so the top row lands at v = 1 and a
// picture stands upright on a surface whose v runs up.
#include "gl/handles.hpp"
#include "textures/float_image.hpp"
#include "textures/image.hpp"

namespace texbench {

// RGBA8 data into `internal_format` (GL_RGBA8, GL_SRGB8_ALPHA8, ...).
Texture uploadTexture(const Image& image, GLenum internal_format);
// 1 to 4 float channels into `internal_format` (GL_R16, GL_RG8, GL_RG16, GL_R32F, ...). Desktop
// GL converts the floats itself; GL ES takes only the one data type each sized format names
// (unsigned short for R16 and RG16, unsigned byte for R8 and RG8), so with `gles` they are
// converted here first, rounded to nearest as desktop Mesa does.
Texture uploadTexture(const FloatImage& image, GLenum internal_format, bool gles = false);

}  // namespace texbench
