"""The texbench binary, for what the page must decide as texbench does: whether a directory is
whole (`texbench check`, the readers compare, claims and frontier use) and how two runs compare
(gate_verdicts). One reader per file kind: the page never accepts what texbench refuses."""
import os
import shutil
import subprocess

from .run_data import InputError

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def texbench_binary(why="reading texbench's files"):
    """$TEXBENCH, else this checkout's release or debug build, else texbench on PATH."""
    candidates = [os.environ.get("TEXBENCH", ""),
                  os.path.join(ROOT, "build", "release", "bench", "texbench"),
                  os.path.join(ROOT, "build", "debug", "bench", "texbench"),
                  shutil.which("texbench") or ""]
    for c in candidates:
        if c and os.access(c, os.X_OK) and os.path.isfile(c):
            return c
    raise InputError(f"{why} needs the texbench binary: build it (scripts/build) or set TEXBENCH")


def last_line(stderr, returncode):
    lines = stderr.strip().splitlines()
    return (lines[-1] if lines else f"exit {returncode}").removeprefix("texbench: ")


def check(directory, kind):
    """`texbench check --kind KIND DIR`: nothing when the directory is whole, else an InputError
    carrying the reader's own one line (a check that exits 2 names the file and what is wrong)."""
    exe = texbench_binary()
    try:
        r = subprocess.run([exe, "check", "--kind", kind, directory], capture_output=True, text=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise InputError(f"texbench check did not run: {e}")
    if r.returncode != 0:
        raise InputError(last_line(r.stderr, r.returncode))
