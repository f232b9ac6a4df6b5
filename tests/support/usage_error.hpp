#pragma once
// The message a call refuses its input with (texbench's UsageError), or "" when it accepts it:
// for tests that check what a refusal says, not only that it happens.
#include <functional>
#include <string>

#include "core/errors.hpp"

namespace texbench::testing {

inline std::string usageError(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace texbench::testing
