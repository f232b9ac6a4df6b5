#pragma once
// The cost sources of `texbench frontier`, as frontier points: the run's own renderer (its
// median frame time) and each target of a compile dir (its estimated cost per pixel). The
// fidelity is always the run's: a config's image does not depend on who prices it. Pure: the
// run's data, the compile rows and estimates in, points and the configs left out (with why) out.
#include <string>
#include <vector>

#include "analysis/frontier.hpp"
#include "compile/compile_result.hpp"
#include "compile/pixel_estimate.hpp"
#include "report/run_reader.hpp"

namespace texbench {

struct FrontierInputs {
  std::vector<FrontierPoint> points;
  std::vector<FrontierLeftOut> left_out;
};

// What prices the run's renderer: its median frame time ("ms/frame"), or its relative cost
// ("rel_cost": the block over its round's geometric mean, measured in the same rounds, so that
// what the machine did between configs divides out; docs/timing.md, "Relative cost").
enum class RunCost { median_ms, rel_cost };

// Every config of the run with a PSNR at its median frame time ("ms/frame") or its relative
// cost ("x run mean"), under `label` (the run's renderer). Configs without fidelity (no height
// field, a mesh fidelity does not measure, failed or skipped), or without the figure asked, are
// left out, each with its reason.
FrontierInputs runSource(const RunData& run, const std::string& label, RunCost cost = RunCost::median_ms);

// Each target of the compile dir (in `targets`' order) pricing the run's configs that have a
// PSNR: per pixel, the fragment program's cost figure (vendor_cost.hpp) over its width, a ray
// march's from the step fit at the steps it takes (estimate.csv), plus each other stage's
// program over its width times its invocations per fragment (the run's work counts: vertices
// shaded for the vertex and tess-control stages, tess evaluations for the tess-evaluation
// stage). One program a stage: the narrowest width compiled (compile_result.hpp's primary).
// A config the target did not compile, failed, or gave no figure for is left out, said.
FrontierInputs compileSources(const RunData& run, const std::vector<std::string>& targets,
                              const std::vector<CompileRow>& rows, const std::vector<PixelEstimate>& estimates);

}  // namespace texbench
