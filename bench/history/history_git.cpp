#include "history/history_git.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/child_process.hpp"

namespace texbench {
namespace {

std::string findGit() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/git";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// git's stdout, or nullopt when it cannot run or says no. Its output goes through a scratch
// file (runChild's log), removed after.
std::optional<std::string> git(const std::string& repo, const std::vector<std::string>& args) {
  const std::string exe = findGit();
  if (exe.empty()) return std::nullopt;
  char scratch[] = "/tmp/texbench-git-XXXXXX";
  const int fd = ::mkstemp(scratch);
  if (fd < 0) return std::nullopt;
  ::close(fd);
  std::vector<std::string> argv{exe, "-C", repo};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::string err = std::string(scratch) + ".err";
  std::optional<std::string> out;
  try {
    if (runChild(argv, scratch, 60, nullptr, 1, err).ok()) {
      std::ifstream in(scratch);
      std::stringstream text;
      text << in.rdbuf();
      out = text.str();
    }
  } catch (const std::exception&) {
    out.reset();
  }
  ::unlink(scratch);
  ::unlink(err.c_str());
  return out;
}

}  // namespace

std::map<std::string, long long> commitPositions(const std::string& repo) {
  std::map<std::string, long long> out;
  const std::optional<std::string> list = git(repo, {"rev-list", "--topo-order", "--reverse", "HEAD"});
  if (!list) return out;
  std::stringstream lines(*list);
  long long i = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.size() >= 12) out.emplace(line.substr(0, 12), i++);
  return out;
}

std::optional<ResolvedCommit> resolveCommit(const std::string& repo, const std::string& name) {
  const std::optional<std::string> text =
      git(repo, {"log", "-1", "--format=%H %cI", "--end-of-options", name + "^{commit}", "--"});
  if (!text) return std::nullopt;
  std::stringstream fields(*text);
  std::string hash, time;
  fields >> hash >> time;
  if (hash.size() != 40) return std::nullopt;
  return ResolvedCommit{hash.substr(0, 12), time};
}

}  // namespace texbench
