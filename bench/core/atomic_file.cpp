#include "core/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  std::ofstream out(temp, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    std::remove(temp.c_str());
    throw WriteError("cannot write '" + path + "' (disk full or not writable?)");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw WriteError("cannot write '" + path + "': " + ec.message());
  }
}

void requireNewOrEmptyDir(const std::string& flag, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    if (fs::is_symlink(fs::symlink_status(dir, ec)))
      throw UsageError(flag + " " + dir + " is a symbolic link to nothing; give a new directory");
    return;
  }
  if (!fs::is_directory(st))
    throw UsageError(flag + " " + dir + " is a " + std::string(fileKind(st.type())) + ", not a directory; give a new directory");
  if (!fs::is_empty(dir, ec)) throw UsageError(flag + " " + dir + " exists and is not empty; choose a new directory");
}

void requireFileTarget(const std::string& flag, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw UsageError(flag + " " + path + " is a " + std::string(fileKind(st.type())) + "; give a file name");
}

}  // namespace texbench
