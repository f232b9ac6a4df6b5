# The gate scaled out, for a suite that outgrows one runner (docs/commands/gate.md, "Scaling
# out"): N matrix jobs each measure one shard of the suite (`--shard I/N`, whole measurement
# units, both builds on the same runner), and one job joins the shards with `texbench merge`
# and judges them whole (Holm's correction then covers every config). tests/scripts/test_gate.sh
# runs these same steps, each as its own process. Copy to .github/workflows/gate-shards.yml.
name: frame-time gate (sharded)
on:
  pull_request:
jobs:
  measure:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - run: scripts/setup
      - uses: actions/cache@v4
        with:
          path: build/gate
          key: texbench-gate-${{ github.event.pull_request.base.sha }}
      - name: One shard of the default suite
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          scripts/gate --shard ${{ matrix.shard }}/4 --out shard --ab-args '--cpus 0 --lp-threads 0' \
            "${{ github.event.pull_request.base.sha }}" default
          cp build/release/bench/texbench shard/texbench   # the join job's merge and compare
      - uses: actions/upload-artifact@v4
        with:
          name: texbench-shard-${{ matrix.shard }}
          path: shard
  judge:
    needs: measure
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      - run: scripts/setup
      - uses: actions/download-artifact@v4
        with:
          pattern: texbench-shard-*
          path: shards
      - name: Join and judge
        run: |
          chmod +x shards/texbench-shard-1/texbench
          status=0
          TEXBENCH=shards/texbench-shard-1/texbench scripts/gate --join --out gate shards/texbench-shard-* || status=$?
          if [ -f gate/summary.md ]; then cat gate/summary.md >>"$GITHUB_STEP_SUMMARY"; fi
          exit "$status"
      - if: always()
        uses: actions/upload-artifact@v4
        with:
          name: texbench-gate
          path: gate
