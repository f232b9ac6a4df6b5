// OBJ files: the strict validator, then tinyobjloader through importObj, under a small memory
// budget so that a valid but huge mesh is refused, not allocated.
#include "fuzz_input.hpp"
#include "geometry/obj_import.hpp"
#include "geometry/obj_validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  fuzz::refusedOrAccepted([&] { validateObj("fuzz.obj", text); });
  const std::string path = fuzz::scratchFile("mesh.obj", text);
  MemoryBudget budget;
  budget.bytes = std::uint64_t{64} << 20;
  fuzz::refusedOrAccepted([&] { importObj(path, budget); });
  return 0;
}
