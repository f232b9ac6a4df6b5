#pragma once
// The compile gate's report: text for a terminal, markdown for a CI job's summary, JSON for the
// page and other programs.
#include <string>

#include <nlohmann/json.hpp>

#include "compile/compile_gate.hpp"

namespace texbench {

struct CompileGateContext {
  std::string base_dir, current_dir;
  std::string mesa_version;
  std::string targets;  // "ivb hsw ..."
  double threshold = 0.01;
};

std::string compileGateText(const CompileComparison& c, const CompileGateContext& ctx, bool markdown);
nlohmann::ordered_json compileGateJson(const CompileComparison& c, const CompileGateContext& ctx);
// "2 hurt, 3 helped, 184 unchanged": the line a failing gate leaves on stderr.
std::string compileGateSummary(const CompileComparison& c);

}  // namespace texbench
