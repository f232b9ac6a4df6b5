#pragma once
// Maps derived from a height field (one channel, heights in [0, 1], white = high, tiled).
//
// Orientation: images are stored top row first and uploaded so that the top row is v = 1 (the
// picture upright on a surface whose v runs up). So +u is +x (columns) and +v is -y (rows).
#include "textures/float_image.hpp"
#include "textures/image.hpp"

namespace texbench {

// Tangent-space normals of the surface z = scale * h(u, v) over the unit UV square, by central
// differences as the thesis's bump mapping takes them: n = normalize(-scale*dh/du,
// -scale*dh/dv, 1). `scale` is the height of white in UV units (0.05: a relief 5% of the
// texture's width). Three channels, components in [-1, 1].
FloatImage normalsFromHeight(const FloatImage& height, float scale);

// RGBA8 normal map: rgb = n * 0.5 + 0.5, alpha = height (one fetch gives both).
Image encodeNormalMap(const FloatImage& normals, const FloatImage& height);

// The emboss pair: channel 0 = h / 2, channel 1 = (1 - h) / 2. Summed with the second shifted
// towards the light they give the emboss term (shading happens per light, in the shader).
FloatImage embossPair(const FloatImage& height);

}  // namespace texbench
