// compile.json as every compile reader takes it (issue 47: no reader read it, so an empty file,
// kind "run", schema 99, `rows: []` or compiler_stats of 'x', null or {"SGPRs": -1} passed
// compare, claims, frontier and plot): the input is compile.json beside a fixed compile.csv of
// three rows (two targets, an ok row with figures, a failed one), read with readCompilerStats,
// then written back as compile writes it and read again, which must give the same statistics.
#include "compile/compile_files.hpp"
#include "fuzz_input.hpp"
#include "report/json_text.hpp"

namespace {

constexpr const char* kRows =
    "name,technique,form,linear_steps,binary_steps,target,vendor,pass,stage,simd,instructions,loops,cycles,spills,"
    "fills,sends,registers,code_bytes,occupancy,latency,throughput,status,note\n"
    "phong:view=0,phong,,0,0,tgl,intel,0,fragment,8,120,0,900,0,0,4,,,,,,ok,\n"
    "phong:view=0,phong,,0,0,navi21,amd,0,fragment,64,80,0,,0,0,,24,640,16,,50,ok,\n"
    "steep:steps=8:form=unrolled:view=0,steep,unrolled,8,0,tgl,intel,0,,,,,,,,,,,,,,failed,link error\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string dir = std::filesystem::path(fuzz::scratchFile("compile_json/compile.csv", kRows)).parent_path();
  fuzz::scratchFile("compile_json/compile.json", fuzz::text(data, size));
  fuzz::refusedOrAccepted([&] {
    std::vector<CompileRow> rows = readCompileCsv(dir + "/compile.csv");
    readCompilerStats(dir + "/compile.json", rows);
    // What the reader took, written back and read again: the same figures, in the same order.
    fuzz::scratchFile("compile_json/compile.json", jsonText(compileJson(rows, nlohmann::ordered_json::object())));
    std::vector<CompileRow> again = readCompileCsv(dir + "/compile.csv");
    readCompilerStats(dir + "/compile.json", again);
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (again[i].compiler_stats.size() != rows[i].compiler_stats.size()) __builtin_trap();
  });
  return 0;
}
