#pragma once
// A file that a reader sees whole or not at all: written beside its final name, checked after
// it is closed (a full disk shows at close for a small file), then renamed over it.
#include <string>

namespace texbench {

// Throws WriteError (exit 1: the command failed, its input was fine) naming the path when any
// step fails; the temporary is removed then.
void writeFileAtomically(const std::string& path, const std::string& text);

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
