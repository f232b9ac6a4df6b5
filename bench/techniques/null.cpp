// null: clears the frame and draws nothing: the floor under every other technique's frame time
// (clear, glFinish, the harness's own bookkeeping).
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo nullTechnique() {
  return {
      .name = "null",
      .description = "clear only, no draw: the cost of an empty frame, the floor of every measurement",
      .order = 0,
      .maps = 0,
      .plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{}; },
  };
}

}  // namespace texbench
