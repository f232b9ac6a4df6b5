#pragma once
// What one more step of a ray march costs a GPU compiler's program: from a compile run over a
// ladder of step budgets (the `steps` suite), per target, technique, form, stage and SIMD width,
// instructions and cycles fitted by least squares to base + per_linear * L + per_binary * B.
// The unrolled form is straight-line code, so its fit is exact up to the scheduler's choices
// (the residual says how exact). A loop form's cycles are Mesa's estimate, which weights every
// loop as 10 iterations whatever the count: its per-step cycles are not comparable; the
// unrolled form's are. Also where the budget makes the program spill, and where SIMD16 and
// SIMD32 are dropped. Pure: tested on hand-made rows.
#include <optional>
#include <string>
#include <vector>

#include "compile/compile_result.hpp"

namespace texbench {

inline constexpr const char* kStepCostsCsv = "step_costs.csv";

// y = base + per_linear * L + per_binary * B over the points; per_binary 0 where B never varies.
struct StepFit {
  double base = 0, per_linear = 0, per_binary = 0;
  double residual = 0;  // root mean square of the points' residuals
};

// Throws std::invalid_argument for fewer than two distinct budgets.
StepFit fitSteps(const std::vector<int>& linear, const std::vector<int>& binary, const std::vector<double>& y);

struct StepCostRow {
  std::string target, vendor, technique, form, stage, simd;
  int points = 0;                    // budgets fitted
  int min_linear = 0, max_linear = 0;
  StepFit instructions, cycles;      // cycles: Intel's estimate; unset where the compiler gives none
  bool has_cycles = false;
  StepFit cost;                      // the vendor's figure (vendor_cost.hpp), in cost_unit
  std::string cost_unit;
  std::string spills_from;           // the least budget ("L,B") whose program spills; "" if none
  std::string simd16_dropped_from;   // the least budget whose fragment SIMD16 was dropped (this
  std::string simd32_dropped_from;   // series' SIMD8 rows only); "" if never
};

struct StepCostReport {
  std::vector<StepCostRow> rows;
};

// Every series of the unrolled form's ok rows with a budget more than the fit has unknowns (4
// where only the linear budget varies, 5 where the binary one does too): configs that differ only
// in steps, their mesh and view aside (a program does not depend on them).
StepCostReport stepCosts(const std::vector<CompileRow>& rows);

std::string stepCostsCsv(const StepCostReport& report);

}  // namespace texbench
