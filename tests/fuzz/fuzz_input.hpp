#pragma once
// What the fuzz targets share: the input as text, a scratch directory of the process's own
// for parsers that read files (OBJ import, run directories, images), and the rule of every
// target: a parser of outside input may refuse it only with texbench's UsageError (the one-line
// error a user sees, exit 2); any other exception, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"

namespace texbench::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// This process's scratch directory, made on first use and removed when the process exits
// normally (libFuzzer's and the replay's ends both do), so campaigns leave no directories behind.
class ScratchDirectory {
 public:
  ScratchDirectory()
      : path_(std::filesystem::temp_directory_path() / ("texbench-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// DIR/name written with `bytes`, its folders made; DIR is this process's. A file that cannot be
// written aborts: a target whose input never reaches its parser fuzzes nothing (until issue 28
// the run_dir target wrote into a folder that did not exist, so readRun only ever saw "no run
// directory").
inline std::string scratchFile(const std::string& name, const std::string& bytes) {
  static const ScratchDirectory dir;
  const std::filesystem::path p = dir.path() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) std::abort();
  return p.string();
}

// Runs `parse`; refusing the input with a UsageError is the expected outcome for bad input.
template <class Parse>
void refusedOrAccepted(Parse&& parse) {
  try {
    parse();
  } catch (const UsageError&) {
  }
}

}  // namespace texbench::fuzz
