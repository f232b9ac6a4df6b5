"""Edits of a recorded run that the page tests start from (tests/plots, tests/browser)."""
import csv
import os


def slow_config(run_dir, name, factor):
    """Makes config `name` `factor` times slower in a run directory, frames (samples.csv) and
    summary (results.csv) alike; returns how many rows each file had for it."""
    hits = {}
    for file, key in (("samples.csv", "config"), ("results.csv", "name")):
        path = os.path.join(run_dir, file)
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
            fields = list(rows[0].keys())
        hits[file] = 0
        for row in rows:
            if row[key] == name:
                hits[file] += 1
                for c in ("cpu_ms", "median_ms", "ci_low_ms", "ci_high_ms", "cpu_median_ms"):
                    if row.get(c):
                        row[c] = repr(float(row[c]) * factor)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
    return hits
