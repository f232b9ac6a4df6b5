// Image files through texbench's wrapper of OpenImageIO, as --texture PATH loads them (the
// extension picks the reader: the first byte of the input chooses among PNG, JPEG, EXR, TGA),
// under a small memory budget.
#include "fuzz_input.hpp"
#include "textures/texture_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".png", ".jpg", ".exr", ".tga"};
  const std::string path =
      fuzz::scratchFile(std::string("image") + kExtensions[data[0] % 4], fuzz::text(data + 1, size - 1));
  MemoryBudget budget;
  budget.bytes = std::uint64_t{64} << 20;
  fuzz::refusedOrAccepted([&] {
    TextureSpec spec;
    spec.source = path;
    loadTexture(spec, budget);
  });
  return 0;
}
