#include "cli/render_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "cli/context_options.hpp"
#include "cli/scene_options.hpp"
#include "core/errors.hpp"
#include "core/frame_size.hpp"
#include "core/parse.hpp"
#include "geometry/mesh_source.hpp"
#include "render/camera.hpp"
#include "render/fidelity.hpp"
#include "render/render_once.hpp"
#include "cli/technique_options.hpp"
#include "techniques/registry.hpp"
#include "textures/image_io.hpp"
#include "textures/image_module.hpp"
#include "core/stop_signal.hpp"
#include "textures/texture_source.hpp"
#include "timing/statistics.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

struct RenderOptions {
  ContextOptions context;
  std::string technique;
  SceneOptions scene;
  std::string steps;
  std::string form;
  double view = 0;
  std::string shadow;
  std::string scale;
  std::vector<std::string> params;
  std::string size = "512x512";
  std::string out;
  int frames = 1;
  bool fidelity = false;
  bool count_steps = false;
  bool json = false;
  std::vector<std::string> folders;  // --techniques
};

struct RenderInputs {
  const TechniqueInfo* technique = nullptr;
  TechniqueConfig config;
  ContextRequest context;
  MeshSpec mesh;
  TextureSpec texture;
  double view = 0;
  TargetSpec target;
  std::string out;
  int frames = 1;
  bool fidelity = false;
  bool count_steps = false;  // and the technique marches
};

TechniqueRequest techniqueRequest(const RenderOptions& o) {
  TechniqueRequest r;
  if (!o.steps.empty()) {
    const StepCounts s = parseSteps(o.steps);
    r.linear_steps = s.linear;
    if (s.binary >= 0) r.binary_steps = s.binary;
  }
  if (!o.form.empty()) {
    r.form = parseForm(o.form);
    if (!r.form || *r.form == Form::none) {
      throw UsageError("unknown form '" + o.form +
                       "'; use unrolled, const, uniform, dynamic, one-pass or multi-pass");
    }
  }
  if (!o.shadow.empty()) r.shadow = parseOnOff("--shadow", o.shadow);
  if (!o.scale.empty()) r.params.emplace_back("scale", parseNumber("--scale", o.scale));
  for (const std::string& p : o.params) r.params.push_back(parseParam(p));
  return r;
}

RenderInputs parse(const RenderOptions& o, const TechniqueCatalog& catalog) {
  if (o.technique.empty()) throw UsageError("--technique is required; see texbench list --techniques");
  RenderInputs p;
  p.technique = &catalog.find(o.technique);
  p.config = resolveTechnique(*p.technique, techniqueRequest(o));
  p.context = toContextRequest(o.context);
  const SceneSpec scene = toSceneSpec(o.scene);
  p.mesh = scene.mesh;
  p.texture = scene.texture;
  if (!(o.view >= 0 && o.view <= kMaxViewDegrees)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "--view %g is outside 0..%g degrees", o.view, kMaxViewDegrees);
    throw UsageError(buf);
  }
  p.view = o.view;
  const auto [w, h] = parseFrameSize(o.size);
  p.target = {w, h, 0};
  p.out = o.out.empty() ? std::string(p.technique->name) + ".png" : o.out;
  // Before the frame is drawn: a directory can never take the image's name.
  if (std::error_code ec; std::filesystem::is_directory(p.out, ec))
    throw UsageError("--out " + quoteValue(p.out, 200) + " is a directory; give the image file's name, e.g. " +
                     (std::filesystem::path(p.out) / (std::string(p.technique->name) + ".png")).string());
  if (o.frames < 1 || o.frames > 10000)
    throw UsageError("--frames " + std::to_string(o.frames) + " is outside 1..10000");
  p.frames = o.frames;
  p.fidelity = o.fidelity;
  if (p.fidelity && !p.technique->height_field) {
    throw UsageError("--fidelity: " + std::string(p.technique->name) +
                     " has no height field to compare with real geometry; use a technique that takes --scale");
  }
  if (p.fidelity && !fidelityMeasures(p.mesh))
    throw UsageError("--fidelity needs a built-in shape (plane, box, sphere, cylinder, torus): the reference is the "
                     "height field displacing that shape, and " + p.mesh.name() + " has none");
  p.count_steps = o.count_steps && p.technique->steps.linear;
  if (o.count_steps && !p.count_steps)
    std::cerr << "texbench: note: --count-steps: " << p.technique->name << " marches no ray; no steps to count\n";
  return p;
}

int runRender(const RenderOptions& o) {
  const StopOnSignal stop;  // a signal ends it within its deadline, never with a partial image
  const TechniqueCatalog catalog = loadCatalog(o.folders);
  const RenderInputs p = parse(o, catalog);
  requireImageModule();  // the image is written last: a missing or broken module is said first
  const LoadedMesh mesh = loadMesh(p.mesh);
  const HeightTexture texture = loadTexture(p.texture);
  const auto context = createContext(p.context);
  const GlCapabilities caps = queryCapabilities(*context);
  checkFolderProgram(*p.technique, p.config, "form " + std::string(formName(p.config.form)));
  const RenderResult r =
      renderOnce(*context, caps, *p.technique, p.config, mesh.mesh, texture, p.view, p.target, p.frames,
                 p.count_steps);
  const double frame_median = median(r.frame_ms);
  const double frame_min = *std::min_element(r.frame_ms.begin(), r.frame_ms.end());
  // Counts over no covered pixel (the mesh off screen) say nothing: left out.
  // (A flag and a plain value, not std::optional: GCC 12 warns that the optional's payload may
  // be read uninitialised where nlohmann's to_json takes it, a false positive.)
  const bool counted = p.count_steps && r.work.samples_passed > 0;
  const StepsTaken taken = counted ? summariseStepCounts(r.step_frame) : StepsTaken{};
  const std::string budget = stepsBudget(p.config, p.technique->steps.binary);
  const double ns_per_fragment = nsPerFragment(frame_median, r.work.fragments);
  if (stop.stopped()) {
    std::cerr << "texbench: render stopped by a signal; no image written\n";
    return kStoppedExitCode;
  }
  writeImage(r.image, p.out);
  std::optional<Fidelity> fidelity;
  if (p.fidelity) {
    const Image reference = renderReference(*context, caps, texture, p.config.heightScale(), p.view,
                                            p.target, p.mesh);
    fidelity = measureFidelity(r.image, reference);
  }
  const std::string form(formName(p.config.form));
  if (o.json) {
    nlohmann::ordered_json j{{"technique", p.technique->name},
                             {"form", form},
                             {"linear_steps", p.config.linear_steps},
                             {"binary_steps", p.config.binary_steps},
                             {"shadow", p.config.shadow},
                             {"mesh", p.mesh.name()},
                             {"tessellation", mesh.tess},
                             {"triangles", mesh.mesh.triangleCount()},
                             {"texture", p.texture.name()},
                             {"view", p.view},
                             {"width", p.target.width},
                             {"height", p.target.height},
                             {"compile_ms", r.build_ms},
                             {"program_bytes", r.program_bytes},
                             {"source_hash", r.source_hash},
                             {"frames", r.frame_ms.size()},
                             {"frame_median_ms", frame_median},
                             {"frame_min_ms", frame_min},
                             {"timing", "wall time to glFinish per frame (cpu-wall)"},
                             {"out", p.out},
                             {"renderer", caps.renderer}};
    if (fidelity) {
      j["psnr_db"] = std::isinf(fidelity->psnr_db) ? nlohmann::ordered_json("inf")
                                                   : nlohmann::ordered_json(fidelity->psnr_db);
      j["ssim"] = fidelity->ssim;
      j["fidelity_reference"] = "displacement on the same shape, a vertex per texel or finer, covered pixels";
    }
    j["work_source"] = r.work.source;
    j["fragments"] = r.work.fragments;
    if (r.work.vertices_shaded >= 0) j["vertices_shaded"] = r.work.vertices_shaded;
    if (r.work.tess_evaluations >= 0) j["tess_evaluations"] = r.work.tess_evaluations;
    j["samples_passed"] = r.work.samples_passed;
    if (ns_per_fragment > 0) j["ns_per_fragment"] = ns_per_fragment;
    if (counted) {
      j["steps_linear_mean"] = taken.linear_mean;
      j["steps_linear_p95"] = taken.linear_p95;
      j["steps_binary_mean"] = taken.binary_mean;
      j["steps_shadow_mean"] = taken.shadow_mean;
      j["steps_budget"] = budget;
      j["steps_pixels"] = taken.pixels;
    }
    std::cout << jsonText(j) << '\n';
    return 0;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s (%s", std::string(p.technique->name).c_str(), form.c_str());
  std::string steps;
  if (p.config.linear_steps > 0)
    steps = ", " + std::to_string(p.config.linear_steps) +
            (p.config.binary_steps > 0 ? "+" + std::to_string(p.config.binary_steps) : "") + " steps";
  std::cout << buf << steps << (p.config.shadow ? ", shadow" : "") << ") on " << p.mesh.name() << " with "
            << p.texture.name() << " at " << p.view << " degrees, " << p.target.width << "x"
            << p.target.height << " -> " << p.out << '\n';
  std::snprintf(buf, sizeof buf,
                "program built in %.1f ms, %ld bytes, source %s; frame %.2f ms median, %.2f min of %zu "
                "(wall time to glFinish) on %s\n",
                r.build_ms, r.program_bytes, r.source_hash.c_str(), frame_median, frame_min,
                r.frame_ms.size(), caps.renderer.c_str());
  std::cout << buf;
  if (fidelity) {
    std::snprintf(buf, sizeof buf,
                  "fidelity against the height field as geometry (covered pixels): PSNR %.2f dB, SSIM %.4f\n",
                  fidelity->psnr_db, fidelity->ssim);
    std::cout << buf;
  }
  std::cout << "work (one more frame, " << r.work.source << "): " << r.work.fragments << " fragments shaded";
  if (r.work.vertices_shaded >= 0) std::cout << ", " << r.work.vertices_shaded << " vertices shaded";
  if (r.work.tess_evaluations >= 0) std::cout << ", " << r.work.tess_evaluations << " tessellation evaluations";
  std::snprintf(buf, sizeof buf, "; %.2f ns per fragment\n", ns_per_fragment);
  std::cout << buf;
  if (counted) {
    std::snprintf(buf, sizeof buf,
                  "steps taken over %zu covered pixels (budget %s linear/binary/shadow): linear %.2f mean, "
                  "%.0f p95; binary %.2f; shadow %.2f\n",
                  taken.pixels, budget.c_str(), taken.linear_mean, taken.linear_p95, taken.binary_mean,
                  taken.shadow_mean);
    std::cout << buf;
  }
  return 0;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render", "Render one frame of one technique to an image file");
  auto o = std::make_shared<RenderOptions>();
  addContextOptions(*cmd, o->context);
  cmd->add_option("--technique", o->technique, "Technique name (texbench list --techniques)");
  addTechniquesOption(*cmd, o->folders);
  addSceneOptions(*cmd, o->scene);
  cmd->add_option("--steps", o->steps, "LINEAR[,BINARY] step counts of a ray-marching technique");
  cmd->add_option("--form", o->form,
                  "unrolled, const, uniform, dynamic (pom), one-pass or multi-pass (emboss)");
  cmd->add_option("--view", o->view,
                  "Degrees between the view direction and the surface normal, 0..89 (default 0)");
  cmd->add_option("--shadow", o->shadow, "Self-shadowing on or off (steep, pom, relief; default off)");
  cmd->add_option("--scale", o->scale, "Relief depth in UV units (height-field techniques; default 0.05)");
  cmd->add_option("--param", o->params, "Another technique parameter, name=value (repeatable)");
  cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT (default 512x512)");
  cmd->add_option("--out", o->out, "Image file to write (default TECHNIQUE.png)");
  cmd->add_option(
      "--frames", o->frames,
      "Time this many frames after two warm-up frames and report their median (default 1, no warm-up)");
  cmd->add_flag("--fidelity", o->fidelity,
                "Also render the height field as real geometry and report PSNR and SSIM against it (built-in shapes)");
  cmd->add_flag("--count-steps", o->count_steps,
                "Also count the steps each pixel's ray march took, in one more frame (steep, pom, relief, cone)");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  return [cmd, o]() -> int { return cmd->parsed() ? runRender(*o) : -1; };
}

}  // namespace texbench
