#pragma once
// Reading a file that came from outside (a run directory's CSV and JSON, a suite, a mesh, a
// stacks list, a child's report): whole, in one place, under the rules issue 28's probe showed
// every reader needs. A regular file only: opening a FIFO blocks for ever and /dev/zero never
// ends (both through a symbolic link as well). Bounded by the file's size before a byte is read,
// so that a reader never asks for more memory than the limit it states.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace texbench {

// What texbench reads of one file at most: far above anything it writes (a default run's
// samples.csv is 3 MB, the full suite's about 30 MB), and small enough that what a parser builds
// from it (a CSV row of empty fields takes some 30 times its bytes) fits the machine's memory.
// A mesh is bounded by inspect's and run's memory budget instead (obj_import.cpp).
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;  // 256 MiB
// A JSON document texbench writes is a few KB (meta.json, compile.json's per-target summary).
inline constexpr std::size_t kMaxJsonBytes = std::size_t{64} << 20;  // 64 MiB

// The file's bytes. Throws UsageError, one line naming `path`: missing or unreadable (with the
// system's reason), not a regular file (saying what it is: a directory, a FIFO, a device, a
// socket), or larger than `max_bytes` (both sizes said).
std::string readInputFile(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// The same checks without reading, for files a library opens itself (OpenImageIO's images):
// throws as readInputFile would.
void requireRegularInput(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// "FIFO", "directory", "symbolic link", ... : what an error says a path is.
std::string_view fileKind(std::filesystem::file_type type);

}  // namespace texbench
