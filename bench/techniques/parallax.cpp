// parallax and parallax-limited: one height fetch shifts the UV (Kaneko 2001; Welsh 2004).
#include "techniques/registry_entries.hpp"

namespace texbench {
namespace {

TechniqueInfo parallaxBase() {
  TechniqueInfo t;
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.params = {scaleParam(),
              {"bias", -0.5, -1.0, 1.0, "offset bias as a fraction of scale (thesis: b = -s/2)"}};
  t.forms = {Form::none};
  return t;
}

}  // namespace

TechniqueInfo parallaxTechnique() {
  TechniqueInfo t = parallaxBase();
  t.name = "parallax";
  t.description = "parallax mapping (Kaneko 2001): uv' = uv + (s*h + b) * V.xy / V.z";
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{surfacePass("techniques/parallax.frag")};
  };
  return t;
}

TechniqueInfo parallaxLimitedTechnique() {
  TechniqueInfo t = parallaxBase();
  t.name = "parallax-limited";
  t.description = "parallax with offset limiting (Welsh 2004): uv' = uv + (s*h + b) * V.xy";
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{surfacePass("techniques/parallax.frag", {{"OFFSET_LIMITING", "1"}})};
  };
  return t;
}

}  // namespace texbench
