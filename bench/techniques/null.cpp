// null: clears the frame and draws nothing: the floor under every other technique's frame time
// (clear, glFinish, the harness's own bookkeeping).
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo nullTechnique() {
  TechniqueInfo t;
  t.name = "null";
  t.description = "clear only, no draw: the cost of an empty frame, the floor of every measurement";
  t.maps = 0;
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{}; };
  return t;
}

}  // namespace texbench
