#!/usr/bin/env bash
# scripts/rerun-spread on hand-made runs whose figures are known: the changes between runs, the
# order swaps (of close pairs and of pairs whose intervals are apart), the coverage; its
# refusals. Usage: test_rerun_spread.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/texbench-rerun-spread-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# run DIR then "name rel low high" lines (median_ms = rel * 10, its interval likewise).
run() {
  local dir=$1; shift
  mkdir -p "$dir"
  echo "name,status,median_ms,ci_low_ms,ci_high_ms,rel_cost,rel_ci_low,rel_ci_high" >"$dir/results.csv"
  for line in "$@"; do
    set -- $line
    awk -v n="$1" -v v="$2" -v l="$3" -v h="$4" 'BEGIN { printf "%s,ok,%g,%g,%g,%s,%s,%s\n", n, v * 10, l * 10, h * 10, v, l, h }' \
      >>"$dir/results.csv"
  done
}
# a and b close (1.1x apart) and swapped in the second run; c far from both, 2% dearer there.
run "$tmp/r1" "a 1.00 0.99 1.01" "b 1.10 1.09 1.11" "c 5.00 4.95 5.05"
run "$tmp/r2" "a 1.12 1.11 1.13" "b 1.10 1.09 1.105" "c 5.10 5.05 5.15"
out=$("$root/scripts/rerun-spread" "$tmp/r1" "$tmp/r2" --json)
/usr/bin/python3 - "$out" <<'PY' || fail "the figures: $out"
import json, sys
s = json.loads(sys.argv[1])
p = s["pairs"][0]
assert p["configs"] == 3
assert abs(p["median_change"] - 0.02) < 1e-9, p      # changes 12%, 0%, 2%: median 2%
assert abs(p["max_change"] - 0.12) < 1e-9 and p["worst"] == "a", p
assert p["swaps"] == 1 and p["close_pairs"] == 1 and p["swaps_close"] == 1, p
# a and b's intervals are apart in both runs and they swapped: the swap a reader would have trusted.
assert p["separate_pairs"] == 3 and p["swaps_separate"] == 1, p
# b's value holds in both directions, a's and c's in neither: 2 of 6.
assert p["covered"] == 2 and p["coverage_of"] == 6, p
assert abs(s["coverage"] - 2 / 6) < 1e-9
PY
text=$("$root/scripts/rerun-spread" "$tmp/r1" "$tmp/r2" --column median_ms)
grep -q "^median_ms: 2 runs, 1 pairs of runs" <<<"$text" || fail "the median_ms column: $text"

# Refusals: one line, exit 2.
refused() {
  local want=$1; shift
  local err
  if err=$("$root/scripts/rerun-spread" "$@" 2>&1 >/dev/null); then fail "accepted $*"; fi
  [ "$(wc -l <<<"$err")" -eq 1 ] || fail "more than one line for $*: $err"
  grep -qF -- "$want" <<<"$err" || fail "for $* expected '$want', got: $err"
}
refused "give two run directories" "$tmp/r1"
refused "no results.csv" "$tmp/r1" "$tmp/none"
refused "--column 'x'" "$tmp/r1" "$tmp/r2" --column x
refused "--close" "$tmp/r1" "$tmp/r2" --close 0.5
run "$tmp/bad" "a 1.00 1.02 1.03"
refused "outside its interval" "$tmp/r1" "$tmp/bad"
mkdir -p "$tmp/old"
printf "name,status\na,ok\n" >"$tmp/old/results.csv"
refused "lacks the rel_cost" "$tmp/r1" "$tmp/old"
echo "rerun-spread: ok"
