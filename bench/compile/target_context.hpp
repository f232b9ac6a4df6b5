#pragma once
// A compile target's GL context, inside the target's process (after enterTarget): the shim's
// device chosen, a debug context (the compiler's reports arrive through KHR_debug), and the
// checks that it really is the Intel driver of the Mesa the shim was built from.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "compile/targets.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"

namespace texbench {

struct TargetContext {
  const CompileTarget* target = nullptr;
  DrmShim shim;
  std::unique_ptr<Context> context;
  GlCapabilities caps;
  std::string pci_id;        // as the shim reports it, "0x9a49"
  std::string mesa_version;  // of the driver, from GL_VERSION
};

// Throws EnvironmentError (exit 2) when the shim did not start an Intel driver, or was built
// for another Mesa than the driver's (saying how to rebuild it).
TargetContext openTargetContext(const CompileTarget& target);

// What `info --target` and `info --all` say of it: target, renderer, PCI id, GL version, driver.
nlohmann::ordered_json targetInfoJson(const TargetContext& t);

}  // namespace texbench
