#pragma once
// A file that a reader sees whole or not at all: written beside its final name, checked after
// it is closed (a full disk shows at close for a small file), then renamed over it.
#include <string>

namespace texbench {

// Throws WriteError (exit 1: the command failed, its input was fine) naming the path when any
// step fails; the temporary is removed then.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace texbench
