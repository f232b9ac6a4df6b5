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
for dialect in desktop es310 es300; do
  "$texbench" shaders --dialect "$dialect" --out "$dir/$dialect" "${folders[@]}" >/dev/null
  for f in "$dir/$dialect"/*; do
    count=$((count + 1))
    if ! out=$("$validator" "$f" 2>&1); then
      echo "FAILED ($dialect): $f"
      echo "$out"
      failed=$((failed + 1))
    fi
  done
done
echo "$count programs' stages validated (desktop, GLSL ES 3.10, 3.00), $failed failed"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
