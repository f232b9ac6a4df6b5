#pragma once
// Pairs spent where the verdict is open (texbench ab's default stopping, issue 49): after its
// least pairs, a unit is judged at a few fixed pair counts, the looks (the least, then half as
// many again each time, ..., the most: 4, 6, 9, 14, 21, 32), and stops at the first look where
// every config's verdict is settled: its interval lies within 1 +- threshold (it will not come
// out regressed or improved) or wholly past it. Open ones go on to the next look while the time budget lasts. Stopping on the ratio
// itself would bias a fixed-sample test (a series that wanders past the bound at any look is
// flagged), so every look's interval and p-value are corrected for the number of looks
// (rule.hpp's PairDesign::looks, Bonferroni over the looks): under no change the chance that a
// config's p-value at its last look is below u is at most u, whichever look the stopping chose,
// so Benjamini-Hochberg's false discovery control over the configs holds as with fixed pairs.
// Stopping because the interval lies within the band (futility) can only take a flag away,
// never make one, so that test may use the plain interval, narrower: more configs stop early
// and the budget goes to the open ones.
// A look only ever ends on a pair count of the schedule: the runner begins the pairs from one
// look to the next only where they fit the budget, and finishes them once begun.
#include <span>
#include <vector>

#include "gate/rule.hpp"

namespace texbench {

// least, then ceil(1.5 x) of the last, ... below most, then most: the pair counts at which a
// unit may stop.
// least >= 2 and most >= least; most == least gives one look.
std::vector<int> lookSchedule(int least, int most);

// Where a config's verdict stands at a look: `corrected`, its estimate with the looks'
// correction; `plain`, without (PairDesign::looks 1); `p_bound`, the two-sided p-value a change
// needs to be flagged whatever the other configs show (alpha over the configs compared: what
// passes Bonferroni passes Benjamini-Hochberg).
enum class Standing {
  open,    // neither below: more pairs may decide it
  within,  // the plain interval lies within (1 - threshold, 1 + threshold)
  past,    // the corrected interval lies wholly above 1 + threshold or below 1 - threshold, and
           // its p-value is within p_bound: it will be regressed (improved) at the end
};
Standing standing(const RatioEstimate& corrected, const RatioEstimate& plain, double threshold, double p_bound);

// The next look after `pairs` in `looks`, 0 when `pairs` is the last or beyond it.
int nextLook(std::span<const int> looks, int pairs);

// Whether `pairs` is one of the looks.
bool isLook(std::span<const int> looks, int pairs);

}  // namespace texbench
