// The small syntaxes of the command line and of the drivers' text, each a parser of outside
// input: the first byte picks one, the rest is its text. Command line: --filter patterns (RE2,
// matched against the text itself too), --steps, --size, --param, numbers, --seed, --cpus,
// --shard, ab's --base-args split into words, the UTF-8 check and the message quoting every
// error goes through. Drivers: a shader log's lines (file and line put back) and the Intel
// compiler's statistics notes (KHR_debug).
#include "compile/compiler_notes.hpp"
#include "core/cpu_placement.hpp"
#include "core/errors.hpp"
#include "core/parse.hpp"
#include "core/pattern.hpp"
#include "fuzz_input.hpp"
#include "gl/shader_log.hpp"
#include "suite/suites.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  if (size == 0) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  switch (data[0] % 12) {
    case 0:
      fuzz::refusedOrAccepted([&] {
        // PATTERN NUL NAME (no NUL: the text is both): matching may not recurse either.
        const std::size_t nul = text.find('\0');
        const Pattern p("--filter", text.substr(0, nul));
        p.search(nul == std::string::npos ? text : text.substr(nul + 1));
        p.search("pom:mesh=plane:tess=16:steps=16,5:view=45");
      });
      break;
    case 1: fuzz::refusedOrAccepted([&] { parseSteps(text); }); break;
    case 2: fuzz::refusedOrAccepted([&] { parseSize(text); }); break;
    case 3: fuzz::refusedOrAccepted([&] { parseParam(text); }); break;
    case 4: fuzz::refusedOrAccepted([&] { parseNumber("--x", text); }); break;
    case 5: fuzz::refusedOrAccepted([&] { parseSeed("--seed", text); }); break;
    case 6: fuzz::refusedOrAccepted([&] { parseCpuList("--cpus", text); }); break;
    case 7: fuzz::refusedOrAccepted([&] { parseShard(text); }); break;
    case 8: fuzz::refusedOrAccepted([&] { splitArguments("--base-args", text); }); break;
    case 9:
      firstNonUtf8(text);
      quoteValue(text);
      printableMessage(text, 600);
      break;
    case 10: {
      const std::string files[] = {"common/height.glsl", "relief.frag"};
      annotateShaderLog(text, files);
      break;
    }
    default: parseCompilerNote(text); break;
  }
  return 0;
}
