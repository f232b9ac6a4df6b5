"""The page of a frontier dir (`texbench frontier`): per scene, one panel per cost source with
every config's cost against its PSNR (each technique its colour and marker), the frontier as a
step line; the cheapest config for 30, 35 and 40 dB per source; which techniques are on each
source's frontier, against the first source's (the run's renderer). Nothing is judged here:
frontier.csv and frontier.json are texbench's."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import page  # noqa: E402
from .charts import colours  # noqa: E402

MARKERS = "osD^v<>phP*XdH8"


def short(r):
    return " ".join(x for x in (r["technique"], r["budget"], r["form"] if r["form"] != "none" else "") if x)


def psnr_text(v):
    return "exact" if v is not None and math.isinf(v) else ("" if v is None else f"{v:.2f}")


def scatter(data, scene):
    """One panel a source: cost (log) against PSNR at the page's view of that source (the
    summary over views where there is one). An exact image (infinite PSNR) is drawn on the
    panel's top edge, marked."""
    sources = [s for s in data.sources if data.summary_view(s, scene)]
    if not sources:
        return None
    cols = min(4, len(sources))
    rows_high = (len(sources) + cols - 1) // cols
    fig, axes = plt.subplots(rows_high, cols, figsize=(4.2 * cols, 3.4 * rows_high + 1), dpi=100, squeeze=False)
    techniques = sorted({r["technique"] for r in data.rows if r["scene"] == scene})
    colour = colours(techniques)
    marker = {t: MARKERS[i % len(MARKERS)] for i, t in enumerate(techniques)}
    flat = [ax for row in axes for ax in row]
    for ax, source in zip(flat, sources):
        view = data.summary_view(source, scene)
        group = data.group(source, scene, view)
        finite = [r["psnr_db"] for r in group if not math.isinf(r["psnr_db"])]
        top = (max(finite) + 3) if finite else 50
        y = lambda r: top if math.isinf(r["psnr_db"]) else r["psnr_db"]  # noqa: E731
        for t in techniques:
            pts = [r for r in group if r["technique"] == t]
            if pts:
                ax.scatter([r["cost"] for r in pts], [y(r) for r in pts], s=18, color=colour[t], marker=marker[t],
                           label=t, alpha=0.85, edgecolors="none")
        front = sorted((r for r in group if r["on_frontier"]), key=lambda r: r["cost"])
        if front:
            ax.step([r["cost"] for r in front], [y(r) for r in front], where="post", color="black", linewidth=1,
                    label="frontier")
        if any(math.isinf(r["psnr_db"]) for r in group):
            ax.axhline(top, color="#999999", linewidth=0.6, linestyle=":")
            ax.annotate("exact image", (0.02, top), xycoords=("axes fraction", "data"), fontsize=6,
                        color="#555555", va="bottom")
        ax.set_xscale("log")
        where = "over views, " + data.over_views if view == "all" else f"view {view}"
        ax.set_title(f"{source} ({where})", fontsize=8)
        ax.set_xlabel(data.unit(source) + " (log)", fontsize=7)
        ax.set_ylabel("PSNR (dB)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(True, which="both", alpha=0.3)
    for ax in flat[len(sources):]:
        ax.set_visible(False)
    handles, labels = flat[0].get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    for ax in flat[1:len(sources)]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    fig.legend(list(seen.values()), list(seen.keys()), loc="lower center", ncol=min(8, len(seen)), fontsize=7)
    fig.suptitle(f"Cost against PSNR to real geometry: {scene}", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    return fig


def cheapest_table(data):
    """One row a source and scene (at the page's view of it), a column a quality bar: the cheapest
    config reaching it, its cost and PSNR, and the next technique's cheapest with how many times
    dearer it is."""
    cells, order, bars = {}, [], []
    for c in data.doc.get("cheapest", []):
        if c.get("view") != data.summary_view(c.get("source"), c.get("scene")):
            continue
        key = (c.get("source"), c.get("scene"))
        if key not in cells:
            cells[key] = {}
            order.append(key)
        bar = c.get("min_psnr")
        if bar not in bars:
            bars.append(bar)
        best, nxt = c.get("best"), c.get("next_technique")
        if not best:
            cells[key][bar] = "none reaches it"
            continue
        psnr = "exact" if best.get("psnr_exact") else psnr_text(best.get("psnr_db")) + " dB"
        text = f"{short(best)}: {best['cost']:.4g} {best['cost_unit']}, {psnr}"
        if nxt:
            text += f"; next {short(nxt)} x{c['lead']:.3g}"
        cells[key][bar] = text
    if not order:
        return '<p class="note">No config reaches any bar.</p>'
    columns = ["source", "scene"] + [f"{b:g} dB" for b in bars]
    rows = [dict({"source": k[0], "scene": k[1]}, **{f"{b:g} dB": cells[k].get(b, "") for b in bars}) for k in order]
    return page.table(columns, rows)


def techniques_on_frontier(data):
    """Per scene and source, the techniques with a config on the frontier, and how that differs
    from the first source's (the run's renderer): what a GPU's frontier adds or drops."""
    out = []
    for scene in data.scenes():
        base = None
        for source in data.sources:
            view = data.summary_view(source, scene)
            if view is None:
                continue
            on = sorted({r["technique"] for r in data.group(source, scene, view) if r["on_frontier"]})
            if base is None:
                base, base_source = set(on), source
                diff = "(the reference)"
            else:
                added, dropped = sorted(set(on) - base), sorted(base - set(on))
                diff = "; ".join(x for x in (("adds " + ", ".join(added)) if added else "",
                                             ("drops " + ", ".join(dropped)) if dropped else "") if x) or "the same"
                diff += f" (against {base_source})"
            out.append({"scene": scene, "source": source, "techniques on the frontier": ", ".join(on),
                        "against the first source": diff})
    return page.table(["scene", "source", "techniques on the frontier", "against the first source"], out,
                      lambda r: "regressed" if r["against the first source"].startswith(("adds", "drops")) else "")


def frontier_rows(data):
    rows = [{"source": r["source"], "scene": r["scene"], "view": r["view"], "config": short(r), "cost": r["cost"],
             "unit": r["cost_unit"], "PSNR": psnr_text(r["psnr_db"]), "SSIM": r["ssim"], "name": r["name"]}
            for r in data.rows if r["on_frontier"]]
    return page.table(["source", "scene", "view", "config", "cost", "unit", "PSNR", "SSIM", "name"], rows)


def left_out(data):
    counts = {}
    for l in data.doc.get("left_out", []):
        key = (l.get("source", ""), l.get("reason", ""))
        counts[key] = counts.get(key, 0) + 1
    if not counts:
        return "<p>Every config was placed.</p>"
    rows = [{"source": s, "configs": n, "why": why} for (s, why), n in sorted(counts.items())]
    return page.table(["source", "configs", "why"], rows)


def document(data, entries):
    m = data.meta
    run = m.get("run", {}) if isinstance(m.get("run"), dict) else {}
    compile_meta = m.get("compile", {}) if isinstance(m.get("compile"), dict) else {}
    intro = page.facts([
        ("Run", page.esc(f"{run.get('dir', '')} ({run.get('renderer', '')}, suite {run.get('suite', '')})"), True),
        ("Compile", page.esc(f"{compile_meta.get('dir', '')} (Mesa {compile_meta.get('mesa_version', '')})"
                             if compile_meta else "none: the run's renderer alone"), True),
        ("Sources", page.esc(", ".join(data.sources)), True),
        ("Over views", page.esc(f"a config's PSNR over the views is its {data.over_views} view's; its cost the "
                                "mean"), True),
    ]) + ("<p>Each source prices the same configs: the run's renderer by its measured median frame time, each "
          "compile target by its compiler's own estimate per pixel (Intel's cycles, AMD's throughput, NVIDIA's "
          "instructions; fragment program at the steps the march takes, the other stages per fragment). The "
          "PSNR is always the run's, against the height field as real geometry. A config is on the frontier "
          "when no other costs no more and is no worse while better on one; costs never compare across "
          "sources.</p>")
    return page.document("texbench frontier: " + ", ".join(data.sources[:3]) +
                         (f" and {len(data.sources) - 3} more" if len(data.sources) > 3 else ""), [
        ("The cheapest config for 30, 35, 40 dB", cheapest_table(data), "cheapest"),
        ("Techniques on each source's frontier", techniques_on_frontier(data), "techniques"),
        ("Cost against PSNR", page.plots(entries), "plots"),
        ("Every frontier config", frontier_rows(data), "frontier"),
        ("Configs left out", left_out(data), "left-out"),
    ], intro)
