#include "render/fidelity.hpp"

#include <algorithm>
#include <variant>

#include "geometry/shapes.hpp"
#include "render/render_once.hpp"
#include "techniques/registry.hpp"
#include "textures/image_diff.hpp"

namespace texbench {

bool fidelityMeasures(const MeshSpec& mesh) { return std::holds_alternative<Shape>(mesh.source); }

MeshSpec referenceMesh(const MeshSpec& mesh, int texture_width) {
  MeshSpec out = mesh;
  const Shape shape = std::get<Shape>(mesh.source);
  const bool halved = shape == Shape::sphere || shape == Shape::cylinder || shape == Shape::torus;
  out.tess = std::min(shapeInfo(shape).max_tess, (halved ? 2 : 1) * texture_width);
  return out;
}

Image renderReference(Context& context, const GlCapabilities& caps, const HeightTexture& texture, double scale,
                      double view_degrees, const TargetSpec& target, const MeshSpec& mesh) {
  const TechniqueInfo& displacement = findTechnique("displacement");
  TechniqueRequest request;
  request.params.emplace_back("scale", scale);
  const TechniqueConfig config = resolveTechnique(displacement, request);
  const LoadedMesh fine = loadMesh(referenceMesh(mesh, texture.height.width));
  return renderOnce(context, caps, displacement, config, fine.mesh, texture, view_degrees, target).image;
}

Fidelity measureFidelity(const Image& frame, const Image& reference) {
  return {compareImages(frame, reference, true).psnr, ssim(frame, reference, true)};
}

}  // namespace texbench
