"""What `texbench compare --format json` decided about two runs: the two-run page draws these
verdicts, ratios and intervals, so it can never colour a config differently from the gate."""
import json
import subprocess

from .run_data import InputError
from .texbench import last_line, texbench_binary


def compare(base_dir, current_dir, threshold_pct):
    """compare's JSON document. Runs of different renderers or sizes are compared anyway
    (--allow-mismatch) and the page says which keys differ; an exit of 2 (runs that cannot be
    compared) is an InputError carrying compare's own one-line reason."""
    exe = texbench_binary("comparing two runs")
    cmd = [exe, "compare", base_dir, current_dir, "--format", "json", "--allow-mismatch",
           "--threshold", f"{threshold_pct:g}"]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise InputError(f"texbench compare did not run: {e}")
    if r.returncode not in (0, 1, 3):  # 3: nothing judged, the report still whole
        raise InputError(last_line(r.stderr, r.returncode))
    try:
        return json.loads(r.stdout)
    except ValueError as e:
        raise InputError(f"texbench compare printed no JSON ({e})")
