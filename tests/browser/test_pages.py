#!/usr/bin/python3
"""The report pages in a real browser: scripts/plot draws a recorded run's page and a two-run page
(the same run against a copy with one config made 30% slower), then check_pages.js opens both in
Debian's chromium (headless, puppeteer-core) and checks what a reader would: no console error or
network request, every image, every row, every column sorting both ways, the filter, grouping,
the charts' links, the first screen, 1400 px. ctest runs it (label `browser`); scripts/setup
installs chromium and puppeteer-core.

test_pages.py TEXBENCH [--screenshots DIR] [--run RUN_DIR] [--base DIR --current DIR]
(the options are how the committed screenshots in docs/ were made: a default run, a real ab).
Then the history page (texbench history page): twelve copies of the fixture filed as commits
c01..c12, each config's numbers moved by a seeded 1% and SLOW 30% slower from c07 on, checked by
check_history_page.js: every series drawn, the change at c07 listed and marked on its chart, the
filters, the tooltip.
"""
import argparse
import csv
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURE = os.path.join(ROOT, "tests", "data", "runs", "fixture")
sys.path.insert(0, os.path.join(ROOT, "tests", "plots"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import run_edits  # noqa: E402
from plotlib import gate_verdicts  # noqa: E402
SLOW = "phong:mesh=torus:tess=32:view=45"


def fail(message):
    print(f"test_pages: {message}", file=sys.stderr)
    sys.exit(1)


def plot(env, *args):
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "plot"), *args], env=env,
                       capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        fail(f"scripts/plot {' '.join(args)} failed: {r.stderr.strip()}")
    return r.stdout.strip()


def history_page(texbench, tmp, screenshots):
    """The history page of twelve edited copies of the fixture; check_history_page.js's exit code."""
    db = os.path.join(tmp, "history.sqlite")
    rng = random.Random(7)
    for i in range(1, 13):
        d = os.path.join(tmp, f"h{i:02d}")
        shutil.copytree(FIXTURE, d, ignore=shutil.ignore_patterns("plots*", "images", "samples.csv"))
        with open(os.path.join(d, "meta.json")) as f:
            meta = json.load(f)
        meta["run_id"] = f"history-page-{i:02d}"
        # Each copy says the commit that built it, so one `history add` files all twelve.
        meta.update(git_commit=f"c{i:02d}", git_dirty=False, git_commit_time=f"2026-12-{i:02d}T10:00:00Z")
        with open(os.path.join(d, "meta.json"), "w") as f:
            json.dump(meta, f)
        path = os.path.join(d, "results.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        for row in rows:
            k = math.exp(rng.gauss(0, 0.01)) * (1.3 if i >= 7 and row["name"] == SLOW else 1.0)
            for c in ("median_ms", "ci_low_ms", "ci_high_ms", "cpu_median_ms"):
                if row.get(c):
                    row[c] = repr(float(row[c]) * k)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    r = subprocess.run([texbench, "history", "add", "--db", db] + [os.path.join(tmp, f"h{i:02d}") for i in range(1, 13)],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        fail(f"texbench history add: {r.stderr.strip()}")
    r = subprocess.run([texbench, "history", "changes", "--db", db, "--since", "c01", "--format", "json"],
                       capture_output=True, text=True, timeout=120)
    changes = json.loads(r.stdout)
    if [(c["config"], c["after_commit"]) for c in changes["changes"]] != [(SLOW, "c07")]:
        fail(f"history changes found {[(c['config'], c['after_commit']) for c in changes['changes']]}, "
             f"not {SLOW} at c07")
    out = os.path.join(tmp, "history-page")
    r = subprocess.run([texbench, "history", "page", "--db", db, "--out", out], capture_output=True, text=True,
                       timeout=120)
    if r.returncode != 0:
        fail(f"texbench history page: {r.stderr.strip()}")
    cmd = ["node", os.path.join(HERE, "check_history_page.js"), "--page", os.path.join(out, "index.html"),
           "--series", str(changes["series"]), "--changes", "1", "--commit", "c07", "--technique", "phong"]
    if screenshots:
        cmd += ["--screenshots", os.path.abspath(screenshots)]
    return subprocess.run(cmd, cwd=HERE, timeout=600).returncode


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument("texbench")
    p.add_argument("--screenshots")
    p.add_argument("--run", default=FIXTURE)
    p.add_argument("--base")
    p.add_argument("--current")
    args = p.parse_args(argv)
    modules = os.path.join(HERE, "node_modules", "puppeteer-core")
    if not os.path.isdir(modules):
        fail(f"puppeteer-core is not installed in {HERE}: run scripts/setup")
    if not shutil.which("chromium"):
        fail("chromium is not installed: run scripts/setup (Debian's chromium)")
    os.environ["TEXBENCH"] = args.texbench  # the binary gate_verdicts asks, as scripts/plot does
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    tmp = tempfile.mkdtemp(prefix="texbench-browser-")
    try:
        run = os.path.join(tmp, "run")
        shutil.copytree(args.run, run, ignore=shutil.ignore_patterns("plots*"))
        run_page = plot(env, run)
        with open(os.path.join(run, "results.csv"), newline="") as f:
            rows = sum(1 for _ in csv.DictReader(f))
        if args.base:
            base, current = args.base, args.current
            out = os.path.join(tmp, "cmp")
            compare_page = plot(env, base, current, "--out", out)
        else:
            base, current = os.path.join(tmp, "base"), os.path.join(tmp, "current")
            shutil.copytree(FIXTURE, base, ignore=shutil.ignore_patterns("plots*"))
            shutil.copytree(FIXTURE, current, ignore=shutil.ignore_patterns("plots*"))
            if not all(run_edits.slow_config(current, SLOW, 1.3).values()):
                fail(f"{SLOW} is not in the fixture")
            compare_page = plot(env, base, current, "--out", os.path.join(tmp, "cmp"))
        decided = gate_verdicts.compare(base, current, 5)  # what the page drew, asked the same way
        order = os.path.join(tmp, "order.txt")
        with open(order, "w") as f:
            f.write("\n".join(c["name"] for c in decided["configs"]))
        cmd = ["node", os.path.join(HERE, "check_pages.js"), "--run", run_page, "--rows", str(rows),
               "--compare", compare_page, "--order", order]
        if args.screenshots:
            os.makedirs(args.screenshots, exist_ok=True)
            cmd += ["--screenshots", os.path.abspath(args.screenshots)]
        r = subprocess.run(cmd, cwd=HERE, timeout=600)
        return max(r.returncode, history_page(args.texbench, tmp, args.screenshots))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
