#include "gl/texture_upload.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace texbench {
namespace {

template <typename T>
std::vector<T> rowsReversed(const T* data, int width, int height, int per_texel) {
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(per_texel);
  std::vector<T> out(row * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    std::memcpy(&out[static_cast<std::size_t>(height - 1 - y) * row],
                data + static_cast<std::size_t>(y) * row, row * sizeof(T));
  }
  return out;
}

// Floats as unsigned normalised integers of T, clamped to [0, 1] and rounded to nearest.
template <typename T>
std::vector<T> unorm(const std::vector<float>& values) {
  constexpr float kMax = static_cast<float>(std::numeric_limits<T>::max());
  std::vector<T> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    out[i] = static_cast<T>(std::lround(std::clamp(values[i], 0.0f, 1.0f) * kMax));
  return out;
}

Texture upload(GLenum internal_format, int width, int height, GLenum format, GLenum type,
               const void* pixels) {
  Texture tex = createTexture();
  glBindTexture(GL_TEXTURE_2D, tex.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, format, type, pixels);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

}  // namespace

Texture uploadTexture(const Image& image, GLenum internal_format) {
  const auto rows = rowsReversed(image.rgba.data(), image.width, image.height, 4);
  return upload(internal_format, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
}

Texture uploadTexture(const FloatImage& image, GLenum internal_format, bool gles) {
  static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  const GLenum format = kFormats[image.channels - 1];
  const auto rows = rowsReversed(image.data.data(), image.width, image.height, image.channels);
  const bool shorts = internal_format == GL_R16 || internal_format == GL_RG16 || internal_format == GL_RGB16 ||
                      internal_format == GL_RGBA16;
  const bool bytes = internal_format == GL_R8 || internal_format == GL_RG8 || internal_format == GL_RGB8 ||
                     internal_format == GL_RGBA8;
  if (gles && shorts) {
    const auto data = unorm<std::uint16_t>(rows);
    return upload(internal_format, image.width, image.height, format, GL_UNSIGNED_SHORT, data.data());
  }
  if (gles && bytes) {
    const auto data = unorm<std::uint8_t>(rows);
    return upload(internal_format, image.width, image.height, format, GL_UNSIGNED_BYTE, data.data());
  }
  return upload(internal_format, image.width, image.height, format, GL_FLOAT, rows.data());
}

}  // namespace texbench
