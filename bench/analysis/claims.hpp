#pragma once
// The thesis's claims, measured (`texbench claims`): each claim states what it says, which
// configs and statistic test it, and per run a verdict with the figures and their interval.
// Pure: run data in, claims out; analysis/claims_report.cpp writes them.
#include <string>
#include <vector>

#include "matrix/matrix.hpp"
#include "report/run_reader.hpp"

namespace texbench {

struct ClaimOnRun {
  std::string verdict;  // "holds", "does not hold", "cannot tell"
  Estimate estimate;    // the statistic with its 95% interval; absent when it could not be measured
  std::string figures;  // what was measured, in words and numbers
  std::string missing;  // with "cannot tell" for want of configs: what the run lacks
};

struct Claim {
  std::string id;         // "normal-over-texture": stable, for scripts
  std::string statement;  // the thesis's words, in English
  std::string test;       // the configs and statistic, and the verdict rule
  std::vector<ClaimOnRun> runs;  // one per run, in the order given
};

// Every claim judged on every run (a run is one renderer). Never throws for missing configs:
// a claim a run cannot test is "cannot tell", naming what is missing.
std::vector<Claim> judgeClaims(const std::vector<RunData>& runs);

}  // namespace texbench
