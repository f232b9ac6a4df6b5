#pragma once
// The parent of `texbench compile`: one child process per target (the drm-shim and the platform
// it impersonates are fixed for a process's life), a few at a time, each writing an ordinary
// compile directory that is read back with the same reader a user's tools use; then the targets'
// rows joined in suite order.
#include <csignal>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compile/compile_result.hpp"
#include "compile/targets.hpp"

namespace texbench {

struct CompileLaunch {
  std::string exe;                      // this executable
  std::vector<std::string> child_args;  // `compile` and the selection flags every child shares
  std::vector<const CompileTarget*> targets;
  std::string scratch;                  // the children's directories (removed by the caller)
  int jobs = 2;                         // children at once
  double timeout_s = 600;               // per child
  const volatile std::sig_atomic_t* stop = nullptr;
};

// The reason of a target whose child a signal to texbench stopped.
inline constexpr const char* kStoppedReason = "stopped by a signal";

struct TargetOutcome {
  std::string target;
  bool ok = false;
  bool stopped = false;        // a signal to texbench ended it, or it never started because of one
  std::string reason;          // when not ok: the child's own last error line, how it ended, or kStoppedReason
  nlohmann::ordered_json meta;  // the child's meta.json (device, PCI id, GL, Mesa)
  std::vector<CompileRow> rows;
  double seconds = 0;
};

// Every target, in the order given (an outcome each, whatever became of its child). Once `stop`
// is set, no target starts and those running are stopped (stopped, kStoppedReason).
std::vector<TargetOutcome> launchTargets(const CompileLaunch& launch);

// The rows of all targets in one order (pure): configs as `config_order` lists them, targets in
// the order of `outcomes`, each target's rows for a config as its child wrote them.
std::vector<CompileRow> joinTargets(const std::vector<TargetOutcome>& outcomes,
                                    const std::vector<std::string>& config_order);

}  // namespace texbench
