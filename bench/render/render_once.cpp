#include "render/render_once.hpp"

#include "core/errors.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"
#include "render/technique_program.hpp"
#include "techniques/registry.hpp"
#include "timing/frame_clock.hpp"

namespace texbench {

RenderResult renderOnce(Context& context, const GlCapabilities& caps, const TechniqueInfo& technique,
                        const TechniqueConfig& config, const MeshData& mesh, const HeightTexture& texture,
                        double view_degrees, const TargetSpec& target_spec, int timed_frames,
                        bool count_steps) {
  const float scale = static_cast<float>(config.heightScale());
  const OffscreenTarget target(target_spec, caps);
  const PreparedFrame frame =
      prepareFrame(context, caps, technique, config, mesh, deriveMaps(texture, technique.maps, scale),
                   view_degrees, target_spec.width, target_spec.height);
  const Scene& scene = frame.scene;
  const BuiltTechnique& built = frame.built;
  target.bind();
  RenderResult r;
  // Two warm-up frames: the first draw compiles the driver's shader variant.
  const int warm_up = timed_frames > 1 ? 2 : 0;
  const FrameClock clock(false);
  for (int i = 0; i < warm_up + timed_frames; ++i) {
    const FrameTime t = clock.time([&] { drawFrame(built, scene); });
    if (i >= warm_up) r.frame_ms.push_back(t.cpu_ms);
  }
  r.image = target.read();
  // Untimed, after the image: the work one frame does, and the steps its pixels take.
  r.work = countWork(caps, built, scene);
  if (count_steps)
    r.step_frame = drawStepCounts(caps, technique, config, scene,
                                  makeView(view_degrees, target_spec.width, target_spec.height), target_spec.width,
                                  target_spec.height);
  context.check("drawing " + std::string(technique.name));
  r.build_ms = built.build_ms;
  r.program_bytes = built.program_bytes;
  r.source_hash = built.source_hash;
  return r;
}

}  // namespace texbench
