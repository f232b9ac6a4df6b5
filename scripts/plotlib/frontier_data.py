"""A directory that `texbench frontier` wrote: frontier.csv (one row per config, cost source and
view, with its place on the frontier) and frontier.json (the sources, the configs left out, the
cheapest config per quality bar). The frontier is texbench's (bench/analysis/frontier.cpp): this
reads it and never judges dominance again. Anything missing or damaged is an InputError."""
import csv
import math
import os

from .run_data import InputError, read_json_object

COLUMNS = ["source", "view", "name", "technique", "form", "linear_steps", "binary_steps", "cost", "cost_unit",
           "psnr_db", "ssim", "on_frontier", "dominated_by", "scene", "budget", "budget_rank", "cost_low",
           "cost_high", "psnr_mean_db", "psnr_worst_db", "views", "tied_with"]
NUMBERS = ["linear_steps", "binary_steps", "cost", "psnr_db", "ssim", "budget_rank", "cost_low", "cost_high",
           "psnr_mean_db", "psnr_worst_db", "views"]


def is_frontier_dir(directory):
    """Either file by that name (a dir that lost one is a frontier dir texbench check refuses)."""
    return any(os.path.lexists(os.path.join(directory, f)) for f in ("frontier.csv", "frontier.json"))


class FrontierData:
    def __init__(self, directory):
        self.dir = directory
        self.doc = read_json_object(os.path.join(directory, "frontier.json"))
        if self.doc.get("kind") != "frontier":
            raise InputError(f"'{directory}/frontier.json' is not a frontier (its kind is not \"frontier\")")
        path = os.path.join(directory, "frontier.csv")
        try:
            with open(path, newline="") as f:
                self.rows = list(csv.DictReader(f))
        except OSError as e:
            raise InputError(f"cannot read '{path}': {e.strerror}")
        except csv.Error as e:
            raise InputError(f"'{path}' is not CSV: {e}")
        if self.rows and any(c not in self.rows[0] for c in COLUMNS):
            missing = [c for c in COLUMNS if c not in self.rows[0]]
            raise InputError(f"'{path}' lacks the columns {', '.join(missing)}: not texbench's frontier.csv")
        for r in self.rows:
            for k in NUMBERS:
                try:
                    r[k] = float(r[k]) if r[k] not in ("", None) else None
                except ValueError:
                    raise InputError(f"'{path}': {k} '{r[k]}' is not a number")
            if r["cost"] is None or not r["cost"] > 0 or r["psnr_db"] is None or math.isnan(r["psnr_db"]):
                raise InputError(f"'{path}': config '{r['name']}' has no cost or PSNR")
            r["on_frontier"] = r["on_frontier"] == "1"
        self.sources = [s["source"] for s in self.doc.get("sources", [])] or list(
            dict.fromkeys(r["source"] for r in self.rows))
        self.meta = self.doc.get("meta", {})
        self.over_views = self.doc.get("over_views", "worst")

    def scenes(self):
        return list(dict.fromkeys(r["scene"] for r in self.rows))

    def summary_view(self, source, scene):
        """The view the page shows for a source and scene: the summary over views where there is
        one, else the one view it has (the first, where --views left several without a summary)."""
        views = [r["view"] for r in self.rows if r["source"] == source and r["scene"] == scene]
        return "all" if "all" in views else (views[0] if views else None)

    def group(self, source, scene, view):
        return [r for r in self.rows if r["source"] == source and r["scene"] == scene and r["view"] == view]

    def unit(self, source):
        for r in self.rows:
            if r["source"] == source:
                return r["cost_unit"]
        return ""
