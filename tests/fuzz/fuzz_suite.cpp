// Suite text: every line expanded (sweeps, groups, every field's parser and the technique's
// own checks), as `texbench run --suite FILE` reads it.
#include "fuzz_input.hpp"
#include "suite/config_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  fuzz::refusedOrAccepted([&] { expandSuite(builtinCatalog(), text, "fuzz.suite"); });
  return 0;
}
