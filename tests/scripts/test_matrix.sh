#!/usr/bin/env bash
# scripts/matrix end to end on a two-config suite at 16x16 with the build under test: every stack
# of this machine measured, the matrix written, its page drawn with llvmpipe and softpipe on it;
# and its refusals. Usage: test_matrix.sh TEXBENCH_BINARY
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
export TEXBENCH=$1
tmp=$(mktemp -d /tmp/texbench-scripts-matrix-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

printf 'texture:view=45\nrelief:steps=4,1:form=unrolled|uniform:view=45\n' >"$tmp/s.suite"
"$root/scripts/matrix" "$tmp/s.suite" --size 16x16 --out "$tmp/m" -- --min-time 0.02 --max-time 0.05 \
  >"$tmp/stdout" 2>"$tmp/stderr" || fail "scripts/matrix exited $? ($(tail -n 3 "$tmp/stderr"))"
for f in stacks.json matrix.json matrix.csv matrix.md matrix.txt plots/index.html plots/ranks.png; do
  [ -s "$tmp/m/$f" ] || fail "no $f"
done
# Four stacks: llvmpipe through EGL's desktop GL and its GL ES, and OSMesa's two drivers.
[ "$(ls "$tmp/m/runs" | wc -l)" -eq 4 ] || fail "expected a run per stack: $(ls "$tmp/m/runs" | tr '\n' ' ')"
/usr/bin/python3 - "$tmp/m/matrix.json" <<'PY' || fail "matrix.json"
import json, sys
m = json.load(open(sys.argv[1]))
labels = [r["label"] for r in m["renderers"]]
assert labels == ["llvmpipe (egl)", "llvmpipe (egl, gles)", "llvmpipe (osmesa)", "softpipe (osmesa)"], labels
assert [r["timing_source"] for r in m["renderers"]] == ["cpu-wall", "cpu-wall", "cpu-wall", "gpu-query"]
assert len(m["configs"]) == 3 and m["reference"] == "texture:view=45", m["configs"]
assert any(f["statement"].startswith("uniform is slower than unrolled for relief") for f in m["findings"])
PY
grep -q "softpipe (osmesa)" "$tmp/m/plots/index.html" || fail "the page lacks softpipe"
grep -q "llvmpipe (egl)" "$tmp/m/plots/index.html" || fail "the page lacks llvmpipe"
grep -q "llvmpipe (egl, gles)" "$tmp/m/plots/index.html" || fail "the page lacks llvmpipe's GL ES"
grep -q "findings:" "$tmp/stdout" || fail "no findings printed"

# Refusals: a bad size before anything is measured, an --out that holds something, a bad flag.
"$root/scripts/matrix" "$tmp/s.suite" --size 9x --out "$tmp/n" 2>"$tmp/err" && fail "a bad size passed"
[ ! -e "$tmp/n" ] || fail "a refused size left $tmp/n"
"$root/scripts/matrix" "$tmp/s.suite" --out "$tmp/m" 2>"$tmp/err" && fail "a non-empty --out passed"
grep -q "not empty" "$tmp/err" || fail "non-empty --out: $(cat "$tmp/err")"
"$root/scripts/matrix" --frobnicate 2>"$tmp/err" && fail "an unknown flag passed"
grep -q "unknown flag '--frobnicate'" "$tmp/err" || fail "unknown flag: $(cat "$tmp/err")"
echo "scripts/matrix: ok"
