// libtexbench_image.so: texbench's image module, OpenImageIO behind image_codec.hpp's C table.
// It holds no policy (paths checked, atomic writes, error classes, stderr kept quiet): that is
// image_io.cpp's, in texbench itself; here only the library calls.
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <memory>
#include <string>

#include "textures/image_codec.hpp"

namespace {

void say(const std::string& why, char* error, std::size_t size) {
  if (size == 0) return;
  std::string line = why.empty() ? std::string("OpenImageIO gave no reason") : why;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  std::strncpy(error, line.c_str(), size - 1);
  error[size - 1] = '\0';
}

OIIO::TypeDesc typeOf(int t) {
  switch (t) {
    case kTexbenchUint8: return OIIO::TypeDesc::UINT8;
    case kTexbenchUint16: return OIIO::TypeDesc::UINT16;
    case kTexbenchHalf: return OIIO::TypeDesc::HALF;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

void* openInput(const char* path, int* width, int* height, int* channels, char* error, std::size_t size) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    say(OIIO::geterror(), error, size);
    return nullptr;
  }
  const OIIO::ImageSpec& spec = in->spec();
  *width = spec.width;
  *height = spec.height;
  *channels = spec.nchannels;
  return in.release();
}

int readFloats(void* input, float* pixels, char* error, std::size_t size) {
  auto* in = static_cast<OIIO::ImageInput*>(input);
  if (in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels)) return 0;
  say(in->geterror(), error, size);
  return -1;
}

void closeInput(void* input) { delete static_cast<OIIO::ImageInput*>(input); }

int writePixels(const char* path, int width, int height, int channels, int file_type, int memory_type,
                const void* pixels, char* error, std::size_t size) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    say(OIIO::geterror(), error, size);
    return kTexbenchCannotCreate;
  }
  const OIIO::ImageSpec spec(width, height, channels, typeOf(file_type));
  if (!out->open(path, spec)) {
    say(out->geterror(), error, size);
    return kTexbenchCannotCreate;
  }
  if (out->write_image(typeOf(memory_type), pixels) && out->close()) return kTexbenchWritten;
  say(out->geterror(), error, size);
  return kTexbenchWriteFailed;
}

constexpr TexbenchImageCodec kCodec{kTexbenchImageAbi, openInput, readFloats, closeInput, writePixels};

}  // namespace

extern "C" __attribute__((visibility("default"))) const TexbenchImageCodec* texbench_image_codec(void) {
  return &kCodec;
}
