#include "textures/derived_maps.hpp"

#include <algorithm>
#include <cmath>

namespace texbench {

FloatImage normalsFromHeight(const FloatImage& height, float scale) {
  FloatImage n(height.width, height.height, 3);
  // Central differences over two texels: dh/du = (h[x+1] - h[x-1]) * width / 2.
  const float ku = scale * static_cast<float>(height.width) / 2.0f;
  const float kv = scale * static_cast<float>(height.height) / 2.0f;
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      const float du = (height.wrapped(x + 1, y) - height.wrapped(x - 1, y)) * ku;
      const float dv = (height.wrapped(x, y - 1) - height.wrapped(x, y + 1)) * kv;  // +v is up a row
      const float inv = 1.0f / std::sqrt(du * du + dv * dv + 1.0f);
      n.at(x, y, 0) = -du * inv;
      n.at(x, y, 1) = -dv * inv;
      n.at(x, y, 2) = inv;
    }
  }
  return n;
}

Image encodeNormalMap(const FloatImage& normals, const FloatImage& height) {
  Image out = Image::blank(normals.width, normals.height);
  for (int y = 0; y < normals.height; ++y) {
    for (int x = 0; x < normals.width; ++x) {
      std::uint8_t* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = toUnorm8(normals.at(x, y, c) * 0.5f + 0.5f);
      p[3] = toUnorm8(height.at(x, y));
    }
  }
  return out;
}

FloatImage embossPair(const FloatImage& height) {
  FloatImage out(height.width, height.height, 2);
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      const float h = height.at(x, y);
      out.at(x, y, 0) = h * 0.5f;
      out.at(x, y, 1) = (1.0f - h) * 0.5f;
    }
  }
  return out;
}

}  // namespace texbench
