#include "render/camera.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace texbench {

namespace {
constexpr float kDistance = 3.2f;
constexpr float kFovDegrees = 40.0f;
// From the upper left, 50 degrees above the surface: low enough for visible self-shadows.
const glm::vec3 kLight = glm::normalize(glm::vec3(-0.55f, 0.77f, 0.32f));
}  // namespace

ViewSetup makeView(double degrees, int width, int height) {
  const float a = glm::radians(static_cast<float>(degrees));
  // The eye tilts from +Y towards +Z; "up" on screen stays -Z head-on, +Y at the horizon.
  const glm::vec3 direction(0.0f, std::cos(a), std::sin(a));
  const glm::vec3 up(0.0f, std::sin(a), -std::cos(a));
  ViewSetup v;
  v.eye = direction * kDistance;
  const glm::mat4 view = glm::lookAt(v.eye, glm::vec3(0.0f), up);
  const glm::mat4 proj = glm::perspective(
      glm::radians(kFovDegrees), static_cast<float>(width) / static_cast<float>(height), 0.1f, 20.0f);
  v.view_proj = proj * view;
  v.light_dir = kLight;
  return v;
}

}  // namespace texbench
