#pragma once
// The boundary between texbench and its image module, libtexbench_image.so (oiio_codec.cpp),
// which texbench loads the first time an image file is read or written (image_module.cpp).
// Why a module: OpenImageIO maps some 260 shared libraries (OpenCV, GDAL, HDF5, ffmpeg, ...),
// 0.41 s and 130 MB of every start here, and most commands never touch an image file.
// Plain C across it: ints, chars and buffers only, so no exception, allocator or C++ type has
// to be shared between the two sides.
#include <cstddef>

extern "C" {

enum TexbenchPixelType { kTexbenchUint8 = 0, kTexbenchUint16 = 1, kTexbenchHalf = 2, kTexbenchFloat = 3 };

// What write_pixels returns besides 0: the file could not be made (a bad path: the caller's
// input), or failed once open (a full disk: the run's failure).
enum TexbenchWriteStatus { kTexbenchWritten = 0, kTexbenchCannotCreate = 1, kTexbenchWriteFailed = 2 };

struct TexbenchImageCodec {
  int abi;  // kTexbenchImageAbi of the module's build; texbench refuses another
  // Opens an image file and reads its header; nullptr with the reason in `error` (one line,
  // cut to error_size) when it cannot.
  void* (*open_input)(const char* path, int* width, int* height, int* channels, char* error, std::size_t error_size);
  // The first subimage whole, every channel, as floats (8- and 16-bit files mapped to [0, 1]):
  // width * height * channels values. 0, or -1 with the reason.
  int (*read_floats)(void* input, float* pixels, char* error, std::size_t error_size);
  void (*close_input)(void* input);
  // Writes `pixels` (of memory_type) as file_type into `path`, its format from the extension,
  // and closes it: a TexbenchWriteStatus, with the reason where it is not kTexbenchWritten.
  int (*write_pixels)(const char* path, int width, int height, int channels, int file_type, int memory_type,
                      const void* pixels, char* error, std::size_t error_size);
};

// The one symbol the module exports.
const TexbenchImageCodec* texbench_image_codec(void);

}  // extern "C"

inline constexpr int kTexbenchImageAbi = 1;
inline constexpr const char* kTexbenchImageSymbol = "texbench_image_codec";
