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
import os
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
        return r.returncode
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
