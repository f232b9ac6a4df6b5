#include "textures/image_io.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/errors.hpp"

namespace texbench {

void writeImage(const Image& image, const std::string& path) {
  const std::filesystem::path target(path);
  // Keep the extension last so OpenImageIO picks the format from the temporary's name too.
  std::filesystem::path temp = target;
  temp.replace_filename("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                        target.extension().string());
  auto out = OIIO::ImageOutput::create(temp.string());
  if (!out) throw UsageError("cannot write image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  const bool ok = out->open(temp.string(), spec) &&
                  out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data()) && out->close();
  if (!ok) {
    const std::string why = out->geterror();
    std::remove(temp.string().c_str());
    throw UsageError("cannot write image '" + path + "': " + oneLine(why));
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::remove(temp.string().c_str());
    throw UsageError("cannot write image '" + path + "': " + ec.message());
  }
}

Image readImage(const std::string& path) {
  if (!std::filesystem::exists(path)) throw UsageError("image '" + path + "' does not exist");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw UsageError("cannot read image '" + path + "': " + oneLine(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw UsageError("image '" + path + "' has no pixels");
  }
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
    throw UsageError("cannot read image '" + path + "': " + oneLine(in->geterror()));
  }
  Image image{spec.width, spec.height,
              std::vector<std::uint8_t>(static_cast<std::size_t>(spec.width) * spec.height * 4)};
  const int n = spec.nchannels;
  for (std::size_t p = 0; p < static_cast<std::size_t>(spec.width) * spec.height; ++p) {
    const std::uint8_t* src = &raw[p * n];
    std::uint8_t* dst = &image.rgba[p * 4];
    dst[0] = src[0];
    dst[1] = n >= 3 ? src[1] : src[0];
    dst[2] = n >= 3 ? src[2] : src[0];
    dst[3] = n == 4 ? src[3] : (n == 2 ? src[1] : 255);
  }
  return image;
}

}  // namespace texbench
