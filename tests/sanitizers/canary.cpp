// The sanitizer build's own check (label sanitizers): each mode commits one fault on purpose in
// code of texbench's kind, and ctest expects the sanitizer's report of it. It fails if the
// options scripts/test sets, or a suppression in lsan.supp, would let such a fault pass.
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

// Volatile so that the compiler cannot fold the fault away at -O1.
volatile int g_index = 4;
volatile double g_huge = 1e300;

int leak() {
  // A vector of texbench's through libstdc++'s allocator, never freed: the stack LeakSanitizer
  // records holds operator new, the allocator and this file, none of them suppressed.
  auto* samples = new std::vector<double>(1000, 1.0);
  std::printf("%zu\n", samples->size());
  samples = nullptr;
  return 0;
}

int heapOverflow() {
  const auto values = std::make_unique<int[]>(4);
  return values[g_index];  // one past the end
}

int floatCast() {
  return static_cast<int>(g_huge);  // undefined: beyond int's range (float-cast-overflow)
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "leak") return leak();
  if (mode == "heap-overflow") return heapOverflow();
  if (mode == "float-cast") return floatCast();
  std::fprintf(stderr, "canary: unknown mode '%s'; use leak, heap-overflow or float-cast\n", mode.c_str());
  return 2;
}
