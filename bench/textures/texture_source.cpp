#include "textures/texture_source.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "textures/image_io.hpp"

namespace texbench {
namespace {

// Bytes a texture set of this size can come to: height, albedo, normal and emboss maps, and a
// two-channel cone map (floats), before mipmaps.
std::uint64_t textureSetBytes(std::uint64_t texels) {
  return texels * (4 + 4 + 4 + 8 + 8);
}

HeightTexture fromImage(const FloatImage& img) {
  HeightTexture t{FloatImage(img.width, img.height, 1), Image::blank(img.width, img.height)};
  const bool colour = img.channels >= 3;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float r = img.at(x, y, 0);
      const float g = colour ? img.at(x, y, 1) : r;
      const float b = colour ? img.at(x, y, 2) : r;
      t.height.at(x, y) = std::clamp(0.2126f * r + 0.7152f * g + 0.0722f * b, 0.0f, 1.0f);  // Rec. 709 luma
      std::uint8_t* p = t.albedo.pixel(x, y);
      p[0] = toUnorm8(r);
      p[1] = toUnorm8(g);
      p[2] = toUnorm8(b);
      p[3] = 255;
    }
  }
  return t;
}

}  // namespace

std::string TextureSpec::name() const {
  if (const Procedural* p = std::get_if<Procedural>(&source)) {
    for (const ProceduralInfo& info : procedurals())
      if (info.kind == *p) return std::string(info.name);
  }
  return std::get<std::string>(source);
}

TextureSpec parseTextureSpec(std::string_view text) {
  TextureSpec spec;
  std::string names;
  for (const ProceduralInfo& p : procedurals()) {
    if (p.name == text) {
      spec.source = p.kind;
      return spec;
    }
    names += std::string(p.name) + ", ";
  }
  if (text.find('/') != std::string_view::npos || text.find('.') != std::string_view::npos) {
    spec.source = std::string(text);
    return spec;
  }
  throw UsageError("unknown texture " + quoteValue(text) + "; use one of " + names +
                   "or a path to an image file");
}

void validateTextureSize(int size) {
  const bool power_of_two = size > 0 && (size & (size - 1)) == 0;
  if (!power_of_two || size < kMinTextureSize || size > kMaxTextureSize) {
    throw UsageError("texture size " + std::to_string(size) + " is not a power of two in " +
                     std::to_string(kMinTextureSize) + ".." + std::to_string(kMaxTextureSize));
  }
}

HeightTexture loadTexture(const TextureSpec& spec, const MemoryBudget& budget) {
  if (const Procedural* p = std::get_if<Procedural>(&spec.source)) {
    validateTextureSize(spec.size);
    const auto texels = static_cast<std::uint64_t>(spec.size) * static_cast<std::uint64_t>(spec.size);
    requireWithinBudget(
        textureSetBytes(texels), budget,
        "texture " + spec.name() + " at " + std::to_string(spec.size) + "x" + std::to_string(spec.size),
        "lower --texture-size");
    return generateProcedural(*p, spec.size);
  }
  const std::string& path = std::get<std::string>(spec.source);
  return fromImage(readFloatImage(path, [&](int w, int h, int channels) {
    const auto texels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    // The file decoded as floats, every channel of it, lives beside the maps made from it: a
    // small file of a thousand channels is a large image.
    const std::uint64_t decoded = texels * static_cast<std::uint64_t>(channels) * sizeof(float);
    requireWithinBudget(textureSetBytes(texels) + decoded, budget,
                        "texture '" + path + "' (" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                            std::to_string(channels) + " channels)",
                        "use a smaller image with fewer channels");
  }));
}

}  // namespace texbench
