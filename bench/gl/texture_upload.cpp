#include "gl/texture_upload.hpp"

#include <cstring>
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

Texture uploadTexture(const FloatImage& image, GLenum internal_format) {
  static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  const auto rows = rowsReversed(image.data.data(), image.width, image.height, image.channels);
  return upload(internal_format, image.width, image.height, kFormats[image.channels - 1], GL_FLOAT,
                rows.data());
}

}  // namespace texbench
