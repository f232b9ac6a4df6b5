#pragma once
// The thesis's loop-form questions asked of each GPU compiler, from a compile run: does the
// uniform-bound loop cost more or less than the unrolled form (in instructions, and in the
// vendor's cost figure: Intel's cycle estimate, which counts every loop as 10 iterations whatever
// the bound; ACO's inverse throughput; nouveau has none), does a const bound give the unrolled
// program, from which budget does the unrolled program spill, and (AMD, which reports occupancy)
// does unrolling cost waves. Judged on the fragment stage's primary program: Intel's SIMD8 (every
// Intel target compiles one), AMD's wave, NVIDIA's one program. Pure.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compile/compile_result.hpp"

namespace texbench {

struct CompileClaim {
  std::string target;
  std::string vendor;
  std::string question;  // "uniform vs unrolled, instructions", ...
  std::string verdict;   // "holds", "does not hold", "mixed", "cannot tell"
  std::string figures;   // the numbers behind it, per technique and budget
};

std::vector<CompileClaim> judgeCompileClaims(const std::vector<CompileRow>& rows);

std::string compileClaimsText(const std::vector<CompileClaim>& claims, bool markdown);
nlohmann::ordered_json compileClaimsJson(const std::vector<CompileClaim>& claims);

}  // namespace texbench
