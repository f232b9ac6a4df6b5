#include "textures/image_io.hpp"

#include <OpenImageIO/imageio.h>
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

std::unique_ptr<OIIO::ImageInput> openInput(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw UsageError("image '" + path + "' does not exist");
  // What it is, said (a FIFO would block OpenImageIO's open for ever), and bounded by its size.
  requireRegularInput(path);
  std::unique_ptr<OIIO::ImageInput> in;
  {
    const QuietStderr quiet;
    in = OIIO::ImageInput::open(path);
  }
  if (!in) throw UsageError("cannot read image '" + path + "': " + oneLine(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw UsageError("image '" + path + "' has no pixels");
  return in;
}

// Why the file just written does not read back whole at its size, or "" when it does.
std::string unreadableReason(const std::string& path, int width, int height) {
  std::unique_ptr<OIIO::ImageInput> in;
  {
    const QuietStderr quiet;
    in = OIIO::ImageInput::open(path);
  }
  if (!in) return "it does not read back: " + OIIO::geterror();
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width != width || spec.height != height) return "it reads back at another size";
  std::vector<float> pixels(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                            static_cast<std::size_t>(spec.nchannels));
  bool ok = false;
  {
    const QuietStderr quiet;
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  }
  return ok ? "" : "it does not read back whole: " + in->geterror();
}

// Writes through a temporary in the target's directory, renamed into place on success.
void writeAtomically(const std::string& path, int width, int height, int channels, OIIO::TypeDesc file_type,
                     OIIO::TypeDesc memory_type, const void* pixels) {
  const std::filesystem::path target(path);
  // Renaming over a directory fails only after the work: a bad path, said before (exit 2).
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec))
    throw UsageError("cannot write image " + quoteValue(path, 200) + ": it is a directory; give a file name");
  // A device or a FIFO would have the temporary made beside it (in /dev) and then renamed over it.
  requireFileTarget("image", path);
  // The extension stays last so that OpenImageIO picks the format from the temporary's name too.
  std::filesystem::path temp = target;
  // (Built with append: GCC 12 misreports "literal" + string here as an overlapping memcpy.)
  temp.replace_filename(std::string(".")
                            .append(target.stem().string())
                            .append(".tmp")
                            .append(std::to_string(::getpid()))
                            .append(target.extension().string()));
  auto out = OIIO::ImageOutput::create(temp.string());
  if (!out) throw UsageError("cannot write image '" + path + "': " + oneLine(OIIO::geterror()));
  const auto fail = [&](const std::string& why) {
    std::remove(temp.string().c_str());
    throw WriteError("cannot write image '" + path + "': " + oneLine(why));
  };
  const OIIO::ImageSpec spec(width, height, channels, file_type);
  // A file that cannot be created (no such directory, not writable) is a bad path, exit 2; one
  // that cannot be written once open (a full disk) is a failed run, exit 1.
  if (!out->open(temp.string(), spec))
    throw UsageError("cannot write image '" + path + "': " + oneLine(out->geterror()));
  if (!(out->write_image(memory_type, pixels) && out->close())) fail(out->geterror());
  // OpenImageIO's PNG writer can report success for a file the disk had no room for (a 0-byte
  // PNG, measured on a full tmpfs): the file is read back whole before it takes the name.
  if (const std::string why = unreadableReason(temp.string(), width, height); !why.empty())
    fail(why + " (disk full?)");
  std::filesystem::rename(temp, target, ec);
  if (ec) fail(ec.message());
}

}  // namespace

void writeImage(const Image& image, const std::string& path) {
  writeAtomically(path, image.width, image.height, 4, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8,
                  image.rgba.data());
}

void writeImage(const FloatImage& image, const std::string& path) {
  const bool exr = lowerExtension(path) == ".exr";
  if (exr) {
    writeAtomically(path, image.width, image.height, image.channels, OIIO::TypeDesc::HALF,
                    OIIO::TypeDesc::FLOAT, image.data.data());
    return;
  }
  std::vector<float> clamped(image.data);
  for (float& v : clamped) v = std::clamp(v, 0.0f, 1.0f);
  writeAtomically(path, image.width, image.height, image.channels, OIIO::TypeDesc::UINT16,
                  OIIO::TypeDesc::FLOAT, clamped.data());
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
  auto in = openInput(path);
  const OIIO::ImageSpec& spec = in->spec();
  if (check_header) check_header(spec.width, spec.height, spec.nchannels);
  FloatImage image(spec.width, spec.height, spec.nchannels);
  bool ok = false;
  {
    const QuietStderr quiet;
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data.data());
  }
  if (!ok) {
    throw UsageError("cannot read image '" + path + "': " + oneLine(in->geterror()));
  }
  return image;
}

}  // namespace texbench
