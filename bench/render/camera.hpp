#pragma once
// The fixed views: the camera looks at the origin from `degrees` between the view direction and
// the surface normal (+Y, the plane's), from 3.2 units away, 40 degrees vertical field of view;
// one directional light, the same for every view. Nothing depends on time, so frame N of a
// configuration is the same image as frame 1.
#include <glm/glm.hpp>

namespace texbench {

inline constexpr double kMaxViewDegrees = 89.0;

struct ViewSetup {
  glm::mat4 view_proj{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 light_dir{0.0f, 1.0f, 0.0f};  // unit, towards the light
};

// Degrees in [0, kMaxViewDegrees]; the caller validates.
ViewSetup makeView(double degrees, int width, int height);

}  // namespace texbench
