#pragma once
// The techniques a command knows (the built-ins and the folders it was given, in one list), and
// the checks a request goes through.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gl/capabilities.hpp"
#include "techniques/technique.hpp"

namespace texbench {

class TechniqueCatalog;
const TechniqueCatalog& builtinCatalog();

class TechniqueCatalog {
 public:
  // The built-in techniques and each folder's (techniques/manifest.hpp's loadTechniqueFolder), in
  // their `order` (then name). Throws UsageError: a folder's own error, one technique name in two
  // folders, a name that shadows a built-in.
  // With `shaders_dir`, the built-ins and the common pieces are read from that shaders/ tree
  // instead of the embedded one (--shaders: another version's GLSL, measured without a build).
  explicit TechniqueCatalog(const std::vector<std::string>& folders = {}, const std::string& shaders_dir = "");

  std::span<const TechniqueInfo> all() const { return all_; }
  // Throws UsageError naming the unknown name and listing the known ones.
  const TechniqueInfo& find(std::string_view name) const;
  // The folders as given, for a child process that must know the same techniques.
  const std::vector<std::string>& folders() const { return folders_; }

 private:
  friend const TechniqueCatalog& builtinCatalog();
  struct Embedded {};
  explicit TechniqueCatalog(Embedded);  // the built-ins parsed from the embedded folders

  std::vector<TechniqueInfo> all_;
  std::vector<std::string> folders_;
};

// The built-ins alone, read once from the embedded folders (immutable after), which every
// catalog without --shaders copies: for code that names a built-in (fidelity's displacement)
// and for tests.
const TechniqueCatalog& builtinCatalog();
inline std::span<const TechniqueInfo> techniques() { return builtinCatalog().all(); }
inline const TechniqueInfo& findTechnique(std::string_view name) { return builtinCatalog().find(name); }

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
