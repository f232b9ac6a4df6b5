# texbench's frame-time history as a GitHub Actions job (docs/commands/history.md): every merge
# to main is gated against its first parent by scripts/gate, its measured side filed in the
# history (--record), and the job fails when `texbench history changes` finds a regression that
# starts at the commit just merged (exit 1), even when the gate alone passed it (a 1% step every
# merge passes every gate and is found here once the history holds its level). The history file
# lives in the Actions cache between jobs: a cache entry is immutable, so each job saves a new
# one (keyed by its run id) and restores the newest (restore-keys prefix). One job at a time
# (concurrency), so no merge's point is lost to another job's save. The page and the file are
# also kept as an artifact: if the cache is evicted (7 days unused), download the last artifact
# and `texbench history merge` it into a new file. A commit the history could judge nothing at
# (every point measured busy on its own CPUs, or a history of fewer than 3 commits) fails the job
# (exit 3: never a silent pass); set ALLOW_UNJUDGED to 1 for a new history's first two merges.
# Copy to .github/workflows/history.yml.
name: frame-time history
on:
  push:
    branches: [main]
concurrency:
  group: texbench-history
  cancel-in-progress: false
jobs:
  history:
    runs-on: ubuntu-latest        # the same runner class every time: a history is one machine class
    container: debian:12
    env:
      ALLOW_UNJUDGED: ''          # '1' while the history holds fewer than 3 commits
    steps:
      - name: git, for a full clone (the base is built from it, and git orders the commits)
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
          key: texbench-gate-${{ github.event.before }}
      - name: The history so far
        uses: actions/cache/restore@v4
        with:
          path: reports/history.sqlite
          key: texbench-history-${{ github.run_id }}
          restore-keys: texbench-history-
      - name: Gate the merge against its parent, and file it
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          mkdir -p reports
          status=0
          # The same placement every time: a point measured another way is another series.
          scripts/gate --out gate --record reports/history.sqlite ${ALLOW_UNJUDGED:+--allow-unjudged} \
            --ab-args '--cpus 0 --lp-threads 0' HEAD~1 quick || status=$?
          if [ -f gate/summary.md ]; then cat gate/summary.md >>"$GITHUB_STEP_SUMMARY"; fi
          exit "$status"
      - name: What the history says of this commit
        if: always()
        run: |
          tb=build/release/bench/texbench
          status=0
          "$tb" history changes --db reports/history.sqlite --format markdown >history.md || status=$?
          cat history.md >>"$GITHUB_STEP_SUMMARY"
          # 3: nothing judged at this commit (the reason is in the report's verdict).
          if [ "$status" -eq 3 ] && [ -n "$ALLOW_UNJUDGED" ]; then status=0; fi
          "$tb" history page --db reports/history.sqlite --out history-page
          exit "$status"
      - name: Keep the history for the next merge
        if: always()
        uses: actions/cache/save@v4
        with:
          path: reports/history.sqlite
          key: texbench-history-${{ github.run_id }}
      - name: The history and its page, for a closer look
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: texbench-history
          path: |
            reports/history.sqlite
            history-page
