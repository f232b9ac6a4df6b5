#include "cli/inspect_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "cli/context_options.hpp"
#include "cli/scene_options.hpp"
#include "core/errors.hpp"
#include "geometry/mesh_source.hpp"
#include "gl/capabilities.hpp"
#include "gl/gpu_mesh.hpp"
#include "gl/texture_upload.hpp"
#include "textures/cone_map.hpp"
#include "textures/derived_maps.hpp"
#include "textures/image_io.hpp"
#include "textures/image_module.hpp"
#include "textures/texture_source.hpp"
#include "core/clock.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

// The bump scale the derived normal map is made with unless --normal-scale says otherwise.
constexpr float kDefaultNormalScale = 0.05f;

struct InspectOptions {
  ContextOptions context;
  SceneOptions scene;
  float normal_scale = kDefaultNormalScale;
  bool cone = false;
  std::string save_maps;
  std::int64_t memory_limit_mib = 1024;
  bool json = false;
};

template <typename F>
auto timed(double& ms, F&& f) {
  const Clock::time_point start = Clock::now();
  auto result = f();
  ms = msSince(start);
  return result;
}

struct InspectInputs {
  ContextRequest context;
  MeshSpec mesh;
  TextureSpec texture;
  MemoryBudget budget;
};

// Every string becomes a typed value here, before any work starts.
InspectInputs parse(const InspectOptions& o) {
  const SceneSpec scene = toSceneSpec(o.scene);
  InspectInputs p{toContextRequest(o.context), scene.mesh, scene.texture, {}};
  // In range before the shift: 2^44 MiB and more wrapped to a limit of 0 B (issue 28).
  constexpr std::int64_t kMaxMemoryLimitMib = std::int64_t{1} << 20;  // 1 TiB
  if (o.memory_limit_mib < 1 || o.memory_limit_mib > kMaxMemoryLimitMib)
    throw UsageError("--memory-limit " + std::to_string(o.memory_limit_mib) + " is not in 1.." +
                     std::to_string(kMaxMemoryLimitMib) + " (MiB: 1 MiB to 1 TiB)");
  p.budget.bytes = static_cast<std::uint64_t>(o.memory_limit_mib) << 20;
  if (!(o.normal_scale > 0 && o.normal_scale <= 1)) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", static_cast<double>(o.normal_scale));
    throw UsageError(std::string("--normal-scale ") + value + " is outside (0, 1]");
  }
  return p;
}

void saveMaps(const std::string& dir, const HeightTexture& t, const Image& normal, const FloatImage& emboss,
              const FloatImage* cone) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create --save-maps directory '" + dir + "': " + ec.message());
  writeImage(t.height, dir + "/height.png");
  writeImage(t.albedo, dir + "/albedo.png");
  writeImage(normal, dir + "/normal.png");
  writeImage(emboss, dir + "/emboss.png");
  if (cone) writeImage(*cone, dir + "/cone.exr");
}

int runInspect(const InspectOptions& o) {
  const InspectInputs p = parse(o);
  // The maps are saved after they are derived (a cone map takes seconds): the module first.
  if (!o.save_maps.empty()) requireImageModule();
  nlohmann::ordered_json r;
  double mesh_ms = 0;
  const LoadedMesh mesh = timed(mesh_ms, [&] { return loadMesh(p.mesh, p.budget); });
  double texture_ms = 0;
  const HeightTexture tex = timed(texture_ms, [&] { return loadTexture(p.texture, p.budget); });
  double normal_ms = 0;
  const Image normal = timed(
      normal_ms, [&] { return encodeNormalMap(normalsFromHeight(tex.height, o.normal_scale), tex.height); });
  const FloatImage emboss = embossPair(tex.height);
  double cone_ms = 0;
  std::optional<FloatImage> cone;
  ConeMapStats cone_stats;
  if (o.cone) cone = timed(cone_ms, [&] { return relaxedConeMap(tex.height, 0, &cone_stats); });

  const auto context = createContext(p.context);
  const GlCapabilities caps = queryCapabilities(*context);
  double mesh_upload_ms = 0;
  const GpuMesh gpu = timed(mesh_upload_ms, [&] {
    GpuMesh m = uploadMesh(mesh.mesh);
    glFinish();  // the upload is done when the driver has the data, not when the call returns
    return m;
  });
  double texture_upload_ms = 0;
  timed(texture_upload_ms, [&] {
    const Texture a = uploadTexture(tex.albedo, GL_RGBA8), h = uploadTexture(tex.height, GL_R16),
                  n = uploadTexture(normal, GL_RGBA8), e = uploadTexture(emboss, GL_RG8);
    const Texture c = cone ? uploadTexture(*cone, GL_RG16) : Texture{};
    glFinish();
    return 0;
  });
  context->check("inspect uploads");
  if (!o.save_maps.empty()) saveMaps(o.save_maps, tex, normal, emboss, cone ? &*cone : nullptr);

  const Bounds b = bounds(mesh.mesh);
  const double vertices = static_cast<double>(mesh.mesh.vertices.size());
  r["mesh"] = {{"name", p.mesh.name()},
               {"tessellation", mesh.tess},
               {"mapping", mappingName(mesh.mapping)},
               {"vertices", mesh.mesh.vertices.size()},
               {"triangles", mesh.mesh.triangleCount()},
               {"dropped_degenerate", mesh.mesh.dropped_degenerate},
               {"bytes", mesh.mesh.vertices.size() * sizeof(Vertex) + mesh.mesh.indices.size() * 4},
               {"bounds_min", {b.min.x, b.min.y, b.min.z}},
               {"bounds_max", {b.max.x, b.max.y, b.max.z}},
               {"build_ms", mesh_ms},
               {"vertices_per_second", mesh_ms > 0 ? vertices / (mesh_ms / 1000.0) : 0.0},
               {"upload_ms", mesh_upload_ms}};
  r["texture"] = {{"name", p.texture.name()},
                  {"width", tex.height.width},
                  {"height", tex.height.height},
                  {"build_ms", texture_ms},
                  {"normal_map_ms", normal_ms},
                  {"normal_scale", o.normal_scale},
                  {"cone_map_ms", cone ? nlohmann::ordered_json(cone_ms) : nlohmann::ordered_json()},
                  {"cone_map_texels_tested",
                   cone ? nlohmann::ordered_json(cone_stats.texels_tested) : nlohmann::ordered_json()},
                  {"upload_ms", texture_upload_ms}};
  r["renderer"] = caps.renderer;
  r["backend"] = backendName(context->info().backend);
  if (o.json) {
    std::cout << jsonText(r) << '\n';
    return 0;
  }
  char buf[512];
  const auto& m = r["mesh"];
  std::snprintf(
      buf, sizeof buf,
      "mesh      %s, tessellation %d, %s mapping: %zu vertices, %zu triangles (%d degenerate dropped), %s\n"
      "          built in %.1f ms (%.1f M vertices/s), uploaded in %.1f ms\n",
      p.mesh.name().c_str(), mesh.tess, std::string(mappingName(mesh.mapping)).c_str(),
      mesh.mesh.vertices.size(), mesh.mesh.triangleCount(), mesh.mesh.dropped_degenerate,
      formatBytes(m["bytes"].get<std::uint64_t>()).c_str(), mesh_ms,
      m["vertices_per_second"].get<double>() / 1e6, mesh_upload_ms);
  std::cout << buf;
  std::snprintf(buf, sizeof buf, "texture   %s, %dx%d: built in %.1f ms, normal map in %.1f ms",
                p.texture.name().c_str(), tex.height.width, tex.height.height, texture_ms, normal_ms);
  std::cout << buf;
  if (cone) {
    std::snprintf(buf, sizeof buf, ", relaxed cone map in %.0f ms", cone_ms);
    std::cout << buf;
  }
  std::snprintf(buf, sizeof buf, "; uploaded in %.1f ms\nrenderer  %s (%s)\n", texture_upload_ms,
                caps.renderer.c_str(), std::string(backendName(context->info().backend)).c_str());
  std::cout << buf;
  if (!o.save_maps.empty()) std::cout << "maps      written to " << o.save_maps << "/\n";
  return 0;
}

}  // namespace

std::function<int()> addInspectCommand(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("inspect", "Build and upload one mesh and texture set; report sizes and costs");
  auto o = std::make_shared<InspectOptions>();
  addContextOptions(*cmd, o->context);
  addSceneOptions(*cmd, o->scene);
  cmd->add_option("--normal-scale", o->normal_scale,
                  "Height of white in UV units for the normal map (default 0.05)");
  cmd->add_flag("--cone", o->cone, "Also precompute the relaxed cone map");
  cmd->add_option("--save-maps", o->save_maps,
                  "Write height, albedo, normal, emboss (and cone) maps into DIR");
  cmd->add_option("--memory-limit", o->memory_limit_mib,
                  "Refuse a mesh or texture set larger than this many MiB (default 1024)");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of text");
  return [cmd, o]() -> int { return cmd->parsed() ? runInspect(*o) : -1; };
}

}  // namespace texbench
