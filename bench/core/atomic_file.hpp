#pragma once
// A file that a reader sees whole or not at all: written beside its final name, checked after
// it is closed (a full disk shows at close for a small file), then renamed over it.
#include <string>
#include <utility>
#include <vector>

namespace texbench {

// Throws WriteError (exit 1: the command failed, its input was fine) naming the path when any
// step fails; the temporary is removed then.
void writeFileAtomically(const std::string& path, const std::string& text);

// Several files that readers take as one (a frontier dir's frontier.csv and frontier.json):
// every one written to its temporary first, each checked, and only then the renames, so that a
// full disk or a failed write leaves the old set whole. What is staged and not committed (an
// error, an exception) is removed by the destructor.
class FileSet {
 public:
  FileSet() = default;
  FileSet(const FileSet&) = delete;
  FileSet& operator=(const FileSet&) = delete;
  ~FileSet();
  // Writes `text` to path's temporary. Throws WriteError naming the path (the set's other
  // temporaries are removed then, by the destructor).
  void stage(const std::string& path, const std::string& text);
  // Renames every staged file over its name, in the order staged. Throws WriteError.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // (temporary, final name)
};

// The temporaries an earlier writer of `names` in `dir` left (killed between writing and
// renaming: "frontier.csv.tmp1234"), removed. Their writer is gone once a new one owns the dir.
void removeStaleTemporaries(const std::string& dir, const std::vector<std::string>& names);

// Where a command will write, checked before it starts (issue 42: a device or a FIFO given as an
// output was called "not empty", and an image's temporary was made beside /dev/null). `flag`
// names the option in the message ("--out"). Throws UsageError, one line.
// A directory: a new name, or an empty directory (through links); not a file, a device, a FIFO,
// a socket or a link to nothing.
void requireNewOrEmptyDir(const std::string& flag, const std::string& dir);
// One file: a new name, or a regular file to replace; not a directory, a device, a FIFO or a
// socket.
void requireFileTarget(const std::string& flag, const std::string& path);

}  // namespace texbench
