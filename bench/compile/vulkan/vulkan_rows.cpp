#include "compile/vulkan/vulkan_rows.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>

namespace texbench {
namespace {

struct Named {
  std::string_view name;
  Stat stat;
  double scale = 1;  // into compile.csv's unit (turnip's code size is in dwords)
};

// RADV 22.3 (radv_pipeline.c, and ACO's aco_statistic_info): spills of both register files add up.
constexpr std::array<Named, 8> kRadv{{
    {"Instructions", Stat::instructions},
    {"VGPRs", Stat::registers},
    {"Spilled SGPRs", Stat::spills},
    {"Spilled VGPRs", Stat::spills},
    {"Code size", Stat::code_bytes},
    {"Subgroups per SIMD", Stat::occupancy},
    {"Latency", Stat::latency},
    {"Inverse Throughput", Stat::throughput},
}};
// ANV and hasvk 22.3 (anv_pipeline.c): brw's figures under their own names.
constexpr std::array<Named, 6> kAnv{{
    {"Instruction Count", Stat::instructions},
    {"SEND Count", Stat::sends},
    {"Loop Count", Stat::loops},
    {"Cycle Count", Stat::cycles},
    {"Spill Count", Stat::spills},
    {"Fill Count", Stat::fills},
}};

// turnip 22.3 (tu_pipeline.c): ir3's figures; "Instruction Count" counts the nops (issue slots).
constexpr std::array<Named, 4> kTurnip{{
    {"Instruction Count", Stat::instructions},
    {"Code size", Stat::code_bytes, 4},
    {"Registers used", Stat::registers},
    {"Max Waves Per Core", Stat::occupancy},
}};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Another driver's statistic (the machine's own GPU): by the words in its name.
std::optional<Stat> byWords(std::string_view name) {
  const std::string n = lower(name);
  const auto has = [&n](const char* w) { return n.find(w) != std::string::npos; };
  if (has("spill")) return Stat::spills;
  if (has("instruction")) return Stat::instructions;
  if (has("register")) return Stat::registers;
  if (has("binary size") || has("code size")) return Stat::code_bytes;
  if (has("occupancy")) return Stat::occupancy;
  if (has("cycle")) return Stat::cycles;
  return std::nullopt;
}

double scaleOf(std::string_view name, const std::string& vendor) {
  if (vendor == "qualcomm")
    for (const Named& n : kTurnip)
      if (n.name == name) return n.scale;
  return 1;
}

std::optional<Stat> statOf(std::string_view name, const std::string& vendor) {
  if (vendor == "amd") {
    for (const Named& n : kRadv)
      if (n.name == name) return n.stat;
    return std::nullopt;
  }
  if (vendor == "intel") {
    for (const Named& n : kAnv)
      if (n.name == name) return n.stat;
    return std::nullopt;
  }
  if (vendor == "qualcomm") {
    for (const Named& n : kTurnip)
      if (n.name == name) return n.stat;
    return std::nullopt;
  }
  return byWords(name);
}

// The stage an executable is the program of: turnip lists its binning pass's vertex program as a
// second vertex executable, "Binning VS" (tu_pipeline.c), which is the stage binning here.
std::optional<ShaderStage> stageOf(const Executable& e) {
  if (e.stages.empty()) return std::nullopt;
  if (e.name.rfind("Binning", 0) == 0 && e.stages.back() == ShaderStage::vertex) return ShaderStage::binning;
  return e.stages.back();
}

}  // namespace

std::optional<ShaderStats> executableStats(const Executable& e, const std::string& vendor) {
  ShaderStats st;
  st.simd = static_cast<int>(e.subgroup_size);
  for (const ExecutableStat& s : e.stats) {
    const std::optional<Stat> k = statOf(s.name, vendor);
    // A count past 2^50 is no program's (and would overflow once two are added): kept verbatim in
    // compiler_stats, left out of the columns. The fuzzer found a 1e19 that did.
    constexpr double kLargest = 1125899906842624.0;  // 2^50
    if (!k || !std::isfinite(s.value) || s.value < 0 || s.value > kLargest) continue;
    const auto v = static_cast<double>(std::llround(s.value)) * scaleOf(s.name, vendor);
    // Figures a driver splits (AMD's spilled SGPRs and VGPRs) add up; the first of any other wins.
    if (st.has(*k) && *k != Stat::spills) continue;
    st.set(*k, st.has(*k) ? st.get(*k) + v : v);
  }
  if (!st.has(Stat::instructions)) return std::nullopt;
  return st;
}

std::vector<CompileRow> vulkanPassRows(const CompiledConfig& c, const std::string& target, const std::string& vendor,
                                       int pass, const std::vector<Executable>& executables, const std::string& dialect) {
  const std::string& names = dialect.empty() ? vendor : dialect;
  std::vector<CompileRow> rows;
  std::vector<ShaderStage> stages = c.pass_stages.at(static_cast<std::size_t>(pass));
  if (std::any_of(executables.begin(), executables.end(),
                  [](const Executable& e) { return stageOf(e) == ShaderStage::binning; }))
    stages.push_back(ShaderStage::binning);
  for (ShaderStage stage : stages) {
    const auto first = static_cast<std::ptrdiff_t>(rows.size());
    bool any = false;
    std::string merged_into;
    for (const Executable& e : executables) {
      const std::optional<ShaderStage> own = stageOf(e);
      if (!own) continue;
      if (*own != stage) {
        if (*own != ShaderStage::binning && std::find(e.stages.begin(), e.stages.end(), stage) != e.stages.end())
          merged_into = std::string(stageName(*own));
        continue;
      }
      CompileRow r = stageRow(c, target, vendor, pass, stage);
      for (const ExecutableStat& s : e.stats) r.compiler_stats.emplace_back(s.name, s.text);
      r.compiler_stats.emplace_back("executable", e.name);
      // hasvk's Gen7 vertex programs are vec4 (SIMD4x2); its name says so, its subgroup size does not.
      const bool vec4 = e.name.find("vec4") != std::string::npos;
      r.simd = vec4 ? simdName(kVec4) : e.subgroup_size > 0 ? std::to_string(e.subgroup_size) : "";
      if (const std::optional<ShaderStats> st = executableStats(e, names); st && !r.simd.empty()) {
        r.has_stats = true;
        r.stats = *st;
        r.stats.stage = stage;
        if (vec4) r.stats.simd = kVec4;
      } else {
        r.status = CompileStatus::unreported;
        r.note = "the driver's statistics for " + e.name + " give no instruction count (compile.json keeps them)";
      }
      rows.push_back(std::move(r));
      any = true;
    }
    if (any) {
      // The widths in one order whatever order the driver listed them in.
      std::stable_sort(rows.begin() + first, rows.end(),
                       [](const CompileRow& a, const CompileRow& b) { return a.stats.simd < b.stats.simd; });
      continue;
    }
    CompileRow r = stageRow(c, target, vendor, pass, stage);
    r.status = CompileStatus::unreported;
    r.note = merged_into.empty() ? "the driver reported no program for this stage"
                                 : "compiled into the " + merged_into + " program (the hardware runs them as one)";
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace texbench
