#pragma once
// Joining the run directories of one suite's shards (`texbench run --shard I/N` on several
// machines or in turn) into one run, as if it had run whole: what `texbench merge` does.
#include <vector>

#include "report/run_reader.hpp"

namespace texbench {

// The merged run: results in suite order (each config's `index`), meta from the first shard with
// shard "", merged_from (the directories), status "complete" only when every shard completed,
// wall time and totals summed. Throws UsageError, naming the directories, when the runs
// cannot be one run: a different renderer, driver, backend, device, size, timing source, suite,
// filter or seed; the same shard or config twice; shards of different counts; or a shard
// missing (unless `allow_partial`).
RunData mergeRuns(const std::vector<RunData>& runs, bool allow_partial);

}  // namespace texbench
