"""A directory that `texbench matrix --out DIR` wrote, read from its matrix.json.

Only what the page draws is required; anything missing is an InputError naming the file."""
import os

from .run_data import InputError, read_json_object

REQUIRED = ["schema_version", "reference", "renderers", "configs", "agreement", "findings", "notes"]


def is_matrix_dir(directory):
    return os.path.isfile(os.path.join(directory, "matrix.json"))


class MatrixData:
    """renderers (labels), configs (dicts with one cell per renderer), agreement, findings."""

    def __init__(self, directory):
        self.dir = directory
        path = os.path.join(directory, "matrix.json")
        doc = read_json_object(path)
        missing = [k for k in REQUIRED if k not in doc]
        if missing:
            raise InputError(f"'{path}' lacks {', '.join(missing)}; write it again with this texbench matrix")
        self.doc = doc
        self.reference = doc["reference"]
        self.renderers = doc["renderers"]
        self.labels = [r["label"] for r in self.renderers]
        self.configs = doc["configs"]
        self.agreement = doc["agreement"]
        self.findings = doc["findings"]
        self.notes = doc["notes"]
        if len(self.labels) < 2 or not self.configs:
            raise InputError(f"'{path}' holds fewer than two renderers or no config")
        for c in self.configs:
            if len(c.get("renderers", [])) != len(self.labels):
                raise InputError(f"'{path}': config {c.get('name')} has not one cell per renderer")

    def ranked(self):
        """Each technique's representative configs (alone, or first of a paired group)."""
        return [c for c in self.configs if c.get("ranked")]

    def with_ratios(self):
        return [c for c in self.configs if any(cell.get("ratio") for cell in c["renderers"])]
