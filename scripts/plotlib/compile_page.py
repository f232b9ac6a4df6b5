"""The page of a compile run (what the GPU compilers of Intel, NVIDIA and AMD made of every
config) and of two compile runs (the compile gate). The verdicts and claims are texbench's own (`texbench compare` and
`texbench claims` as JSON), never judged here."""
import json
import subprocess

from . import compile_data, page
from .texbench import texbench_binary
from .run_data import InputError

WHAT_THEY_ARE = (
    "These are production compilers' output (Intel's back end in Mesa's iris, crocus and ANV drivers and "
    "NVIDIA's in nouveau, started on Mesa's drm-shims; AMD's ACO in RADV, on its null device: no GPU drew "
    "anything) and their own static estimates. They are not frame times, and no figure compares across "
    "vendors: each compiler counts its own instructions. Intel's estimate counts every loop as 10 iterations "
    "whatever its bound, so a loop form's cycles are not comparable with the unrolled form's; the unrolled "
    "(straight-line) figure is the comparable one. AMD's throughput is ACO's model of one wave; nouveau "
    "estimates nothing, so NVIDIA's figure is its instruction count. "
    "The estimate per pixel is a model: the unrolled program's cost figure fitted per step, at the steps the march "
    "really took (a CPU run's counting frames), over the width (SIMD, wave or warp).")


def steps_of(name):
    return name.split("steps=")[1].split(":")[0] if "steps=" in name else ""


def gpu_table(data):
    """Technique and form down, targets across grouped by vendor; each cell the primary fragment
    program's instructions / registers (Intel's compiler names no register count: its cell is
    instructions alone). One row a technique, form and step budget, at its first config."""
    targets = data.target_names or list(dict.fromkeys(r["target"] for r in data.rows))
    by_vendor = {}
    for t in targets:
        by_vendor.setdefault(data.vendor_of(t), []).append(t)
    order = [v for v in page_vendors(by_vendor)]
    columns = [t for v in order for t in by_vendor[v]]
    cells, rows = {}, []
    for r in data.primary():
        key = (r["technique"], r["form"], steps_of(r["name"]))
        if key not in cells:
            cells[key] = {}
            rows.append(key)
        cells[key].setdefault(r["target"], r)
    if not rows:
        return '<p class="note">No fragment program compiled.</p>'
    # Desktop makers, then the phones' and boards' beside them, each maker's targets together.
    kinds = []
    for v in order:
        kind = "mobile" if v in compile_data.MOBILE else "desktop"
        if kinds and kinds[-1][0] == kind:
            kinds[-1][1] += len(by_vendor[v])
        else:
            kinds.append([kind, len(by_vendor[v])])
    head = ('<tr><th rowspan="3">technique</th><th rowspan="3">form</th><th rowspan="3">steps</th>' +
            "".join(f'<th colspan="{n}">{page.esc(k)}</th>' for k, n in kinds) + "</tr><tr>" +
            "".join(f'<th colspan="{len(by_vendor[v])}">{page.esc(v)}</th>' for v in order) + "</tr><tr>" +
            "".join(f"<th>{page.esc(t)}</th>" for t in columns) + "</tr>")

    def cell(r):
        if r is None:
            return "<td></td>"
        inst = page.fmt(r["instructions"])
        regs = "" if r["registers"] is None else " / " + page.fmt(r["registers"])
        return f'<td title="{page.esc(r["name"])}">{inst}{regs}</td>'
    body = "".join("<tr>" + "".join(f"<td>{page.esc(x)}</td>" for x in key) +
                   "".join(cell(cells[key].get(t)) for t in columns) + "</tr>" for key in rows)
    return ("<p>Each cell: the fragment program's instructions / registers (NVIDIA's GPRs, AMD's VGPRs, "
            "Adreno's full registers, V3D's temps; Intel's, Bifrost's and Valhall's compilers report no register "
            "count) as each target's compiler made it: Intel's SIMD8, AMD's wave, NVIDIA's one program, "
            "a tiler's one program (its binning program is a row of its own in compile.csv). Numbers compare "
            "down a column and within a vendor, never across vendors.</p>"
            f'<table id="gpus" class="gpu-table"><thead>{head}</thead><tbody>{body}</tbody></table>')


def page_vendors(by_vendor):
    """Intel, NVIDIA, AMD, then the mobile makers (Qualcomm, Arm, Broadcom, Vivante), then any
    other (a GPU's own driver) in the order met."""
    known = compile_data.VENDORS
    return [v for v in known if v in by_vendor] + [v for v in by_vendor if v not in known]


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
    rows = [{"target": t.get("target"), "vendor": t.get("gpu_vendor", "intel"), "renderer": t.get("renderer"),
             "PCI id": t.get("pci_id"), "driver": t.get("driver"), "API": t.get("api", "gl"),
             "version": t.get("context_version"), "seconds": t.get("seconds"), "ok": t.get("ok"),
             "reason": t.get("reason")} for t in data.targets]
    rows += [{"target": t.get("target"), "ok": False, "reason": t.get("reason")}
             for t in data.meta.get("unavailable", []) if isinstance(t, dict)]
    return page.table(["target", "vendor", "renderer", "PCI id", "driver", "API", "version", "seconds", "ok", "reason"],
                      rows)


def programs_table(data):
    rows = []
    for r in data.primary():
        rows.append({"technique": r["technique"], "form": r["form"], "steps": steps_of(r["name"]),
                     "target": r["target"], "vendor": r["vendor"], "instructions": r["instructions"],
                     "registers": r["registers"], "loops": r["loops"], "cycles": r["cycles"],
                     "throughput": r["throughput"], "occupancy": r["occupancy"], "spills": r["spills"],
                     "sends": r["sends"], "SIMD widths": data.widths(r["name"], r["target"]), "config": r["name"]})
    failed = [{"technique": r["technique"], "form": r["form"], "target": r["target"], "vendor": r["vendor"],
               "config": r["name"], "SIMD widths": r["status"] + ": " + r["note"]}
              for r in data.rows if r["status"] in ("failed", "skipped")]
    columns = ["technique", "form", "steps", "target", "vendor", "instructions", "registers", "loops", "cycles",
               "throughput", "occupancy", "spills", "sends", "SIMD widths", "config"]
    return page.table(columns, rows + failed, lambda r: "regressed" if r.get("instructions") is None else "",
                      table_id="programs")


def step_table(data):
    rows = [r for r in data.step_costs if r["stage"] == "fragment"]
    if not rows:
        return ('<p class="note">This run has no ladder of step budgets to fit a cost per step to: '
                "compile the steps suite (texbench compile --suite steps).</p>")
    columns = ["target", "technique", "simd", "points", "instructions_per_linear", "instructions_per_binary",
               "instructions_residual", "cost_unit", "cost_per_linear", "cost_per_binary", "cost_residual", "spills_from",
               "simd16_dropped_from", "simd32_dropped_from"]
    return ("<p>Least squares over the unrolled form's budgets: base + per linear step x L + per binary step x B, "
            "of the instructions and of each vendor's cost figure (cost_unit: Intel's cycles, AMD's throughput, "
            "Arm's and Broadcom's cycles, NVIDIA's and Qualcomm's instructions). The residual (root mean square) says how straight the line is; "
            "spills_from and *_dropped_from are the least budgets (linear,binary) where that began.</p>" +
            page.table(columns, rows))


def estimate_table(data):
    if not data.estimates:
        return ('<p class="note">No estimate per pixel: compile with --steps-from RUN_DIR, a timing run '
                "measured with --count-steps (and a suite with a step ladder, such as steps).</p>")
    columns = ["name", "target", "simd", "steps_linear_mean", "steps_binary_mean", "cost_unit", "est_cost_per_pixel",
               "est_cycles_per_pixel", "cpu_ns_per_fragment", "cpu_renderer"]
    narrowest = {}
    for e in data.estimates:
        if e["simd"] not in ("", "vec4"):
            k = (e["name"], e["target"])
            narrowest[k] = min(narrowest.get(k, 1 << 30), int(e["simd"]))
    shown = [e for e in data.estimates
             if e["simd"] not in ("", "vec4") and narrowest[(e["name"], e["target"])] == int(e["simd"])]
    return ("<p><b>A model, not a measurement.</b> Each target in its own vendor's unit (cost_unit).</p>" +
            page.table(columns, shown))


def claims_section(data):
    try:
        doc = texbench_json(["claims", data.dir, "--format", "json"])
    except InputError as e:
        return f'<p class="note">texbench claims did not answer: {page.esc(e)}</p>'

    # No colours: a question's answer is neither good nor bad ("unrolling spills: does not hold"
    # is good news), unlike a timing run's claims of the thesis.
    return page.table(["target", "vendor", "question", "verdict", "figures"], doc.get("claims", []))


def document(data, chart_entries):
    m = data.meta
    intro = page.facts([
        ("Measured", "GPU compilers without their GPU: Intel's and NVIDIA's on Mesa's drm-shims, AMD's on RADV's "
                     "null device", False),
        ("Mesa", page.esc(m.get("mesa_version", "")), False),
        ("Targets", page.esc(" ".join(data.target_names)), False),
        ("Suite", page.esc(f"{m.get('suite', '')} ({m.get('configs', '')} configs)"), False),
        ("Time", page.esc(f"{m.get('wall_s', 0):.1f} s"), False),
        ("Command", "<code>" + page.esc(" ".join(m.get("command", []))) + "</code>", True),
    ]) + f"<p>{page.esc(WHAT_THEY_ARE)}</p>"
    return page.document("texbench compile: " + " ".join(data.target_names), [
        ("Every technique on every GPU (fragment program: instructions / registers)", gpu_table(data), "gpus"),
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
        ("Rule", page.esc(f"hurt when a program's cost figure (Intel's cycle estimate, AMD's throughput, NVIDIA's "
                          f"instructions) rises by more than {doc['threshold'] * 100:g}%, it spills more, loses "
                          "occupancy, a SIMD width is dropped, it no longer builds, or it is gone"), True),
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
