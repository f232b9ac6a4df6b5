#pragma once
// Every technique texbench measures, in one list, and the checks a request goes through.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gl/capabilities.hpp"
#include "techniques/technique.hpp"

namespace texbench {

std::span<const TechniqueInfo> techniques();

// Throws UsageError naming the unknown name and listing the known ones.
const TechniqueInfo& findTechnique(std::string_view name);

// Why this driver cannot run the technique, or empty when it can.
std::string unsupportedReason(const TechniqueInfo& t, const GlCapabilities& caps);

// What a user asked for, before validation; unset fields take the technique's defaults.
struct TechniqueRequest {
  std::optional<int> linear_steps;
  std::optional<int> binary_steps;
  std::optional<Form> form;
  std::optional<bool> shadow;
  std::vector<std::pair<std::string, double>> params;  // --scale S, --param name=value
};

// One request per variant a technique has: every form, with shadow off and (where it has one)
// on; defaults otherwise. What `texbench shaders` dumps and the tests build.
std::vector<TechniqueRequest> everyVariant(const TechniqueInfo& t);

// Validates against the technique (steps in range and only where it takes them, a form it has,
// shadow only where it has one, known parameters within their ranges) and fills defaults.
// Throws UsageError with a one-line reason.
TechniqueConfig resolveTechnique(const TechniqueInfo& t, const TechniqueRequest& request);

}  // namespace texbench
