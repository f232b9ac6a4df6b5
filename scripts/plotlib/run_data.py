"""A run directory that `texbench run` wrote, read into plain Python values.

Only what the plots need is required; anything missing or damaged is an InputError whose
message names the file and what to do, so scripts/plot can print one line and exit 2.
"""
import csv
import json
import math
import os

import numpy as np


class InputError(Exception):
    pass


def read_json_object(path):
    """A JSON file that must hold an object: run directories' meta.json, a matrix's matrix.json."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path} is not valid JSON ({e})")
    if not isinstance(doc, dict):
        raise InputError(f"{path} is not a JSON object")
    return doc


REQUIRED_COLUMNS = ["name", "technique", "form", "mesh", "tessellation", "triangles", "view",
                    "linear_steps", "binary_steps", "width", "height", "frames", "median_ms",
                    "ci_low_ms", "ci_high_ms", "timing_source", "ratio", "ratio_ci_low",
                    "ratio_ci_high", "compile_ms", "program_bytes", "status", "error"]
NUMERIC = {"tessellation": int, "triangles": int, "view": float, "linear_steps": int,
           "binary_steps": int, "width": int, "height": int, "frames": int, "median_ms": float,
           "ci_low_ms": float, "ci_high_ms": float, "ratio": float, "ratio_ci_low": float,
           "ratio_ci_high": float, "compile_ms": float, "program_bytes": int, "index": int,
           "group": int, "psnr_db": float, "ssim": float, "steps_linear_mean": float,
           "steps_linear_p95": float, "steps_binary_mean": float, "steps_shadow_mean": float,
           "fragments": int, "vertices_shaded": int, "ns_per_fragment": float,
           "rel_cost": float, "rel_ci_low": float, "rel_ci_high": float}
FIT_NUMERIC = ["fixed_ms", "fixed_ci_low", "fixed_ci_high", "slope_ms", "slope_ci_low", "slope_ci_high", "r2"]


class Run:
    """meta (dict), rows (list of dicts, numbers parsed, None where empty), samples on demand."""

    def __init__(self, directory):
        if not os.path.isdir(directory):
            raise InputError(f"no run directory '{directory}'")
        self.dir = directory
        self.meta = self._meta()
        self.columns, self.rows = self._results()
        self._samples = None
        self.fits = self._fits()

    def _meta(self):
        path = os.path.join(self.dir, "meta.json")
        if not os.path.isfile(path):
            raise InputError(f"'{self.dir}' has no meta.json; give a directory that texbench run wrote")
        return read_json_object(path)

    def _results(self):
        path = os.path.join(self.dir, "results.csv")
        if not os.path.isfile(path):
            raise InputError(f"'{self.dir}' has no results.csv; give a directory that texbench run wrote")
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            columns = reader.fieldnames or []
            missing = [c for c in REQUIRED_COLUMNS if c not in columns]
            if missing:
                raise InputError(f"{path} lacks the column(s) {', '.join(missing)}; was it written by texbench run?")
            rows = []
            for line, raw in enumerate(reader, start=2):
                row = dict(raw)
                for key, kind in NUMERIC.items():
                    if key not in row:
                        continue
                    text = row[key]
                    if text in ("", None):
                        row[key] = None
                        continue
                    if key == "psnr_db" and text == "inf":  # a frame identical to its reference
                        row[key] = math.inf
                        continue
                    try:
                        value = float(text)
                        if not math.isfinite(value):
                            raise ValueError
                        row[key] = int(value) if kind is int else value
                    except ValueError:
                        raise InputError(f"{path}:{line}: column '{key}' holds '{text}', not a number")
                rows.append(row)
        return columns, rows

    def _fits(self):
        """fits.csv's fitted lines (runs written before it have none): dicts with `configs` a set
        of config names and the numbers parsed."""
        path = os.path.join(self.dir, "fits.csv")
        if not os.path.isfile(path):
            return []
        out = []
        with open(path, newline="") as f:
            for line, raw in enumerate(csv.DictReader(f), start=2):
                if raw.get("note") or not raw.get("slope_ms"):
                    continue  # listed without a fit
                fit = dict(raw)
                try:
                    for key in FIT_NUMERIC:
                        fit[key] = float(raw[key])
                except (KeyError, ValueError):
                    raise InputError(f"{path}:{line}: a fit's numbers do not parse")
                fit["configs"] = set(raw["configs"].split(";"))
                out.append(fit)
        return out

    def fit_for(self, names, variable):
        """The fit of exactly these configs over `variable`, or None."""
        names = set(names)
        return next((f for f in self.fits if f["variable"] == variable and f["configs"] == names), None)

    def ok_rows(self):
        return [r for r in self.rows if r["status"] == "ok" and r["median_ms"] is not None]

    def samples(self):
        """config name -> numpy array of the reported clock's frame times (ms)."""
        if self._samples is None:
            path = os.path.join(self.dir, "samples.csv")
            if not os.path.isfile(path):
                raise InputError(f"'{self.dir}' has no samples.csv; give a directory that texbench run wrote")
            gpu = {r["name"]: r["timing_source"] == "gpu-query" for r in self.rows}
            values = {}
            with open(path, newline="") as f:
                reader = csv.DictReader(f)
                if not {"config", "cpu_ms", "gpu_ms"} <= set(reader.fieldnames or []):
                    raise InputError(f"{path} lacks the config/cpu_ms/gpu_ms columns")
                for line, row in enumerate(reader, start=2):
                    name = row["config"]
                    text = row["gpu_ms"] if gpu.get(name) else row["cpu_ms"]
                    try:
                        values.setdefault(name, []).append(float(text))
                    except ValueError:
                        raise InputError(f"{path}:{line}: '{text}' is not a frame time")
            self._samples = {k: np.asarray(v) for k, v in values.items()}
        return self._samples

    def rounds(self):
        """rounds.csv's rows with a speed index (round, chunk, configs, start_s, speed_index as
        numbers), in the file's order; [] for a run without one (written before issue 46, or
        not interleaved run-wide)."""
        path = os.path.join(self.dir, "rounds.csv")
        if not os.path.isfile(path):
            return []
        out = []
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if not {"round", "chunk", "configs", "start_s", "speed_index"} <= set(reader.fieldnames or []):
                raise InputError(f"{path} lacks the round/chunk/configs/start_s/speed_index columns")
            for line, raw in enumerate(reader, start=2):
                if raw["speed_index"] == "":
                    continue
                try:
                    row = {"round": int(raw["round"]), "chunk": int(raw["chunk"]), "configs": int(raw["configs"]),
                           "start_s": float(raw["start_s"]), "speed_index": float(raw["speed_index"])}
                except ValueError:
                    raise InputError(f"{path}:{line}: a round's numbers do not parse")
                if not (math.isfinite(row["start_s"]) and row["speed_index"] > 0 and math.isfinite(row["speed_index"])):
                    raise InputError(f"{path}:{line}: speed_index '{raw['speed_index']}' is not a positive number")
                out.append(row)
        return out

    def has_rel_cost(self):
        """Whether every timed config has a relative cost (runs written before issue 46 have none)."""
        ok = self.ok_rows()
        return bool(ok) and all(r.get("rel_cost") is not None for r in ok)

    def describe(self):
        """What was measured on what, for every plot's footer."""
        m = self.meta
        size = f"{m.get('width', '?')}x{m.get('height', '?')}" if "width" in m else m.get("size", "?")
        return (f"{m.get('renderer', '?')} ({m.get('backend', '?')}), {size}, "
                f"timing {m.get('timing_source', '?')}, suite {m.get('suite', '?')}, {m.get('date', '?')}")
