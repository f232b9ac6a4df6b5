#!/usr/bin/env bash
# The gate scaled out on a Slurm cluster (docs/commands/gate.md, "Scaling out"): an array job,
# one task a shard of the suite on a node of its own, then a job that joins the shards with
# `texbench merge` and judges them whole. tests/scripts/test_gate.sh runs these same steps,
# each as its own process. From a clone on the shared file system:
#
#   jid=$(sbatch --parsable --array=1-4 docs/ci/slurm-gate.sh measure origin/main default)
#   sbatch --dependency=afterok:$jid docs/ci/slurm-gate.sh join
#
# Each task builds in a clone of its own on node-local disk (two tasks never share a build
# tree) and writes its shard to gate-shards/<task> beside this clone; the join writes gate/.
#SBATCH --job-name=texbench-gate
#SBATCH --nodes=1
#SBATCH --exclusive
#SBATCH --time=00:30:00
set -euo pipefail
repo=${SLURM_SUBMIT_DIR:?run this with sbatch from the clone}
shards="$repo/gate-shards"
case "${1:-}" in
  measure)
    base=${2:?give the base ref}; suite=${3:-default}
    task=${SLURM_ARRAY_TASK_ID:?submit measure as an array job (--array=1-N)}
    count=${SLURM_ARRAY_TASK_COUNT:?submit measure as an array job (--array=1-N)}
    work=${TMPDIR:-/tmp}/texbench-gate-$SLURM_JOB_ID-$task
    git clone -q "$repo" "$work"
    git -C "$work" checkout -q --detach "$(git -C "$repo" rev-parse HEAD)"
    # The same base commit in every task: resolved in the submitting clone, built in this one.
    base_commit=$(git -C "$repo" rev-parse --verify "$base^{commit}")
    mkdir -p "$shards"
    "$work/scripts/gate" --shard "$task/$count" --out "$shards/$task" "$base_commit" "$suite"
    cp "$work/build/release/bench/texbench" "$shards/$task/texbench"
    rm -rf "$work"
    ;;
  join)
    first=$(ls -d "$shards"/*/ | head -n 1)
    TEXBENCH="${first%/}/texbench" "$repo/scripts/gate" --join --out "$repo/gate" "$shards"/*/
    ;;
  *)
    echo "slurm-gate.sh: give measure BASE_REF [SUITE] (an array job) or join" >&2
    exit 2
    ;;
esac
