#pragma once
// Every context texbench can make on this machine (`texbench info --all`): the candidates
// (each EGL device, OSMesa with each Gallium driver), each probed by a child `texbench info`,
// because a process holds one context for life and Mesa reads GALLIUM_DRIVER once.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/backend.hpp"

namespace texbench {

struct StackProbe {
  StackRequest stack;
  std::string flags;            // the command-line flags that pick it
  std::string label;            // "softpipe (osmesa)", when available
  bool available = false;
  std::string reason;           // why not, when not available: the child's own one-line error
  nlohmann::ordered_json info;  // the child's `info --json`, when available
};

// The stacks to try, in the order they are listed; `notes` says what could not be enumerated
// (no EGL device API, say) without failing the listing.
std::vector<StackRequest> candidateStacks(std::vector<std::string>& notes);

// Runs `exe info FLAGS --json` with a deadline; a child that fails, crashes or hangs is an
// unavailable stack with its reason, never an exception.
// `tag` tells apart the files of probes run at once (their index).
StackProbe probeStack(const std::string& exe, const StackRequest& stack, double timeout_s = 90, std::size_t tag = 0);

}  // namespace texbench
