#!/usr/bin/env bash
# scripts/bisect-perf end to end on a throwaway repository of six commits: the first holds a copy
# of shaders/ and a README, the fourth plants a slowdown in pom alone (TEXBENCH_EXTRA_ALU under
# OCCLUSION in shaders/common/steep.frag), the others edit the README. The bisection must name the
# fourth commit, measuring four commits (GOOD, BAD, two midpoints; each against GOOD in one
# texbench ab), each filed in the history. Then a change the size of a real one, 5% on relief in
# a second six-commit repository (small_step.sh). Before them, the refusals (an unknown ref,
# GOOD == BAD, reversed refs, a bad --size: each one line, exit 2, nothing written), and an ab
# that fails (exit 1, named) or is interrupted (SIGTERM: 143), each leaving no directory and no
# history. About 1.5 minutes with a release build.
# Usage: test_bisect.sh TEXBENCH_BINARY
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -eq 1 ] || { echo "usage: $0 TEXBENCH_BINARY" >&2; exit 2; }
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
command -v git >/dev/null 2>&1 || { echo "scripts/bisect-perf: skipped (no git)"; exit 77; }
[ -x "$exe" ] || { echo "FAIL: no texbench at '$exe'" >&2; exit 1; }
tmp=$(mktemp -d /tmp/texbench-scripts-bisect-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export TEXBENCH=$exe
# The test's own git: no global config, no hooks, no signing.
g() { git -C "$tmp/repo" -c user.name=t -c user.email=t@t -c commit.gpgsign=false "$@"; }

mkdir -p "$tmp/repo"
g init -q
cp -R "$root/shaders" "$tmp/repo/shaders"
echo "throwaway repository of test_bisect.sh" >"$tmp/repo/README"
g add -A && g commit -q -m "C1 shaders and a README"
readme() { echo "$1" >>"$tmp/repo/README"; g commit -q -am "$2"; }
readme "two" "C2 README"
readme "three" "C3 README"
# The slowdown, in pom only (the one technique that defines OCCLUSION): 600 dependent
# multiply-adds a pixel, pom:form=const 1.7x to 2.5x slower at 64x64. Separate runs once put C4's
# position at 0.45 at this size (GOOD and BAD measured under other load than the midpoints, in a
# clean-clone scripts/test beside another test); the paired abs against GOOD share the load.
sed -i '1a #ifdef OCCLUSION\n#define TEXBENCH_EXTRA_ALU 600\n#endif' "$tmp/repo/shaders/common/steep.frag"
g commit -q -am "C4 pom slower"
readme "five" "C5 README"
readme "six" "C6 README"
mapfile -t c < <(g rev-list --reverse HEAD)
[ ${#c[@]} -eq 6 ] || fail "the test repository has ${#c[@]} commits, not 6"
planted=${c[3]}

# Refusals first (no run is made): one line on stderr, exit 2, no --out, no history file.
refused() {  # EXPECTED_TEXT ARGS...
  local want=$1 status=0
  shift
  "$root/scripts/bisect-perf" "$@" --repo "$tmp/repo" --db "$tmp/refused.sqlite" --out "$tmp/refused" \
    >"$tmp/r.out" 2>"$tmp/r.err" || status=$?
  [ "$status" -eq 2 ] || fail "bisect-perf $* exited $status, not 2: $(cat "$tmp/r.err")"
  [ "$(wc -l <"$tmp/r.err")" -eq 1 ] || fail "bisect-perf $* said more than one line: $(cat "$tmp/r.err")"
  grep -q -- "$want" "$tmp/r.err" || fail "bisect-perf $* did not say '$want': $(cat "$tmp/r.err")"
  [ ! -e "$tmp/refused" ] && [ ! -e "$tmp/refused.sqlite" ] || fail "bisect-perf $* wrote something"
}
refused "unknown ref 'nosuchref'" nosuchref "${c[5]}"
refused "same commit" "${c[2]}" "${c[2]}"
refused "give the older commit first" "${c[5]}" "${c[0]}"
refused "is not WIDTHxHEIGHT" "${c[0]}" "${c[5]}" --size 64
refused "--size is given an empty value" "${c[0]}" "${c[5]}" --size ''
# Issue 42's finding 15 and the re-probe's variants, each refused before anything is measured:
# a --db in no directory, a damaged one, an empty TEXBENCH (ENV...: set for that run).
refused_early() {  # EXPECTED_TEXT ENV_ASSIGNMENT ARGS...
  local want=$1 assign=$2 status=0
  shift 2
  env "$assign" "$root/scripts/bisect-perf" "${c[0]}" "${c[5]}" --repo "$tmp/repo" --out "$tmp/refused" "$@" \
    >"$tmp/r.out" 2>"$tmp/r.err" || status=$?
  [ "$status" -eq 2 ] && [ "$(wc -l <"$tmp/r.err")" -eq 1 ] && grep -q -- "$want" "$tmp/r.err" ||
    fail "bisect-perf $assign $*: exit $status, $(cat "$tmp/r.err")"
  [ ! -e "$tmp/refused" ] || fail "bisect-perf $assign $* left --out behind"
}
printf 'not a history' >"$tmp/damaged.sqlite"
refused_early "no directory $tmp/none" "TB_TEST=1" --db "$tmp/none/x.sqlite"
refused_early "cannot be added to" "TB_TEST=1" --db "$tmp/damaged.sqlite"
refused_early "TEXBENCH is set but empty" "TEXBENCH="

"$root/scripts/bisect-perf" --help >"$tmp/help.txt" || fail "--help exited $?"
grep -q '^  scripts/bisect-perf GOOD BAD' "$tmp/help.txt" || fail "--help does not print the usage: $(head -n 3 "$tmp/help.txt")"

# An ab that fails, and one interrupted: neither leaves its directory or files it. The stand-in
# texbench passes everything through but the measuring ab, which writes half of one and then
# fails (exit 3) or hangs until it is killed.
cat >"$tmp/broken" <<EOF
#!/usr/bin/env bash
[ "\$1" = ab ] || exec "$exe" "\$@"
out="" prev=""
for a in "\$@"; do
  [ "\$prev" = --out ] && out=\$a
  prev=\$a
done
mkdir -p "\$out" && echo half >"\$out/results.csv"
[ -n "\${HANG:-}" ] && exec sleep 60
exit 3
EOF
chmod +x "$tmp/broken"
status=0
TEXBENCH=$tmp/broken "$root/scripts/bisect-perf" "${c[0]}" "${c[5]}" --repo "$tmp/repo" --db "$tmp/broken.sqlite" \
  --out "$tmp/broken-out" >"$tmp/f.out" 2>"$tmp/f.err" || status=$?
[ "$status" -eq 1 ] || fail "a failing run: exit $status, not 1: $(cat "$tmp/f.err")"
grep -q "texbench ab of GOOD ${c[0]:0:12} against ${c[5]:0:12} (C6 README) exited with 3" "$tmp/f.err" ||
  fail "a failing ab is not named: $(cat "$tmp/f.err")"
[ ! -e "$tmp/broken-out" ] && [ ! -e "$tmp/broken.sqlite" ] || fail "a failing ab left $(ls -A "$tmp/broken-out" 2>&1)"
HANG=1 TEXBENCH=$tmp/broken "$root/scripts/bisect-perf" "${c[0]}" "${c[5]}" --repo "$tmp/repo" \
  --db "$tmp/broken.sqlite" --out "$tmp/broken-out" >"$tmp/f.out" 2>"$tmp/f.err" &
pid=$!
for _ in $(seq 100); do [ -e "$tmp/broken-out/.${c[5]:0:12}.partial/results.csv" ] && break; sleep 0.1; done
[ -e "$tmp/broken-out/.${c[5]:0:12}.partial/results.csv" ] || { kill "$pid"; fail "the hanging ab never started"; }
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 143 ] || fail "an interrupted bisection: exit $status, not 143: $(cat "$tmp/f.err")"
[ ! -e "$tmp/broken-out" ] && [ ! -e "$tmp/broken.sqlite" ] || fail "an interrupted ab left $(ls -A "$tmp/broken-out" 2>&1)"

# The bisection: GOOD C1, BAD C6; midpoints C3 (good) and C4 (bad), adjacent: C4. Each commit
# is measured against GOOD in one texbench ab (ab's brief launches, paired). On CPU 0 with
# llvmpipe drawing in its thread, as docs/ci measures on a shared runner: a test beside this one
# moves its numbers less.
start=$(date +%s)
status=0
"$root/scripts/bisect-perf" "${c[0]}" "${c[5]}" --repo "$tmp/repo" --filter '^(pom:form=const|phong):' \
  --size 64x64 --db "$tmp/h.sqlite" --out "$tmp/out" --run-args '--cpus 0 --lp-threads 0' \
  >"$tmp/b.out" 2>"$tmp/b.err" || status=$?
took=$(($(date +%s) - start))
[ "$status" -eq 0 ] || fail "bisect-perf exited $status: $(cat "$tmp/b.out" "$tmp/b.err")"
grep -q "^first bad commit: $planted C4 pom slower" "$tmp/b.out" ||
  fail "bisect-perf did not name C4 (${planted:0:12}): $(cat "$tmp/b.out")"
measured=$(grep -c -E '^  [0-9a-f]{12} ' "$tmp/b.out" || true)
[ "$measured" -eq 4 ] || fail "$measured commits measured, not 4: $(cat "$tmp/b.out")"
grep -q "^following .* pom:form=" "$tmp/b.out" || fail "no config of pom was followed: $(cat "$tmp/b.out")"
# The history's confirmation: a change point at C4, or (four commits are few for its p < 0.001)
# its best split there.
grep -q -E "^(confirmed: the history shows the change at ${planted:0:12}|not yet a change point .* best split is at ${planted:0:12})" \
  "$tmp/b.out" || fail "history changes does not put the change at C4: $(cat "$tmp/b.out")"
# Each ab in OUT/<sha of the commit judged> (GOOD's side of BAD's ab is GOOD's run), each side
# filed under its commit, nothing half-written beside them.
for i in 2 3 5; do
  [ -f "$tmp/out/${c[i]:0:12}/current/results.json" ] && [ -f "$tmp/out/${c[i]:0:12}/base/results.json" ] ||
    fail "no ab of C$((i + 1)) in $tmp/out: $(ls -A "$tmp/out")"
done
[ "$(ls -A "$tmp/out" | sort | tr '\n' ' ')" = "$(printf '%s\n' "${c[2]:0:12}" "${c[3]:0:12}" \
  "${c[5]:0:12}" bisect.json | sort | tr '\n' ' ')" ] || fail "unexpected files in OUT: $(ls -A "$tmp/out")"
"$exe" history list --db "$tmp/h.sqlite" --repo "$tmp/repo" >"$tmp/list.txt" || fail "history list"
grep -q "4 runs, 4 commits" "$tmp/list.txt" || fail "the history does not hold 4 runs of 4 commits: $(cat "$tmp/list.txt")"
for i in 0 2 3 5; do
  grep -q "^  ${c[i]:0:12} " "$tmp/list.txt" || fail "C$((i + 1)) is not filed: $(cat "$tmp/list.txt")"
done
ratio=$(/usr/bin/python3 - "$tmp/out/bisect.json" "$planted" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["first_bad"] == sys.argv[2], j["first_bad"]
assert [m["side"] for m in j["measured"]] == ["good", "good", "bad", "bad"], j["measured"]
assert all(m["binary"].startswith("texbench --shaders") for m in j["measured"]), j["measured"]
# The configs followed: pom's (the one technique slowed) moved by the plant, pom:form=const first.
pom = sorted((f for f in j["followed"] if f["config"].startswith("pom:")), key=lambda f: "const" not in f["config"])
assert pom and sorted(f["ratio_good_first_bad"] for f in pom)[len(pom) // 2] >= 1.2, j["followed"]
print(f'{pom[0]["config"]} {pom[0]["ratio_good_first_bad"]:.2f}x slower at C4, {j["abs"]} abs')
PY
) || fail "bisect.json: $(cat "$tmp/out/bisect.json")"
echo "scripts/bisect-perf: named C4 (${planted:0:12}), 4 commits measured in ${took} s; ${ratio}"

# A change the size of a real one (issue 40: a 5% step the quick ab flags, which separate runs
# missed), beside the huge one above.
# shellcheck source=tests/scripts/small_step.sh
. "$root/tests/scripts/small_step.sh"
small_step_bisect "$exe" "$tmp/small" || fail "the 5% bisection"
