#!/usr/bin/env bash
# A shared runner with one busy neighbour (issue 40): the whole record, changes and bisect loop
# beside a process spinning on one core, free to move, as a CI user's job has it.
#  1. Eight runs filed as commits c1..c8 at the defaults' placement (--cpus auto: each run looks,
#     sees the spinner and keeps to the CPU it leaves), pom slowed from c5 (TEXBENCH_EXTRA_ALU
#     under OCCLUSION, as the -DTEXBENCH_TEST_EXTRA_ALU=pom:N build has it): the runs are normal
#     points, not busy ones, and `history changes --since c5` finds pom's change at c4 -> c5,
#     exit 1; phong's series over the same runs, an A/A history, exits 0.
#  2. A ninth run measured on the spinner's own CPU (a second spinner kept there): its points are
#     busy, and `history changes` on that newest commit judged nothing: exit 3, saying why.
#  3. scripts/bisect-perf names the commit of a 5% relief change in six commits.
# Run alone (ctest RUN_SERIAL): the spinner is the one neighbour. About 2 minutes.
# Usage: test_busy_runner.sh TEXBENCH_BINARY
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -eq 1 ] || { echo "usage: $0 TEXBENCH_BINARY" >&2; exit 2; }
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
[ -x "$exe" ] || { echo "FAIL: no texbench at '$exe'" >&2; exit 1; }
command -v git >/dev/null 2>&1 || { echo "busy runner: skipped (no git)"; exit 77; }
[ "$(nproc)" -ge 2 ] || { echo "busy runner: skipped (one CPU: no core to keep clear)"; exit 77; }
command -v taskset >/dev/null 2>&1 || { echo "busy runner: skipped (no taskset)"; exit 77; }
tmp=$(mktemp -d /tmp/texbench-scripts-busy-XXXXXX)
spinners=()
cleanup() {
  for p in "${spinners[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
spin() {  # [CPU]: a process spinning, free to move (or kept to CPU)
  if [ $# -eq 1 ]; then taskset -c "$1" bash -c 'while :; do :; done' & else bash -c 'while :; do :; done' & fi
  spinners+=($!)
}
export TEXBENCH=$exe

# A shaders/ tree like texbench's own with pom slowed by N extra multiply-adds a pixel.
slowed() {  # DIR N
  cp -R "$root/shaders" "$1"
  sed -i "1a #ifdef OCCLUSION\n#define TEXBENCH_EXTRA_ALU $2\n#endif" "$1/common/steep.frag"
}
slowed "$tmp/slow" 160
spin
sleep 0.5  # the neighbour is running before the first look

# 1. Eight runs, c5 onwards slowed; each run's meta.json names its commit as a build's would.
for i in 1 2 3 4 5 6 7 8; do
  more=()
  [ "$i" -ge 5 ] && more=(--shaders "$tmp/slow")
  "$exe" run --suite quick --filter '^(pom:form=const|phong):' --size 64x64 --min-time 0.2 --max-time 0.4 \
    --quiet --out "$tmp/c$i" "${more[@]}" 2>"$tmp/run.err" || fail "run c$i: $(tail -n 2 "$tmp/run.err")"
  grep -q "keeping to CPU" "$tmp/run.err" || fail "run c$i did not keep clear of the spinner: $(cat "$tmp/run.err")"
  /usr/bin/python3 - "$tmp/c$i/meta.json" "c$i" "$i" <<'PY'
import json, sys
path, commit, day = sys.argv[1], sys.argv[2], int(sys.argv[3])
m = json.load(open(path))
m.update(git_commit=commit, git_dirty=False, git_commit_time=f"2026-12-{day:02d}T10:00:00Z")
json.dump(m, open(path, "w"), indent=2)
PY
done
"$exe" history add --db "$tmp/h.sqlite" "$tmp"/c[1-8] >/dev/null || fail "history add"
"$exe" history list --db "$tmp/h.sqlite" --format json >"$tmp/list.json" || fail "history list"
/usr/bin/python3 - "$tmp/list.json" <<'PY' || fail "the pinned runs are not normal points"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["points"] == 40 and j["busy_points"] == 0, (j["points"], j["busy_points"])
PY
status=0
"$exe" history changes --db "$tmp/h.sqlite" --since c5 --format json >"$tmp/changes.json" 2>"$tmp/changes.err" || status=$?
[ "$status" -eq 1 ] || fail "history changes --since c5: exit $status, not 1: $(cat "$tmp/changes.err")"
/usr/bin/python3 - "$tmp/changes.json" <<'PY' || fail "pom's change is not at c4 -> c5: $(cat "$tmp/changes.json")"
import json, sys
j = json.load(open(sys.argv[1]))
pom = [c for c in j["changes"] if c["technique"] == "pom" and c["in_window"]]
assert pom and all(c["before_commit"] == "c4" and c["after_commit"] == "c5" for c in pom), j["changes"]
assert not [c for c in j["changes"] if c["technique"] == "phong"], j["changes"]
PY
status=0
"$exe" history changes --db "$tmp/h.sqlite" --since c1 --config '^phong' >/dev/null 2>"$tmp/aa.err" || status=$?
[ "$status" -eq 0 ] || fail "phong's A/A history: exit $status, not 0: $(cat "$tmp/aa.err")"

# 2. A run on the spinner's own CPU: busy, and a newest commit of busy points alone judges nothing.
spin 0
"$exe" run --suite quick --filter '^(pom:form=const|phong):' --size 64x64 --min-time 0.2 --max-time 0.4 \
  --cpus 0 --lp-threads 0 --quiet --out "$tmp/c9" 2>"$tmp/run.err" || fail "run c9: $(tail -n 2 "$tmp/run.err")"
kill "${spinners[1]}"
"$exe" history add --db "$tmp/h.sqlite" --commit c9 "$tmp/c9" >/dev/null || fail "history add c9"
status=0
"$exe" history changes --db "$tmp/h.sqlite" >/dev/null 2>"$tmp/busy.err" || status=$?
[ "$status" -eq 3 ] && grep -q "nothing was judged in the window (the newest commit, c9): every point there (5) was measured busy" "$tmp/busy.err" ||
  fail "a newest commit of busy points: exit $status, not 3: $(cat "$tmp/busy.err")"

# 3. A 5% relief change in six commits, bisected beside the spinner.
# shellcheck source=tests/scripts/small_step.sh
. "$root/tests/scripts/small_step.sh"
small_step_bisect "$exe" "$tmp/bisect" || fail "the 5% bisection beside a spinning core"
echo "busy runner: pinned runs judged (pom's change at c4 -> c5, phong A/A clean), busy-only commit exit 3, 5% bisected"
