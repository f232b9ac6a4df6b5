#include "textures/image_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {
namespace {

std::string besideExecutable() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : (exe.parent_path() / kImageModuleName).string();
}

// The module of a candidate path, or why it is not one.
struct Loaded {
  const TexbenchImageCodec* codec = nullptr;
  std::string why;
};

Loaded load(const std::string& path) {
  // A regular file only, judged before dlopen opens it: the loader's open() of a FIFO blocks
  // until a writer comes (for ever, and past SIGTERM), a directory or a device is never a
  // library (issue 47). The check opens without blocking (core/input_file.hpp).
  try {
    requireRegularInput(path);
  } catch (const UsageError& e) {
    return {nullptr, e.what()};
  }
  // RTLD_LOCAL: OpenImageIO's symbols stay the module's. Never unloaded: OpenImageIO keeps
  // plugins and threads that outlive any one call.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = ::dlerror();
    return {nullptr, e ? e : "dlopen failed"};
  }
  using Entry = const TexbenchImageCodec* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, kTexbenchImageSymbol));
  if (!entry) return {nullptr, std::string("it has no ") + kTexbenchImageSymbol + "; it is not texbench's image module"};
  const TexbenchImageCodec* codec = entry();
  if (!codec || codec->abi != kTexbenchImageAbi)
    return {nullptr, "it is of another texbench build (image ABI " + std::to_string(codec ? codec->abi : -1) +
                         ", this texbench's " + std::to_string(kTexbenchImageAbi) + ")"};
  return {codec, ""};
}

Loaded find() {
  std::string tried;
  for (const std::string& path : imageModuleCandidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    Loaded l = load(path);
    if (l.codec) return l;
    // One that is there but broken is the answer: say why, rather than fall back past it.
    return {nullptr, "texbench's image module " + path + " does not load: " + l.why +
                         "; rebuild texbench (scripts/build release), or set TEXBENCH_IMAGE_MODULE to a good one"};
  }
  return {nullptr, std::string("image files need texbench's image module ") + kImageModuleName +
                       ", which is not there (looked in: " + tried +
                       "); keep it beside the texbench executable, or set TEXBENCH_IMAGE_MODULE"};
}

}  // namespace

std::vector<std::string> imageModuleCandidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("TEXBENCH_IMAGE_MODULE"); env && *env) {
    out.push_back(env);
    return out;  // named: that one, or an error naming it
  }
  if (std::string beside = besideExecutable(); !beside.empty()) out.push_back(beside);
#ifdef TEXBENCH_IMAGE_MODULE_BUILT_AT
  if (out.empty() || out.front() != TEXBENCH_IMAGE_MODULE_BUILT_AT) out.push_back(TEXBENCH_IMAGE_MODULE_BUILT_AT);
#endif
  return out;
}

void requireImageModule() {
  imageCodec();
}

const TexbenchImageCodec& imageCodec() {
  // Loaded once a process, on first use (a magic static: thread-safe); a failure is said each
  // time it is asked for, the same line.
  static const Loaded module = find();
  if (!module.codec) throw ModuleError(module.why);
  return *module.codec;
}

}  // namespace texbench
