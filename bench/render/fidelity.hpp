#pragma once
// Fidelity: a technique's frame against the same height field as real geometry. Frame time
// alone ranks the techniques backwards (plain parallax wins and looks wrong); this is the other
// axis. The reference is the `displacement` technique on a plane of one vertex per texel of the
// height map, with the technique's texture, depth scale, camera, light and frame size, so the
// only difference left is how the technique approximates the surface.
#include <optional>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "gl/offscreen_target.hpp"
#include "techniques/technique.hpp"
#include "textures/procedural.hpp"

namespace texbench {

// The reference frame (top row first). Throws as renderOnce does.
Image renderReference(Context& context, const GlCapabilities& caps, const HeightTexture& texture, double scale,
                      double view_degrees, const TargetSpec& target);

struct Fidelity {
  double psnr_db = 0;  // infinite for identical images
  double ssim = 0;
};

// Over the pixels where both frames show the surface: a displaced silhouette is real geometry's
// and no per-pixel technique can move its own, so the background is left out of both measures.
Fidelity measureFidelity(const Image& frame, const Image& reference);

}  // namespace texbench
