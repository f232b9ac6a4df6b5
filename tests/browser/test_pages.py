#!/usr/bin/python3
"""The report pages in a real browser: scripts/plot draws a recorded run's page and a two-run page
(the same run against a copy with one config made 30% slower), then check_pages.js opens both in
Debian's chromium (headless, puppeteer-core) and checks what a reader would: no console error or
network request, every image, every row, every column sorting both ways, the filter, grouping,
the charts' links, the first screen, 1400 px. ctest runs it (label `browser`); scripts/setup
installs chromium and puppeteer-core.

test_pages.py TEXBENCH [--screenshots DIR] [--run RUN_DIR] [--base DIR --current DIR]
(the options are how the committed screenshots in docs/ were made: a default run, a real ab).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURE = os.path.join(ROOT, "tests", "data", "runs", "fixture")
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


def slowed_copy(src, dest, name, factor):
    """A copy of a run with one config's frames and summary `factor` times slower."""
    shutil.copytree(src, dest)
    for file, key in (("samples.csv", "config"), ("results.csv", "name")):
        path = os.path.join(dest, file)
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
            fields = list(rows[0].keys())
        for row in rows:
            if row[key] == name:
                for c in ("cpu_ms", "median_ms", "ci_low_ms", "ci_high_ms", "cpu_median_ms"):
                    if row.get(c):
                        row[c] = repr(float(row[c]) * factor)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)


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
    env = dict(os.environ, TEXBENCH=args.texbench, PYTHONDONTWRITEBYTECODE="1")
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
            slowed_copy(FIXTURE, current, SLOW, 1.3)
            compare_page = plot(env, base, current, "--out", os.path.join(tmp, "cmp"))
        decided = json.loads(subprocess.run(
            [args.texbench, "compare", base, current, "--format", "json", "--allow-mismatch"],
            capture_output=True, text=True, timeout=300).stdout)
        order = os.path.join(tmp, "order.txt")
        with open(order, "w") as f:
            f.write("\n".join(c["name"] for c in decided["configs"]))
        cmd = ["node", os.path.join(HERE, "check_pages.js"), "--run", run_page, "--rows", str(rows),
               "--compare", compare_page, "--order", order]
        if args.screenshots:
            os.makedirs(args.screenshots, exist_ok=True)
            cmd += ["--screenshots", os.path.abspath(args.screenshots)]
        r = subprocess.run(cmd, cwd=HERE, timeout=600)
        return r.returncode
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
