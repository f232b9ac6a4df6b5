"""What `texbench compare --format json` decided about two runs: the two-run page draws these
verdicts, ratios and intervals, so it can never colour a config differently from the gate."""
import json
import os
import shutil
import subprocess

from .run_data import InputError

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def texbench_binary():
    """$TEXBENCH, else this checkout's release or debug build, else texbench on PATH."""
    candidates = [os.environ.get("TEXBENCH", ""),
                  os.path.join(ROOT, "build", "release", "bench", "texbench"),
                  os.path.join(ROOT, "build", "debug", "bench", "texbench"),
                  shutil.which("texbench") or ""]
    for c in candidates:
        if c and os.access(c, os.X_OK) and os.path.isfile(c):
            return c
    raise InputError("comparing two runs needs the texbench binary: build it (scripts/build) or set TEXBENCH")


def compare(base_dir, current_dir, threshold_pct):
    """compare's JSON document. Runs of different renderers or sizes are compared anyway
    (--allow-mismatch) and the page says which keys differ; an exit of 2 (runs that cannot be
    compared) is an InputError carrying compare's own one-line reason."""
    exe = texbench_binary()
    cmd = [exe, "compare", base_dir, current_dir, "--format", "json", "--allow-mismatch",
           "--threshold", f"{threshold_pct:g}"]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise InputError(f"texbench compare did not run: {e}")
    if r.returncode not in (0, 1, 3):  # 3: nothing judged, the report still whole
        lines = r.stderr.strip().splitlines()
        reason = lines[-1] if lines else f"exit {r.returncode}"
        raise InputError(reason.removeprefix("texbench: "))
    try:
        return json.loads(r.stdout)
    except ValueError as e:
        raise InputError(f"texbench compare printed no JSON ({e})")
