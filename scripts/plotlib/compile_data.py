"""A directory that `texbench compile` wrote: compile.csv (one row per config, target, pass,
stage and SIMD width), meta.json, and where present step_costs.csv and estimate.csv.

Only what the page draws is required; anything missing is an InputError naming the file."""
import csv
import os

from .run_data import InputError, read_json_object

COLUMNS = ["name", "technique", "form", "linear_steps", "binary_steps", "target", "pass", "stage", "simd",
           "instructions", "loops", "cycles", "spills", "fills", "sends", "status", "note"]
NUMBERS = ["linear_steps", "binary_steps", "pass", "instructions", "loops", "cycles", "spills", "fills", "sends"]


def is_compile_dir(directory):
    return os.path.isfile(os.path.join(directory, "compile.csv"))


def read_table(path, required, numbers):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"cannot read '{path}': {e.strerror}")
    if rows and any(c not in rows[0] for c in required):
        missing = [c for c in required if c not in rows[0]]
        raise InputError(f"'{path}' lacks the columns {', '.join(missing)}: not texbench's")
    for r in rows:
        for k in numbers:
            if k in r:
                try:
                    r[k] = float(r[k]) if r[k] != "" else None
                except ValueError:
                    raise InputError(f"'{path}': {k} '{r[k]}' is not a number")
    return rows


class CompileData:
    """rows (compile.csv as dicts, numbers as floats or None), meta, targets (from meta, in order),
    step_costs and estimates (empty lists where the files are absent)."""

    def __init__(self, directory):
        self.dir = directory
        self.rows = read_table(os.path.join(directory, "compile.csv"), COLUMNS, NUMBERS)
        if not self.rows:
            raise InputError(f"'{directory}/compile.csv' has no rows")
        self.meta = read_json_object(os.path.join(directory, "meta.json"))
        self.targets = [t for t in self.meta.get("targets", []) if isinstance(t, dict)]
        self.target_names = [t.get("target", "") for t in self.targets]
        step_path = os.path.join(directory, "step_costs.csv")
        self.step_costs = read_table(step_path, ["target", "technique", "form", "stage", "simd"],
                                     ["points", "min_linear", "max_linear", "instructions_base",
                                      "instructions_per_linear", "instructions_per_binary", "instructions_residual",
                                      "cycles_base", "cycles_per_linear", "cycles_per_binary",
                                      "cycles_residual"]) if os.path.isfile(step_path) else []
        est_path = os.path.join(directory, "estimate.csv")
        self.estimates = read_table(est_path, ["name", "target", "simd", "est_cycles_per_pixel"],
                                    ["steps_linear_mean", "steps_binary_mean", "est_cycles_per_thread",
                                     "est_cycles_per_pixel", "cpu_ns_per_fragment"]) if os.path.isfile(est_path) else []

    def fragment8(self):
        """Each config's first pass's fragment SIMD8 program on each target, where compiled."""
        return [r for r in self.rows if r["stage"] == "fragment" and r["simd"] == "8" and r["pass"] == 0
                and r["status"] == "ok"]

    def widths(self, name, target):
        """'8 16 (32 dropped: why)' for a config's fragment stage on a target."""
        ok, dropped = [], []
        for r in self.rows:
            if r["name"] == name and r["target"] == target and r["stage"] == "fragment" and r["pass"] == 0:
                (ok if r["status"] == "ok" else dropped).append(r)
        text = " ".join(r["simd"] for r in ok)
        if dropped:
            text += "; dropped " + ", ".join(f"SIMD{r['simd']} ({r['note']})" for r in dropped)
        return text
