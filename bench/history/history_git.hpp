#pragma once
// What the repository knows of commits: their order, for a history's x axis, and the hash and
// time a name (HEAD~3, a tag) stands for. Asks git (a child process); a directory that is no git
// repository, or a machine without git, knows nothing and the history keeps the order added.
#include <map>
#include <optional>
#include <string>

namespace texbench {

// Every commit reachable from HEAD in `repo`, oldest first (topological), by its 12-digit id.
std::map<std::string, long long> commitPositions(const std::string& repo);

struct ResolvedCommit {
  std::string id;    // 12 hex digits
  std::string time;  // committer date, ISO 8601
};
// What `name` names in `repo` (git rev-parse NAME^{commit}); nullopt when git does not know it.
std::optional<ResolvedCommit> resolveCommit(const std::string& repo, const std::string& name);

}  // namespace texbench
