// nouveau's KHR_debug SHADER_INFO messages as `texbench compile` reads them on NVIDIA's targets:
// each line of the input one message, through parseNouveauNote and then the rows a config gets
// from them (compileRows, the nvidia dialect), as the linked and as the drawn notes; the rows then
// through compile.csv's writer and reader, the gate and the claims. The driver is not a user, but
// a message texbench does not know must become an unreported row, never a crash.
#include <sstream>

#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/compile_result.hpp"
#include "compile/compiler_notes.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  std::istringstream in(fuzz::text(data, size));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    parseNouveauNote(line);
    parseCompilerNote(line);
  }
  const CompiledConfig config{"relief:view=45", "relief", "uniform", 10, 5,
                              {{ShaderStage::vertex, ShaderStage::fragment}, {ShaderStage::vertex, ShaderStage::tess_control,
                                                                              ShaderStage::tess_evaluation, ShaderStage::fragment}}};
  const std::vector<PassNotes> notes{{lines, {}}, {{}, lines}};
  const std::vector<CompileRow> rows = compileRows(config, "tu102", notes, "nvidia");
  const std::string path = fuzz::scratchFile("nouveau/compile.csv", compileCsv(rows));
  fuzz::refusedOrAccepted([&] {
    const std::vector<CompileRow> back = readCompileCsv(path);
    compareCompileRuns(rows, back, {});
    judgeCompileClaims(back);
  });
  return 0;
}
