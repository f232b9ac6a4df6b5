"""The page of a compile run (what Intel's GPU compilers made of every config) and of two compile
runs (the compile gate). The verdicts and claims are texbench's own (`texbench compare` and
`texbench claims` as JSON), never judged here."""
import json
import subprocess

from . import page
from .gate_verdicts import texbench_binary
from .run_data import InputError

WHAT_THEY_ARE = (
    "These are a production compiler's output (Intel's back end in Mesa's iris and crocus drivers, "
    "started on Mesa's drm-shim: no GPU drew anything) and its own static estimate of cycles. They are not "
    "frame times. Mesa's estimate counts every loop as 10 iterations whatever its bound, so a loop form's "
    "cycles are not comparable with the unrolled form's; the unrolled (straight-line) figure is the comparable one. "
    "The estimate per pixel is a model: the unrolled program's cycles fitted per step, at the steps the march "
    "really took (a CPU run's counting frames), over the SIMD width.")


def texbench_json(args):
    exe = texbench_binary()
    try:
        r = subprocess.run([exe] + args, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise InputError(f"texbench did not run: {e}")
    if r.returncode not in (0, 1):
        lines = r.stderr.strip().splitlines()
        raise InputError((lines[-1] if lines else f"exit {r.returncode}").removeprefix("texbench: "))
    try:
        return json.loads(r.stdout)
    except ValueError as e:
        raise InputError(f"texbench printed no JSON ({e})")


def targets_table(data):
    rows = [{"target": t.get("target"), "renderer": t.get("renderer"), "PCI id": t.get("pci_id"),
             "driver": t.get("driver"), "GL": t.get("context_version"), "seconds": t.get("seconds"),
             "ok": t.get("ok"), "reason": t.get("reason")} for t in data.targets]
    return page.table(["target", "renderer", "PCI id", "driver", "GL", "seconds", "ok", "reason"], rows)


def programs_table(data):
    rows = []
    for r in data.fragment8():
        rows.append({"technique": r["technique"], "form": r["form"], "steps": r["name"].split("steps=")[1].split(":")[0]
                     if "steps=" in r["name"] else "", "target": r["target"], "instructions": r["instructions"],
                     "loops": r["loops"], "cycles": r["cycles"], "spills": r["spills"], "sends": r["sends"],
                     "SIMD widths": data.widths(r["name"], r["target"]), "config": r["name"]})
    failed = [{"technique": r["technique"], "form": r["form"], "target": r["target"], "config": r["name"],
               "SIMD widths": r["status"] + ": " + r["note"]} for r in data.rows if r["status"] in ("failed", "skipped")]
    columns = ["technique", "form", "steps", "target", "instructions", "loops", "cycles", "spills", "sends",
               "SIMD widths", "config"]
    return page.table(columns, rows + failed, lambda r: "regressed" if r.get("instructions") is None else "",
                      table_id="programs")


def step_table(data):
    rows = [r for r in data.step_costs if r["stage"] == "fragment"]
    if not rows:
        return ('<p class="note">This run has no ladder of step budgets to fit a cost per step to: '
                "compile the steps suite (texbench compile --suite steps).</p>")
    columns = ["target", "technique", "simd", "points", "instructions_per_linear", "instructions_per_binary",
               "instructions_residual", "cycles_per_linear", "cycles_per_binary", "cycles_residual", "spills_from",
               "simd16_dropped_from", "simd32_dropped_from"]
    return ("<p>Least squares over the unrolled form's budgets: base + per linear step x L + per binary step x B. "
            "The residual (root mean square, in instructions or cycles) says how straight the line is; "
            "spills_from and *_dropped_from are the least budgets (linear,binary) where that began.</p>" +
            page.table(columns, rows))


def estimate_table(data):
    if not data.estimates:
        return ('<p class="note">No estimate per pixel: compile with --steps-from RUN_DIR, a timing run '
                "measured with --count-steps (and a suite with a step ladder, such as steps).</p>")
    columns = ["name", "target", "simd", "steps_linear_mean", "steps_binary_mean", "est_cycles_per_pixel",
               "cpu_ns_per_fragment", "cpu_renderer"]
    return ("<p><b>A model, not a measurement.</b></p>" +
            page.table(columns, [e for e in data.estimates if e["simd"] == "8"]))


def claims_section(data):
    try:
        doc = texbench_json(["claims", data.dir, "--format", "json"])
    except InputError as e:
        return f'<p class="note">texbench claims did not answer: {page.esc(e)}</p>'

    # No colours: a question's answer is neither good nor bad ("unrolling spills: does not hold"
    # is good news), unlike a timing run's claims of the thesis.
    return page.table(["target", "question", "verdict", "figures"], doc.get("claims", []))


def document(data, chart_entries):
    m = data.meta
    intro = page.facts([
        ("Measured", "Intel GPU compilers on Mesa's drm-shim (no GPU)", False),
        ("Mesa", page.esc(m.get("mesa_version", "")), False),
        ("Targets", page.esc(" ".join(data.target_names)), False),
        ("Suite", page.esc(f"{m.get('suite', '')} ({m.get('configs', '')} configs)"), False),
        ("Time", page.esc(f"{m.get('wall_s', 0):.1f} s"), False),
        ("Command", "<code>" + page.esc(" ".join(m.get("command", []))) + "</code>", True),
    ]) + f"<p>{page.esc(WHAT_THEY_ARE)}</p>"
    return page.document("texbench compile: " + " ".join(data.target_names), [
        ("Targets", targets_table(data), "targets"),
        ("The thesis's loop-form questions, per compiler", claims_section(data), "claims"),
        ("Every program (fragment stage, SIMD8; the widths compiled and dropped)", programs_table(data), "programs"),
        ("Cost per step", step_table(data), "steps"),
        ("Estimated cost per pixel", estimate_table(data), "estimate"),
        ("Charts", page.plots(chart_entries), "plots"),
    ], intro)


def gate_document(base, current, threshold):
    doc = texbench_json(["compare", base.dir, current.dir, "--format", "json", "--allow-mismatch",
                         "--threshold", f"{threshold:g}"])

    def cls(c):
        return {"hurt": "regressed", "helped": "improved"}.get(c["verdict"], "")
    changed = [dict(c, reasons="; ".join(c["reasons"])) for c in doc["configs"] if c["verdict"] != "unchanged"]
    verdict = "failed" if doc["failed"] else "passed"
    intro = page.facts([
        ("Compile gate", page.esc(f"{verdict}: {doc['hurt']} hurt, {doc['helped']} helped, "
                                  f"{doc['unchanged']} unchanged (configs x targets)"), True),
        ("Rule", page.esc(f"hurt when a program's cycle estimate rises by more than {doc['threshold'] * 100:g}%, "
                          "it spills more, a SIMD width is dropped, or it no longer builds"), True),
        ("Mesa", page.esc(doc.get("mesa_version", "")), False),
        ("Targets", page.esc(doc.get("targets", "")), False),
    ]) + f"<p>{page.esc(WHAT_THEY_ARE)}</p>"
    totals = page.table(["stat", "shared_base", "shared_current", "affected_base", "affected_current", "helped",
                         "hurt"], doc["totals"])
    body = (page.table(["verdict", "name", "target", "cycles_ratio", "reasons"], changed, cls) if changed
            else "<p>No program changed.</p>")
    notes = "".join(f'<p class="note">{page.esc(n)}</p>' for n in doc.get("notes", []))
    return page.document(f"texbench compile gate: {base.dir} -> {current.dir}", [
        ("What changed", body + notes, "changed"),
        ("Totals (as Mesa's shader-db reports them)", totals, "totals"),
    ], intro)
