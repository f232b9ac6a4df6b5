"""A directory that `texbench compile` wrote: compile.csv (one row per config, target, pass,
stage and SIMD width), meta.json, and where present step_costs.csv and estimate.csv.

Only what the page draws is required; anything missing is an InputError naming the file. A schema-1
compile.csv (Intel alone, before the vendor column) is read as Intel's."""
import csv
import os

from .run_data import InputError, read_json_object

COLUMNS = ["name", "technique", "form", "linear_steps", "binary_steps", "target", "pass", "stage", "simd",
           "instructions", "loops", "cycles", "spills", "fills", "sends", "status", "note"]
NUMBERS = ["linear_steps", "binary_steps", "pass", "instructions", "loops", "cycles", "spills", "fills", "sends",
           "registers", "code_bytes", "occupancy", "latency", "throughput"]
# Each vendor's cost figure (bench/compile/vendor_cost.cpp): what the gate judges and the fit extrapolates.
COST = {"intel": "cycles", "amd": "throughput", "nvidia": "instructions", "qualcomm": "instructions",
        "arm": "cycles", "broadcom": "cycles", "vivante": "instructions"}
VENDORS = ["intel", "nvidia", "amd", "qualcomm", "arm", "broadcom", "vivante"]
MOBILE = {"qualcomm", "arm", "broadcom", "vivante"}  # the phones' and boards' makers (GL ES, turnip)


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
        for r in self.rows:
            r.setdefault("vendor", "intel")
            for k in ("registers", "code_bytes", "occupancy", "latency", "throughput"):
                r.setdefault(k, None)
        self.meta = read_json_object(os.path.join(directory, "meta.json"))
        self.targets = [t for t in self.meta.get("targets", []) if isinstance(t, dict)]
        self.target_names = [t.get("target", "") for t in self.targets]
        step_path = os.path.join(directory, "step_costs.csv")
        self.step_costs = read_table(step_path, ["target", "technique", "form", "stage", "simd"],
                                     ["points", "min_linear", "max_linear", "instructions_base",
                                      "instructions_per_linear", "instructions_per_binary", "instructions_residual",
                                      "cycles_base", "cycles_per_linear", "cycles_per_binary",
                                      "cycles_residual", "cost_base", "cost_per_linear", "cost_per_binary",
                                      "cost_residual"]) if os.path.isfile(step_path) else []
        est_path = os.path.join(directory, "estimate.csv")
        self.estimates = read_table(est_path, ["name", "target", "simd", "est_cycles_per_pixel"],
                                    ["steps_linear_mean", "steps_binary_mean", "est_cycles_per_thread",
                                     "est_cycles_per_pixel", "cpu_ns_per_fragment", "est_cost_per_thread",
                                     "est_cost_per_pixel"]) if os.path.isfile(est_path) else []

    def vendor_of(self, target):
        for r in self.rows:
            if r["target"] == target:
                return r["vendor"] or "intel"
        return "intel"

    def primary(self):
        """Each config's first pass's fragment program on each target that stands for it: the
        narrowest width compiled (Intel's SIMD8, AMD's wave, NVIDIA's one program), as texbench's
        claims and gate take it."""
        best = {}
        for r in self.rows:
            if r["stage"] != "fragment" or r["pass"] != 0 or r["status"] != "ok" or r["simd"] in ("", "vec4"):
                continue
            key = (r["name"], r["target"])
            if key not in best or int(r["simd"]) < int(best[key]["simd"]):
                best[key] = r
        return [r for r in self.rows if best.get((r["name"], r["target"])) is r]

    def fragment8(self):
        """The primary fragment programs (kept by this name for the charts: SIMD8 on Intel)."""
        return self.primary()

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
