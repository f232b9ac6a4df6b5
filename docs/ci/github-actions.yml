# texbench's frame-time gate as a GitHub Actions job (docs/commands/gate.md): a pull request's
# head measured against its base branch on the same runner, both at once (--duet), by scripts/gate; the
# markdown verdict posted as the job summary; the job fails when compare exits 1 (a config
# regressed, no longer runs, or draws another image). Copy to .github/workflows/gate.yml.
name: frame-time gate
on:
  pull_request:
jobs:
  gate:
    runs-on: ubuntu-latest        # a 2-core runner: about 2 to 3 minutes of `ab` for the quick suite
    container: debian:12          # the platform texbench is built and measured on
    steps:
      - name: git, for a full clone (the base is built from it)
        run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: texbench's dependencies (Debian's archive)
        run: scripts/setup
      - name: The base's build, cached by commit
        uses: actions/cache@v4
        with:
          path: build/gate
          key: texbench-gate-${{ github.event.pull_request.base.sha }}
      - name: Gate
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          status=0
          # Both sides at the same moment, a CPU each (the gate's --duet, which sees a 2% change);
          # where a neighbour holds the CPUs as ab starts it takes turns and says so. A runner
          # shared throughout is better pinned, in turns: --ab-args '--cpus 0 --lp-threads 0'
          # (docs/gate.md, "On a shared runner").
          scripts/gate --out gate "${{ github.event.pull_request.base.sha }}" quick || status=$?
          if [ -f gate/summary.md ]; then cat gate/summary.md >>"$GITHUB_STEP_SUMMARY"; fi
          exit "$status"
      - name: The measurements, for a closer look
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: texbench-gate
          path: gate
