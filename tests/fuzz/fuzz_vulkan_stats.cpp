// What a Vulkan driver says of a pipeline, as `texbench compile`'s Vulkan back end reads it: the
// input is executables, one a paragraph ("name|stages|subgroup size" then "statistic=value" lines;
// stages as letters v, c, e, g, f), read for each vendor's names (RADV's, ANV's, any other's by
// their words) into compile rows, and those through compile.csv's writer and reader, the gate and
// the claims. After a line "@@", the rest is SPIR-V words (little-endian) for unifyBindings, which
// may refuse damaged words only with ShaderError. Nothing may crash or trip a sanitizer.
#include <charconv>
#include <cstring>
#include <sstream>

#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/vulkan/spirv_bindings.hpp"
#include "compile/vulkan/vulkan_rows.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace texbench;

std::vector<ShaderStage> stagesOf(const std::string& letters) {
  std::vector<ShaderStage> out;
  for (char c : letters) {
    if (c == 'v') out.push_back(ShaderStage::vertex);
    if (c == 'c') out.push_back(ShaderStage::tess_control);
    if (c == 'e') out.push_back(ShaderStage::tess_evaluation);
    if (c == 'g') out.push_back(ShaderStage::geometry);
    if (c == 'f') out.push_back(ShaderStage::fragment);
  }
  return out;
}

std::vector<Executable> executables(const std::string& text) {
  std::vector<Executable> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t eq = line.find('=');
    if (line.find('|') != std::string::npos && eq == std::string::npos) {
      Executable e;
      std::istringstream fields(line);
      std::string stages, width;
      std::getline(fields, e.name, '|');
      std::getline(fields, stages, '|');
      std::getline(fields, width, '|');
      e.stages = stagesOf(stages);
      std::from_chars(width.data(), width.data() + width.size(), e.subgroup_size);
      out.push_back(std::move(e));
    } else if (eq != std::string::npos && !out.empty()) {
      const std::string value = line.substr(eq + 1);
      double v = 0;
      std::from_chars(value.data(), value.data() + value.size(), v);
      out.back().stats.push_back({line.substr(0, eq), v, value});
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text(data, size);
  const std::size_t sep = text.find("\n@@\n");
  const std::vector<Executable> exes = executables(text.substr(0, sep));
  const CompiledConfig config{"relief:view=45", "relief", "uniform", 10, 5,
                              {{ShaderStage::vertex, ShaderStage::tess_control, ShaderStage::tess_evaluation,
                                ShaderStage::geometry, ShaderStage::fragment}}};
  for (const char* vendor : {"amd", "intel", "nvidia"}) {
    for (const Executable& e : exes) executableStats(e, vendor);
    const std::vector<CompileRow> rows = vulkanPassRows(config, "navi21", vendor, 0, exes);
    for (const CompileRow& r : rows) isPrimaryProgram(r, rows);
    const std::string path = fuzz::scratchFile("vulkan/compile.csv", compileCsv(rows));
    fuzz::refusedOrAccepted([&] {
      const std::vector<CompileRow> back = readCompileCsv(path);
      compareCompileRuns(rows, back, {});
      judgeCompileClaims(back);
    });
  }
  if (sep != std::string::npos) {
    const std::string bytes = text.substr(sep + 4);
    std::vector<std::uint32_t> words(bytes.size() / 4);
    if (!words.empty()) std::memcpy(words.data(), bytes.data(), words.size() * 4);
    std::vector<SpirvStage> stages{{ShaderStage::fragment, words}, {ShaderStage::vertex, words}};
    try {
      unifyBindings(stages);
    } catch (const ShaderError&) {
      // damaged words, refused as the back end refuses them
    }
  }
  return 0;
}
