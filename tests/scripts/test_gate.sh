#!/usr/bin/env bash
# scripts/gate end to end, with the build under test standing in for both builds (its base is
# put in the cache as scripts/gate leaves one, and TEXBENCH names the working tree's build):
# the whole gate, the same gate as two shards run as separate processes and joined, and the
# refusals: an unknown ref, a base that does not build, a working tree that does not build, bad
# flags; each one line, exit 2, nothing written. Usage: test_gate.sh TEXBENCH_BINARY
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=$1
git -C "$root" rev-parse HEAD >/dev/null 2>&1 || { echo "scripts/gate: skipped (not a git clone)"; exit 77; }
tmp=$(mktemp -d /tmp/texbench-scripts-gate-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export TEXBENCH=$exe TEXBENCH_GATE_CACHE=$tmp/cache
head=$(git -C "$root" rev-parse HEAD)
mkdir -p "$TEXBENCH_GATE_CACHE/$head"
cp "$exe" "$TEXBENCH_GATE_CACHE/$head/texbench"
printf 'phong:view=45\nnormal:view=45\nrelief:steps=4,1:form=unrolled|uniform:view=45\n' >"$tmp/s.suite"
fast="--size 16x16 --min-time 0.02 --max-time 0.05 --repetitions 2 --max-repetitions 2 --quiet"

# The whole gate: the summary on stdout and in DIR/summary.md, compare's exit code.
status=0
"$root/scripts/gate" --out "$tmp/g" --ab-args "$fast" HEAD "$tmp/s.suite" >"$tmp/stdout" 2>"$tmp/stderr" || status=$?
[ "$status" -le 1 ] || fail "scripts/gate exited $status: $(tail -n 3 "$tmp/stderr")"
grep -q "is cached" "$tmp/stderr" || fail "the cached base was not used: $(cat "$tmp/stderr")"
cmp -s "$tmp/stdout" "$tmp/g/summary.md" || fail "stdout is not DIR/summary.md"
head -n 1 "$tmp/g/summary.md" | grep -q '^\*\*texbench compare\*\*' || fail "no markdown summary: $(head -n 3 "$tmp/g/summary.md")"
# The compile gate beside ab: one build against itself compiles the same programs, so it passes
# (where the drm-shim is missing, the summary says it did not run, and why).
if grep -q '^### Compile gate: passed' "$tmp/g/summary.md"; then
  cmp -s "$tmp/g/compile/base/compile.csv" "$tmp/g/compile/current/compile.csv" ||
    fail "one build compiled two different compile.csv"
elif ! grep -q '^### Compile gate: not run' "$tmp/g/summary.md"; then
  fail "no compile gate in the summary: $(cat "$tmp/g/summary.md")"
fi
again=0
"$exe" compare "$tmp/g/ab/base" "$tmp/g/ab/current" >/dev/null 2>&1 || again=$?
[ "$status" -eq "$again" ] || fail "scripts/gate exited $status, compare on its directories $again"
/usr/bin/python3 - "$tmp/g/ab/base/meta.json" "$TEXBENCH_GATE_CACHE/$head/texbench" <<'PY' || fail "the base side"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["ab"]["base_executable"] == sys.argv[2], m["ab"]["base_executable"]
assert m["status"] == "complete" and m["configs_done"] == 4, (m["status"], m["configs_done"])
PY

# The same gate in two shards, each its own process (a CI matrix job, a Slurm array task),
# then joined: every config once, judged as pairs.
for i in 1 2; do
  "$root/scripts/gate" --shard "$i/2" --out "$tmp/shard$i" --ab-args "$fast" HEAD "$tmp/s.suite" \
    >"$tmp/shard$i.out" 2>"$tmp/shard$i.err" || fail "shard $i exited $?: $(tail -n 3 "$tmp/shard$i.err")"
  [ ! -e "$tmp/shard$i/summary.md" ] || fail "a shard judged itself"
done
status=0
"$root/scripts/gate" --join --record "$tmp/h.sqlite" --out "$tmp/joined" "$tmp/shard1" "$tmp/shard2" \
  >"$tmp/join.out" 2>"$tmp/join.err" || status=$?
# --record files the joined current side under the commit that built it; a build from a modified
# tree (a developer's, not CI's clean clone) is refused, after the summary, exit 2.
if grep -q '"git_dirty": true' "$tmp/joined/ab/current/meta.json"; then
  [ "$status" -eq 2 ] && grep -q "was not recorded in $tmp/h.sqlite" "$tmp/join.err" ||
    fail "--record of a modified tree's build: exit $status, $(tail -n 2 "$tmp/join.err")"
else
  # A history of one commit judges nothing: exit 3 (issue 40), the run filed all the same.
  { [ "$status" -eq 3 ] || [ "$status" -eq 1 ]; } && grep -q "fewer than 3 commits" "$tmp/join.err" && grep -q "exit 3; --allow-unjudged" "$tmp/join.err" ||
    fail "--record into a new history: exit $status (3 expected), $(tail -n 3 "$tmp/join.err")"
  "$exe" history list --db "$tmp/h.sqlite" --format json >"$tmp/h.json" || fail "history list of --record's file"
  /usr/bin/python3 - "$tmp/h.json" "$tmp/joined/ab/current/meta.json" <<'PY' || fail "--record"
import json, sys
h, m = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert [r["run_id"] for r in h["runs"]] == [m["run_id"]], (h["runs"], m["run_id"])
assert h["commits"][0]["id"] == m["git_commit"] and h["points"] == 4, h
PY
  # --allow-unjudged: the same join passes on the verdict alone.
  status=0
  "$root/scripts/gate" --join --record "$tmp/h2.sqlite" --allow-unjudged --out "$tmp/joined2" "$tmp/shard1" "$tmp/shard2" \
    >/dev/null 2>"$tmp/join2.err" || status=$?
  [ "$status" -le 1 ] || fail "--join --allow-unjudged exited $status: $(tail -n 3 "$tmp/join2.err")"
fi
status=0
grep -q '^### Compile gate' "$tmp/joined/summary.md" || fail "the joined summary has no compile gate"
"$exe" compare "$tmp/joined/ab/base" "$tmp/joined/ab/current" --format json >"$tmp/j.json" 2>/dev/null || true
/usr/bin/python3 - "$tmp/j.json" <<'PY' || fail "the joined comparison"
import json, sys
j = json.load(open(sys.argv[1]))
names = sorted(c["name"] for c in j["configs"])
assert len(names) == 4 and len(set(names)) == 4, names
assert j["unit"] == "pairs", j["unit"]
PY

# Refusals, each one line and exit 2, nothing left behind.
# The error is stderr's last line; before it there may be progress lines ("building ...",
# "is cached"), never another error.
expect_refused() {  # WHAT PATTERN COMMAND...
  local what=$1 pattern=$2; shift 2
  local s=0
  "$@" >"$tmp/r.out" 2>"$tmp/r.err" || s=$?
  [ "$s" -eq 2 ] || fail "$what: exit $s, not 2 ($(cat "$tmp/r.err"))"
  tail -n 1 "$tmp/r.err" | grep -q -- "$pattern" || fail "$what: the last line lacks '$pattern': $(cat "$tmp/r.err")"
  [ "$(grep -v -e ' is cached: ' -e ': building ' "$tmp/r.err" | grep -c .)" -eq 1 ] ||
    fail "$what: more than the one line of error: $(cat "$tmp/r.err")"
  [ ! -s "$tmp/r.out" ] || fail "$what: wrote to stdout: $(cat "$tmp/r.out")"
}
expect_refused "an unknown ref" "unknown ref 'no-such-ref'" "$root/scripts/gate" --out "$tmp/x" no-such-ref
expect_refused "an unknown flag" "unknown flag '--frobnicate'" "$root/scripts/gate" --frobnicate HEAD
expect_refused "a bad shard" "--shard '3/2'" "$root/scripts/gate" --shard 3/2 HEAD
expect_refused "--record of one shard" "give it to --join" "$root/scripts/gate" --shard 1/2 --record "$tmp/h2.sqlite" HEAD
expect_refused "--allow-unjudged without --record" "give --record DB" "$root/scripts/gate" --allow-unjudged HEAD
expect_refused "--record in no directory" "no directory" "$root/scripts/gate" --record "$tmp/none/h.sqlite" HEAD
expect_refused "a missing suite" "neither quick" "$root/scripts/gate" --out "$tmp/x" HEAD "$tmp/nope.suite"
printf 'no-such-technique\n' >"$tmp/bad.suite"
expect_refused "a suite texbench refuses, before any build" "unknown technique 'no-such-technique'" \
  "$root/scripts/gate" --out "$tmp/x" HEAD "$tmp/bad.suite"
grep -q "building" "$tmp/r.err" && fail "a bad suite started a build: $(cat "$tmp/r.err")"
expect_refused "a join of no shard" "has no ab/base" "$root/scripts/gate" --join --out "$tmp/x" "$tmp"
expect_refused "a full --out" "not empty" "$root/scripts/gate" --out "$tmp/g" HEAD
expect_refused "bad ab flags" "--size '0x0'" \
  "$root/scripts/gate" --out "$tmp/x" --ab-args "--size 0x0 --quiet" HEAD "$tmp/s.suite"
# Issue 42's findings 1, 14, 15 and 16: an empty --record (dirname '' is '.'), a device, a
# shard too long for bash's arithmetic, a ref git names as no commit, a bad TEXBENCH before any
# build: each one line.
expect_refused "an empty --record (finding 1)" "--record is given an empty value" "$root/scripts/gate" --record '' HEAD
expect_refused "--record on a device (finding 9)" "not a regular file" "$root/scripts/gate" --record /dev/null HEAD
expect_refused "an empty --out" "--out is given an empty value" "$root/scripts/gate" --out '' HEAD
# Issue 47, finding 16: a --record history that is garbage or of a newer schema was found only
# after the base's build and the measuring, in two lines. It is checked first (`texbench history
# check`), one line, exit 2, nothing built, measured or written.
head -c 8192 /dev/zero | tr '\0' 'x' >"$tmp/garbage.sqlite"
expect_refused "a --record that is not SQLite (issue 47)" "^gate: --record: .*is not a texbench history or is damaged" \
  "$root/scripts/gate" --out "$tmp/x" --record "$tmp/garbage.sqlite" --ab-args "$fast" HEAD "$tmp/s.suite"
grep -q -e "building" -e "is cached" "$tmp/r.err" && fail "a garbage --record got past the check: $(cat "$tmp/r.err")"
"$exe" history add "$root/tests/data/runs/fixture" --db "$tmp/newer.sqlite" --commit c1 >/dev/null ||
  fail "history add of the fixture"
/usr/bin/python3 - "$tmp/newer.sqlite" <<'PY'
import sys
with open(sys.argv[1], "r+b") as f:  # PRAGMA user_version: bytes 60..63, big-endian
    f.seek(60)
    f.write((99).to_bytes(4, "big"))
PY
expect_refused "a --record of a newer schema (issue 47)" "^gate: --record: .*is a history of schema 99; this texbench reads schema 3" \
  "$root/scripts/gate" --out "$tmp/x" --record "$tmp/newer.sqlite" --ab-args "$fast" HEAD "$tmp/s.suite"
grep -q -e "building" -e "is cached" "$tmp/r.err" && fail "a newer --record got past the check: $(cat "$tmp/r.err")"
[ ! -e "$tmp/x" ] || fail "a refused --record left $tmp/x"
expect_refused "a 20-digit shard (finding 16)" "--shard '1/99999999999999999999'" \
  "$root/scripts/gate" --shard 1/99999999999999999999 HEAD
expect_refused "a tree for a base (finding 16)" "unknown ref 'HEAD^{tree}'" "$root/scripts/gate" --out "$tmp/x" 'HEAD^{tree}'
expect_refused "a TEXBENCH that is not (finding 15)" "TEXBENCH '/nonexistent'" \
  env TEXBENCH=/nonexistent "$root/scripts/gate" --out "$tmp/x" HEAD
grep -q "building" "$tmp/r.err" && fail "a bad TEXBENCH started a build: $(cat "$tmp/r.err")"
# The re-probe's variants, each before any build: an empty cache variable, a dangling --out.
expect_refused "an empty TEXBENCH_GATE_CACHE" "TEXBENCH_GATE_CACHE is set but empty" \
  env TEXBENCH_GATE_CACHE= "$root/scripts/gate" --out "$tmp/x" HEAD
ln -s "$tmp/nothing" "$tmp/dangling"
expect_refused "a dangling --out" "symbolic link to nothing" "$root/scripts/gate" --out "$tmp/dangling" HEAD
# Finding 14: the suite is found where the caller stands, whatever CDPATH says. A CDPATH with
# an s/ of its own would make `cd s` go there (and print it); the gate must resolve s/one.txt
# here, and with ab refusing the bad size it stops right after, naming nothing of OTHER.
mkdir -p "$tmp/cdpath/s" "$tmp/here/s"
printf 'phong:view=45\n' >"$tmp/here/s/one.txt"
printf 'not a suite\n' >"$tmp/cdpath/s/one.txt"
(cd "$tmp/here" && expect_refused "a suite under CDPATH (finding 14)" "--size '0x0'" \
  env CDPATH="$tmp/cdpath" "$root/scripts/gate" --out "$tmp/x" --ab-args "--size 0x0 --quiet" HEAD s/one.txt)
grep -q "$tmp/cdpath" "$tmp/r.err" && fail "CDPATH moved the suite: $(cat "$tmp/r.err")"
[ ! -e "$tmp/x" ] || fail "a refused gate left $tmp/x"

# A base that does not build, and a working tree that does not build: a clone with a commit
# that breaks the configure step (fast), this scripts/gate in it.
git clone -q "$root" "$tmp/repo"
cp "$root/scripts/gate" "$tmp/repo/scripts/gate"
good=$(git -C "$tmp/repo" rev-parse HEAD)
echo 'message(FATAL_ERROR "broken on purpose by test_gate.sh")' >>"$tmp/repo/CMakeLists.txt"
git -C "$tmp/repo" -c user.name=test -c user.email=test@example.com commit -qam "break the build"
broken=$(git -C "$tmp/repo" rev-parse HEAD)
expect_refused "a base that does not build" "does not build" "$tmp/repo/scripts/gate" --out "$tmp/y" "$broken"
[ ! -e "$tmp/y" ] || fail "a base that did not build left $tmp/y"
[ ! -e "$TEXBENCH_GATE_CACHE/$broken" ] || fail "a base that did not build was cached"
[ "$(git -C "$tmp/repo" worktree list | wc -l)" -eq 1 ] || fail "a worktree was left: $(git -C "$tmp/repo" worktree list)"
ls "$TEXBENCH_GATE_CACHE" | grep -q '^\.' && fail "temporary build files were left: $(ls -A "$TEXBENCH_GATE_CACHE")"
mkdir -p "$TEXBENCH_GATE_CACHE/$good"
cp "$exe" "$TEXBENCH_GATE_CACHE/$good/texbench"
expect_refused "a working tree that does not build" "the working tree does not build" \
  env -u TEXBENCH "$tmp/repo/scripts/gate" --out "$tmp/y" "$good"
[ ! -e "$tmp/y" ] || fail "a working tree that did not build left $tmp/y"
echo "scripts/gate: ok"
