#pragma once
// Float images for height fields and the maps derived from them: `channels` floats a texel,
// rows top first (as in image files), values normally in [0, 1].
#include <cstddef>
#include <vector>

namespace texbench {

struct FloatImage {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<float> data;

  FloatImage() = default;
  FloatImage(int w, int h, int c)
      : width(w),
        height(h),
        channels(c),
        data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c)) {}

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(channels);
  }
  float& at(int x, int y, int c = 0) { return data[offset(x, y) + static_cast<std::size_t>(c)]; }
  float at(int x, int y, int c = 0) const { return data[offset(x, y) + static_cast<std::size_t>(c)]; }
  // Tiled lookup: textures repeat, so neighbours wrap around the edges.
  float wrapped(int x, int y, int c = 0) const {
    x = ((x % width) + width) % width;
    y = ((y % height) + height) % height;
    return at(x, y, c);
  }
};

}  // namespace texbench
