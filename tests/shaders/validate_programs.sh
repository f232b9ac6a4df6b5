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
"$texbench" shaders --out "$dir" "${folders[@]}" >/dev/null
count=0 failed=0
for f in "$dir"/*; do
  count=$((count + 1))
  if ! out=$("$validator" "$f" 2>&1); then
    echo "FAILED: $f"
    echo "$out"
    failed=$((failed + 1))
  fi
done
echo "$count programs' stages validated, $failed failed"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
