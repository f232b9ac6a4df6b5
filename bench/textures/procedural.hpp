#pragma once
// texbench's own test height fields, generated deterministically at any power-of-two size, each
// with an albedo. Heights are in [0, 1], white = high; all three tile seamlessly.
#include <span>
#include <string_view>

#include "textures/float_image.hpp"
#include "textures/image.hpp"

namespace texbench {

enum class Procedural { bricks, four_shapes, rock };

struct ProceduralInfo {
  Procedural kind;
  std::string_view name;
  std::string_view description;
};
std::span<const ProceduralInfo> procedurals();

struct HeightTexture {
  FloatImage height;  // one channel
  Image albedo;       // RGBA8
};

// `size` is a power of two; the caller validates it (texture_source.hpp).
HeightTexture generateProcedural(Procedural kind, int size);

}  // namespace texbench
