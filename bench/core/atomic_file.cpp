#include "core/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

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

}  // namespace texbench
