#include "textures/image_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "textures/image_module.hpp"

namespace texbench {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// libpng prints its own "libpng error: ..." lines to stderr on a corrupt file before OpenImageIO
// returns the error, which would break texbench's one-line error rule. While a file is decoded
// stderr points at /dev/null; the error itself still comes back through OIIO's geterror.
class QuietStderr {
 public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    ::dup2(saved_, 2);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

// The module's reason for a failure (its error buffer).
struct Reason {
  char text[512] = {};
  std::string str() const { return oneLine(text); }
};

// An image file open for reading through the module, closed when it goes.
class Input {
 public:
  Input(const TexbenchImageCodec& codec, const std::string& path, Reason& why) : codec_(codec) {
    const QuietStderr quiet;
    handle_ = codec_.open_input(path.c_str(), &width, &height, &channels, why.text, sizeof why.text);
  }
  ~Input() {
    if (handle_) codec_.close_input(handle_);
  }
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;
  explicit operator bool() const { return handle_ != nullptr; }
  bool readFloats(float* pixels, Reason& why) {
    const QuietStderr quiet;
    return codec_.read_floats(handle_, pixels, why.text, sizeof why.text) == 0;
  }
  int width = 0, height = 0, channels = 0;

 private:
  const TexbenchImageCodec& codec_;
  void* handle_ = nullptr;
};

std::size_t valuesOf(int width, int height, int channels) {
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels);
}

// Why the file just written does not read back whole at its size, or "" when it does.
std::string unreadableReason(const TexbenchImageCodec& codec, const std::string& path, int width, int height) {
  Reason why;
  Input in(codec, path, why);
  if (!in) return "it does not read back: " + why.str();
  if (in.width != width || in.height != height) return "it reads back at another size";
  std::vector<float> pixels(valuesOf(in.width, in.height, in.channels));
  return in.readFloats(pixels.data(), why) ? "" : "it does not read back whole: " + why.str();
}

// Writes through a temporary in the target's directory, renamed into place on success.
void writeAtomically(const std::string& path, int width, int height, int channels, TexbenchPixelType file_type,
                     TexbenchPixelType memory_type, const void* pixels) {
  const std::filesystem::path target(path);
  // Renaming over a directory fails only after the work: a bad path, said before (exit 2).
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec))
    throw UsageError("cannot write image " + quoteValue(path, 200) + ": it is a directory; give a file name");
  // A device or a FIFO would have the temporary made beside it (in /dev) and then renamed over it.
  requireFileTarget("image", path);
  const TexbenchImageCodec& codec = imageCodec();
  // The extension stays last so that OpenImageIO picks the format from the temporary's name too.
  std::filesystem::path temp = target;
  // (Built with append: GCC 12 misreports "literal" + string here as an overlapping memcpy.)
  temp.replace_filename(std::string(".")
                            .append(target.stem().string())
                            .append(".tmp")
                            .append(std::to_string(::getpid()))
                            .append(target.extension().string()));
  const auto fail = [&](const std::string& why) {
    std::remove(temp.string().c_str());
    throw WriteError("cannot write image '" + path + "': " + oneLine(why));
  };
  Reason why;
  const int status = codec.write_pixels(temp.string().c_str(), width, height, channels, file_type, memory_type, pixels,
                                        why.text, sizeof why.text);
  // A file that cannot be created (an unknown format, no such directory, not writable) is a bad
  // path, exit 2; one that cannot be written once open (a full disk) is a failed run, exit 1.
  if (status == kTexbenchCannotCreate) {
    std::remove(temp.string().c_str());
    throw UsageError("cannot write image '" + path + "': " + why.str());
  }
  if (status != kTexbenchWritten) fail(why.str());
  // OpenImageIO's PNG writer can report success for a file the disk had no room for (a 0-byte
  // PNG, measured on a full tmpfs): the file is read back whole before it takes the name.
  if (const std::string reason = unreadableReason(codec, temp.string(), width, height); !reason.empty())
    fail(reason + " (disk full?)");
  std::filesystem::rename(temp, target, ec);
  if (ec) fail(ec.message());
}

}  // namespace

void writeImage(const Image& image, const std::string& path) {
  writeAtomically(path, image.width, image.height, 4, kTexbenchUint8, kTexbenchUint8, image.rgba.data());
}

void writeImage(const FloatImage& image, const std::string& path) {
  const bool exr = lowerExtension(path) == ".exr";
  if (exr) {
    writeAtomically(path, image.width, image.height, image.channels, kTexbenchHalf, kTexbenchFloat,
                    image.data.data());
    return;
  }
  std::vector<float> clamped(image.data);
  for (float& v : clamped) v = std::clamp(v, 0.0f, 1.0f);
  writeAtomically(path, image.width, image.height, image.channels, kTexbenchUint16, kTexbenchFloat,
                  clamped.data());
}

Image readImage(const std::string& path) {
  const FloatImage f = readFloatImage(path);
  Image image = Image::blank(f.width, f.height);
  const int n = f.channels;
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      std::uint8_t* dst = image.pixel(x, y);
      dst[0] = toUnorm8(f.at(x, y, 0));
      dst[1] = toUnorm8(f.at(x, y, n >= 3 ? 1 : 0));
      dst[2] = toUnorm8(f.at(x, y, n >= 3 ? 2 : 0));
      dst[3] = n == 4 ? toUnorm8(f.at(x, y, 3)) : n == 2 ? toUnorm8(f.at(x, y, 1)) : 255;
    }
  }
  return image;
}

FloatImage readFloatImage(const std::string& path, const std::function<void(int, int, int)>& check_header) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw UsageError("image '" + path + "' does not exist");
  // What it is, said (a FIFO would block OpenImageIO's open for ever), and bounded by its size.
  requireRegularInput(path);
  Reason why;
  Input in(imageCodec(), path, why);
  if (!in) throw UsageError("cannot read image '" + path + "': " + why.str());
  if (in.width <= 0 || in.height <= 0 || in.channels <= 0) throw UsageError("image '" + path + "' has no pixels");
  if (check_header) check_header(in.width, in.height, in.channels);
  FloatImage image(in.width, in.height, in.channels);
  if (!in.readFloats(image.data.data(), why)) throw UsageError("cannot read image '" + path + "': " + why.str());
  return image;
}

}  // namespace texbench
