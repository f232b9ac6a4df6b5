#include "render/fidelity.hpp"

#include "geometry/shapes.hpp"
#include "render/render_once.hpp"
#include "techniques/registry.hpp"
#include "textures/image_diff.hpp"

namespace texbench {

Image renderReference(Context& context, const GlCapabilities& caps, const HeightTexture& texture, double scale,
                      double view_degrees, const TargetSpec& target) {
  const TechniqueInfo& displacement = findTechnique("displacement");
  TechniqueRequest request;
  request.params.emplace_back("scale", scale);
  const TechniqueConfig config = resolveTechnique(displacement, request);
  // One vertex per texel: the plane's grid is the height map's.
  const MeshData plane = generateShape(Shape::plane, texture.height.width);
  return renderOnce(context, caps, displacement, config, plane, texture, view_degrees, target).image;
}

Fidelity measureFidelity(const Image& frame, const Image& reference) {
  return {compareImages(frame, reference, true).psnr, ssim(frame, reference, true)};
}

}  // namespace texbench
