// The tilers' KHR_debug SHADER_INFO lines as `texbench compile` reads them on the mobile targets
// (freedreno, panfrost, v3d, etnaviv): the input's first byte picks the driver, each further line
// is one message, through parseTilerNote and then the rows a config gets from them (compileRows
// in that maker's dialect, at a wave width, binning rows included), as the linked and as the drawn
// notes; the rows then through compile.csv's writer and reader (Arm's fractional cycles and all),
// the gate and the claims. A line texbench does not know must become an unreported row, never a
// crash.
#include <sstream>

#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/compile_result.hpp"
#include "compile/mobile_notes.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  if (size == 0) return 0;
  constexpr TilerDriver kDrivers[] = {TilerDriver::freedreno, TilerDriver::panfrost, TilerDriver::v3d,
                                      TilerDriver::etnaviv};
  constexpr const char* kVendors[] = {"qualcomm", "arm", "broadcom", "vivante"};
  constexpr const char* kTargets[] = {"a530", "g52", "v3d42", "a530"};  // vivante has none: a530's row is refused
  const std::size_t pick = data[0] % 4;
  std::istringstream in(fuzz::text(data + 1, size - 1));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    parseTilerNote(line, kDrivers[pick]);
  }
  const CompiledConfig config{"relief:view=45", "relief", "uniform", 10, 5,
                              {{ShaderStage::vertex, ShaderStage::fragment}, {ShaderStage::vertex, ShaderStage::fragment}}};
  const std::vector<PassNotes> notes{{lines, {}}, {{}, lines}};
  const std::vector<CompileRow> rows = compileRows(config, kTargets[pick], notes, kVendors[pick], 16);
  const std::string path = fuzz::scratchFile("tiler/compile.csv", compileCsv(rows));
  fuzz::refusedOrAccepted([&] {
    const std::vector<CompileRow> back = readCompileCsv(path);
    compareCompileRuns(rows, back, {});
    judgeCompileClaims(back);
  });
  return 0;
}
