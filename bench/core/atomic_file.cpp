#include "core/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {

namespace {

std::string temporaryOf(const std::string& path) { return path + ".tmp" + std::to_string(::getpid()); }

// The text in path's temporary, closed and checked (a full disk shows at close); its name.
std::string writeTemporary(const std::string& path, const std::string& text) {
  const std::string temp = temporaryOf(path);
  std::ofstream out(temp, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    std::remove(temp.c_str());
    throw WriteError("cannot write '" + path + "' (disk full or not writable?)");
  }
  return temp;
}

void renameOver(const std::string& temp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw WriteError("cannot write '" + path + "': " + ec.message());
  }
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  renameOver(writeTemporary(path, text), path);
}

FileSet::~FileSet() {
  for (const auto& [temp, path] : staged_) std::remove(temp.c_str());
}

void FileSet::stage(const std::string& path, const std::string& text) {
  staged_.emplace_back(writeTemporary(path, text), path);
}

void FileSet::commit() {
  // Renames do not take space: once every temporary is whole, these do not fail for a full disk.
  while (!staged_.empty()) {
    const auto [temp, path] = staged_.front();
    staged_.erase(staged_.begin());
    renameOver(temp, path);
  }
}

void removeStaleTemporaries(const std::string& dir, const std::vector<std::string>& names) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    for (const std::string& name : names) {
      const std::string prefix = name + ".tmp";
      if (file.size() > prefix.size() && file.compare(0, prefix.size(), prefix) == 0 &&
          file.find_first_not_of("0123456789", prefix.size()) == std::string::npos) {
        std::error_code rm;
        fs::remove(it->path(), rm);
      }
    }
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
