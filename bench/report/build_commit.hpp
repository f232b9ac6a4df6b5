#pragma once
// The commit this binary was built from, taken when it was built (cmake/build_commit_script.cmake
// writes the definition): what a run files its frame times under in a history.
#include <string_view>

namespace texbench {

struct BuildCommit {
  std::string_view id;    // HEAD's 12-character hash; "unknown" outside a git checkout
  bool dirty = false;     // tracked files differed from it: the binary is no commit's
  std::string_view time;  // its committer date, ISO 8601; "" when unknown
};

BuildCommit buildCommit();

}  // namespace texbench
