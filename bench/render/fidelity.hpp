#pragma once
// Fidelity: a technique's frame against the same height field as real geometry. Frame time
// alone ranks the techniques backwards (plain parallax wins and looks wrong); this is the other
// axis. The reference is the `displacement` technique on the config's shape tessellated to a
// vertex per texel of the height map (or finer), with the technique's texture, depth scale,
// camera, light and frame size, so the only difference left is how the technique approximates
// the surface. A plane is what the techniques' papers assume; a curved shape shows what their
// flat-surface assumption costs. An OBJ model has no such reference (its tessellation is its own).
#include <optional>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "geometry/mesh_source.hpp"
#include "gl/offscreen_target.hpp"
#include "techniques/technique.hpp"
#include "textures/procedural.hpp"

namespace texbench {

// Whether --fidelity measures a config on this mesh: the built-in shapes.
bool fidelityMeasures(const MeshSpec& mesh);

// The reference's mesh: the config's shape and mapping at a tessellation of at least one vertex
// per texel both ways (the plane and the box at the texture's width, the shapes with half as
// many rings or bands as segments at twice it), within the shape's range.
MeshSpec referenceMesh(const MeshSpec& mesh, int texture_width);

// The reference frame (top row first). Throws as renderOnce does.
Image renderReference(Context& context, const GlCapabilities& caps, const HeightTexture& texture, double scale,
                      double view_degrees, const TargetSpec& target, const MeshSpec& mesh = {});

struct Fidelity {
  double psnr_db = 0;  // infinite for identical images
  double ssim = 0;
};

// Over the pixels where both frames show the surface: a displaced silhouette is real geometry's
// and no per-pixel technique can move its own, so the background is left out of both measures.
Fidelity measureFidelity(const Image& frame, const Image& reference);

}  // namespace texbench
