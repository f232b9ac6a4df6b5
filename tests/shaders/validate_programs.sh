#!/usr/bin/env bash
# Every program of every technique, form and shadow setting, as texbench hands it to the driver,
# through Debian's glslangValidator (the reference GLSL front end), the example technique folders
# (examples/*/) with them. Usage: TEXBENCH VALIDATOR DIR
set -euo pipefail
texbench=$1 validator=$2 dir=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
folders=()
for f in "$root"/examples/*/technique.toml; do [ -f "$f" ] && folders+=(--techniques "$(dirname "$f")"); done
rm -rf "$dir"
count=0 failed=0
# Each as a desktop context gets it, and as GL ES 3.1 and 3.0 contexts do (--api gles, the mobile
# compile targets): the same programs as GLSL ES 3.10 and 3.00 (3.20 where tessellated).
# One validator process a dialect (each file compiled on its own, its stage from its extension:
# 0.3 s against 17 s for a process a file); only where it fails, a process a file names them.
for dialect in desktop es310 es300; do
  "$texbench" shaders --dialect "$dialect" --out "$dir/$dialect" "${folders[@]}" >/dev/null
  files=("$dir/$dialect"/*)
  count=$((count + ${#files[@]}))
  "$validator" "${files[@]}" >/dev/null 2>&1 && continue
  for f in "${files[@]}"; do
    if ! out=$("$validator" "$f" 2>&1); then
      echo "FAILED ($dialect): $f"
      echo "$out"
      failed=$((failed + 1))
    fi
  done
  [ "$failed" -gt 0 ] || { echo "FAILED ($dialect): the validator failed on all the files at once, and on none alone"; failed=1; }
done
echo "$count programs' stages validated (desktop, GLSL ES 3.10, 3.00), $failed failed"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
