# Sourced by test_bisect.sh and test_busy_runner.sh: a change the size of a real one, bisected.
# small_step_bisect EXE DIR: a throwaway repository of six commits (shaders/ and a README; the
# third adds RELIEF_EXTRA dependent multiply-adds a pixel to relief's fragment stage, about 5% (3.2% at 30, 6.4% at 38, measured)
# slower frame at 64x64 on one core; the others edit the README), bisected by scripts/bisect-perf
# over relief's three forms; it must name the third commit. Prints one line with the ratios and
# the time; returns 1 with the output on a wrong answer.
RELIEF_EXTRA=${RELIEF_EXTRA:-34}

small_step_bisect() {
  local exe=$1 dir=$2 root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  mkdir -p "$dir/repo" || return 1
  local gs=(git -C "$dir/repo" -c user.name=t -c user.email=t@t -c commit.gpgsign=false)
  # Called as `small_step_bisect ... || fail`, so set -e is off in here: every step says so itself.
  "${gs[@]}" init -q && cp -R "$root/shaders" "$dir/repo/shaders" &&
    echo "throwaway repository of small_step.sh" >"$dir/repo/README" &&
    "${gs[@]}" add -A && "${gs[@]}" commit -q -m "S1 shaders and a README" &&
    echo two >>"$dir/repo/README" && "${gs[@]}" commit -q -am "S2 README" || return 1
  # Before the colour is written: a chain the compiler cannot drop, whose result never changes
  # the image (x * x * 0.5 + uv.x stays above -1 for the small uv of a march).
  sed -i "/^  frag_color = countedOr/i\\  float extra = uv.x;\\n  for (int i = 0; i < $RELIEF_EXTRA; ++i) extra = extra * extra * 0.5 + uv.x;\\n  if (extra == -1.0) lit *= 0.5;" \
    "$dir/repo/shaders/techniques/relief/relief.frag"
  grep -q "i < $RELIEF_EXTRA" "$dir/repo/shaders/techniques/relief/relief.frag" || { echo "the plant did not land" >&2; return 1; }
  "${gs[@]}" commit -q -am "S3 relief 5% slower" || return 1
  local i
  for i in 4 5 6; do echo "$i" >>"$dir/repo/README" && "${gs[@]}" commit -q -am "S$i README" || return 1; done
  local c
  mapfile -t c < <("${gs[@]}" rev-list --reverse HEAD)
  [ ${#c[@]} -eq 6 ] || { echo "the small-step repository has ${#c[@]} commits, not 6" >&2; return 1; }
  local start status=0
  start=$(date +%s)
  TEXBENCH=$exe "$root/scripts/bisect-perf" "${c[0]}" "${c[5]}" --repo "$dir/repo" --filter '^relief:' --size 64x64 \
    --db "$dir/h.sqlite" --out "$dir/out" --run-args '--cpus 0 --lp-threads 0' >"$dir/b.out" 2>"$dir/b.err" || status=$?
  if [ "$status" -ne 0 ] || ! grep -q "^first bad commit: ${c[2]} S3 relief 5% slower" "$dir/b.out"; then
    echo "bisect-perf of a 5% step: exit $status, not S3 (${c[2]:0:12}):" >&2
    cat "$dir/b.out" "$dir/b.err" >&2
    return 1
  fi
  echo "5% step: named S3 in $(($(date +%s) - start)) s; $(grep '^following' "$dir/b.out")"
}
