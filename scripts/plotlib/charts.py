"""The comparisons, one function a chart. Each takes a Run, draws with matplotlib and returns
(figure, names of the configs it drew), or None when the run holds nothing that chart can show
(the page says so); the page links each chart to its rows by those names.
"""
from collections import defaultdict

import matplotlib
import numpy as np

matplotlib.use("Agg")  # files only: no display is needed or wanted
import matplotlib.colors  # noqa: E402
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from . import run_data  # noqa: E402

WIDTH, HEIGHT, DPI = 10, 6, 100  # 1000x600 pixels
FORM_STYLE = {"unrolled": "o-", "const": "s--", "uniform": "^-.", "dynamic": "d:", "none": "o-"}


def colours(names):
    """One distinct colour a technique, the same in every panel (tab20 holds all sixteen)."""
    tab20 = plt.get_cmap("tab20").colors
    palette = tab20[0::2] + tab20[1::2]  # the strong shades first, then their light partners
    return {n: palette[i % len(palette)] for i, n in enumerate(sorted(names))}


def figure(title, run_text, rows_high=1, cols=1, height=HEIGHT):
    fig, axes = plt.subplots(rows_high, cols, figsize=(WIDTH, height), dpi=DPI, squeeze=False)
    fig.suptitle(title, fontsize=13)
    fig.text(0.5, 0.01, run_text, ha="center", va="bottom", fontsize=8, color="#555555")
    return fig, axes


def finish(fig):
    fig.tight_layout(rect=(0, 0.04, 1, 0.95))
    return fig


def error_bars(rows, key="median_ms", low="ci_low_ms", high="ci_high_ms"):
    lows = [max(r[key] - r[low], 0) if r[low] is not None else 0 for r in rows]
    highs = [max(r[high] - r[key], 0) if r[high] is not None else 0 for r in rows]
    return [lows, highs]


def default_config(rows):
    """Per technique, its plainest config: on the plane, nearest 45 degrees, fewest fields, the
    middle tessellation; the first form of a group (unrolled in the built-in suites)."""
    by_technique = defaultdict(list)
    for r in rows:
        if r["ratio"] is not None and r["ratio"] != 1:
            continue  # a group's later members: the first stands for the group
        by_technique[r["technique"]].append(r)
    chosen = {}
    for technique, candidates in by_technique.items():
        tess = sorted({c["tessellation"] for c in candidates})
        mid = tess[len(tess) // 2]
        chosen[technique] = min(candidates, key=lambda c: (c["mesh"] != "plane", abs(c["view"] - 45),
                                                           c["name"].count(":"), abs(c["tessellation"] - mid)))
    return chosen


def technique_times(run):
    """Each technique at its plainest config, sorted by cost: its rel_cost (each block over its
    round's geometric mean: a machine that changed speed during the run leaves it where it was)
    where the run has relative costs, with the median ms beside it for scale; else the median
    frame time."""
    rows = run.ok_rows()
    if not rows:
        return None
    rel = run.has_rel_cost()
    key, low, high = ("rel_cost", "rel_ci_low", "rel_ci_high") if rel else ("median_ms", "ci_low_ms", "ci_high_ms")
    chosen = sorted(default_config(rows).values(), key=lambda r: r[key])
    spread = (run.meta.get("speed") or {}).get("spread")
    moved = f" (speed moved {100 * spread:.1f}% over the run)" if rel and isinstance(spread, (int, float)) else ""
    title = ("Relative cost per technique, its plainest config" + moved if rel else
             "Median frame time per technique (its plainest config in this run)")
    fig, ax = figure(title, run.describe())
    ax = ax[0][0]
    names = [r["technique"] for r in chosen]
    ax.barh(names, [r[key] for r in chosen], xerr=error_bars(chosen, key, low, high), color="#4878a8",
            ecolor="black", capsize=3)
    # The label starts past the whisker's end, so the interval never runs through it, and says
    # which config the bar is (its fields beyond the technique).
    for i, r in enumerate(chosen):
        end = max(r[high] or r[key], r[key])
        figure_text = f"{r['rel_cost']:.3g}  ({r['median_ms']:.2f} ms)" if rel else f"{r['median_ms']:.2f} ms"
        ax.text(end, i, f"  {figure_text}  {config_fields(r['name'])}", va="center", fontsize=7)
    ax.set_xlabel("rel_cost: block over its round's geometric mean, median over rounds (95% rerun interval)" if rel
                  else "median frame time (ms), 95% CI")
    ax.set_ylabel("technique")
    ax.set_xlim(0, max(r[high] or r[key] for r in chosen) * 1.6)
    ax.invert_yaxis()
    return finish(fig), [r["name"] for r in chosen]


def speed(run):
    """The machine's speed index round by round (rounds.csv): how far absolute milliseconds of
    this run carry the machine's moments, which rel_cost cancels."""
    rounds = run.rounds()
    if not rounds:
        return None
    m = run.meta.get("speed") or {}
    fig, ax = figure("The machine's speed over the run (speed index per round; 1 = the run's usual)", run.describe())
    ax = ax[0][0]
    # Chunks restart their clock: lay them end to end.
    offset, last_chunk, last_start, xs = 0.0, None, 0.0, []
    for r in rounds:
        if last_chunk is not None and r["chunk"] != last_chunk:
            offset += last_start
        last_chunk, last_start = r["chunk"], r["start_s"]
        xs.append(offset + r["start_s"])
    ax.plot(xs, [r["speed_index"] for r in rounds], color="#4878a8", lw=1, marker=".", ms=3)
    ax.axhspan(0.95, 1.05, color="#dddddd", alpha=0.5, lw=0)
    if isinstance(m.get("p5"), (int, float)) and isinstance(m.get("p95"), (int, float)):
        for y in (m["p5"], m["p95"]):
            ax.axhline(y, color="#a84848", lw=0.8, ls="--")
        ax.text(xs[-1], m["p95"], f" p95/p5 - 1 = {100 * m.get('spread', 0):.1f}%", va="bottom", ha="right",
                fontsize=8, color="#a84848")
    ax.set_xlabel("seconds since the first round")
    ax.set_ylabel("speed index (block / config's level, geometric mean)")
    ax.grid(True, alpha=0.3)
    return finish(fig), []


def config_fields(name):
    """A config's fields without its technique: "mesh=plane tess=32 view=45"."""
    return " ".join(name.split(":")[1:])


def triangles(run):
    # Lone configs only: a form sweep's members share a triangle count and would stack up.
    rows = [r for r in run.ok_rows() if r.get("group") is None]
    series = defaultdict(dict)  # (mesh, technique) -> triangles -> row (the plainest at each count)
    for r in rows:
        at = series[(r["mesh"], r["technique"])]
        if r["triangles"] not in at or r["name"].count(":") < at[r["triangles"]]["name"].count(":"):
            at[r["triangles"]] = r
    series = {k: list(v.values()) for k, v in series.items()}
    series = {k: sorted(v, key=lambda r: r["triangles"]) for k, v in series.items()
              if len({r["triangles"] for r in v}) > 1}
    if not series:
        return None
    meshes = sorted({m for m, _ in series})
    colour = colours({t for _, t in series})
    fig, axes = figure("Frame time against triangle count: the cost of tessellation", run.describe(),
                       1, len(meshes))
    for ax, mesh in zip(axes[0], meshes):
        for (m, technique), pts in sorted(series.items()):
            if m != mesh:
                continue
            ax.errorbar([p["triangles"] for p in pts], [p["median_ms"] for p in pts], yerr=error_bars(pts),
                        marker="o", markersize=3, capsize=2, label=technique, color=colour[technique])
            fit = run.fit_for([p["name"] for p in pts], "triangles")
            if fit:  # fits.csv's line, fixed + slope * triangles (curved on log axes)
                xs = np.geomspace(pts[0]["triangles"], pts[-1]["triangles"], 40)
                ax.plot(xs, fit["fixed_ms"] + fit["slope_ms"] * xs, ":", linewidth=1, color=colour[technique])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(mesh, fontsize=10)
        ax.set_xlabel("triangles (log)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("median frame time (ms, log)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=8)
    fig.tight_layout(rect=(0, 0.04, 0.85, 0.95))
    return fig, [p["name"] for pts in series.values() for p in pts]


def loop_rows(run):
    """Step sweeps of loop-based techniques, from their paired groups (a form sweep) so that
    every form was measured alike: (technique, mesh, view, tessellation) -> form -> rows."""
    out = defaultdict(lambda: defaultdict(list))
    for r in run.ok_rows():
        if r.get("group") is not None and r["linear_steps"] and r["form"] not in ("none", "one-pass", "multi-pass"):
            out[(r["technique"], r["mesh"], r["view"], r["tessellation"])][r["form"]].append(r)
    return {k: {f: sorted(v, key=lambda r: r["linear_steps"]) for f, v in forms.items()}
            for k, forms in out.items()
            if any(len({r["linear_steps"] for r in v}) > 1 for v in forms.values())}


def step_label(r):
    return f"{r['linear_steps']}+{r['binary_steps']}" if r["binary_steps"] else str(r["linear_steps"])


def grid(n):
    cols = min(n, 2)
    return (n + cols - 1) // cols, cols


def steps(run):
    series = loop_rows(run)
    if not series:
        return None
    keys = sorted(series)
    rows_high, cols = grid(len(keys))
    fig, axes = figure("Frame time against ray-march steps, one line per loop form", run.describe(),
                       rows_high, cols, height=max(HEIGHT, 3.2 * rows_high + 1))
    flat = [ax for row in axes for ax in row]
    for ax, key in zip(flat, keys):
        for form, pts in sorted(series[key].items()):
            fit = run.fit_for([p["name"] for p in pts], "steps")
            label = form
            if fit:
                label += f" ({fit['slope_ms']:.3g} ms/step [{fit['slope_ci_low']:.3g}, {fit['slope_ci_high']:.3g}]"
                taken = run.fit_for([p["name"] for p in pts], "steps_taken")
                label += f"; {taken['slope_ms']:.3g} per step taken)" if taken else ")"
            bars = ax.errorbar([p["linear_steps"] for p in pts], [p["median_ms"] for p in pts], yerr=error_bars(pts),
                               fmt=FORM_STYLE.get(form, "o-"), markersize=4, capsize=2, label=label)
            if fit:  # the line at each point's budget (linear + binary + shadow steps)
                budget = [p["linear_steps"] + p["binary_steps"] + (p["linear_steps"] if p.get("shadow") == "on" else 0)
                          for p in pts]
                ax.plot([p["linear_steps"] for p in pts], [fit["fixed_ms"] + fit["slope_ms"] * b for b in budget],
                        ":", linewidth=1, color=bars[0].get_color())
        pts = next(iter(series[key].values()))
        ax.set_xticks([p["linear_steps"] for p in pts], [step_label(p) for p in pts])
        ax.set_title(f"{key[0]} on {key[1]} (tess {key[3]}), {key[2]:g} degrees", fontsize=10)
        ax.set_xlabel("linear(+binary) steps")
        ax.set_ylabel("median frame time (ms)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    for ax in flat[len(keys):]:
        ax.set_visible(False)
    return finish(fig), loop_names(series)


def loop_names(series):
    return [p["name"] for forms in series.values() for pts in forms.values() for p in pts]


def ratios(run):
    rows = [r for r in run.ok_rows() if r["ratio"] is not None and r["ratio"] != 1]
    if not rows:
        return None
    rows.sort(key=lambda r: (r["technique"], r["form"], r["name"]))
    base_form = {r["group"]: r["form"] for r in run.ok_rows() if r.get("group") is not None and r["ratio"] == 1}
    height = max(HEIGHT, 0.22 * len(rows) + 1.5)
    # Name the bases the run has (unrolled for the loops, one-pass for emboss), not one for all.
    firsts = sorted({r["form"] for r in run.ok_rows() if r.get("group") is not None and r["ratio"] == 1})
    fig, ax = figure("Paired ratios: each form's frame time over its group's first form (" +
                     ", ".join(firsts or ["its first member"]) + ")", run.describe(), height=height)
    ax = ax[0][0]
    colours = {"uniform": "#c44e52", "const": "#4878a8", "dynamic": "#8172b2", "multi-pass": "#55a868"}
    y = list(range(len(rows)))
    for i, r in enumerate(rows):
        low = r["ratio"] - (r["ratio_ci_low"] if r["ratio_ci_low"] is not None else r["ratio"])
        high = (r["ratio_ci_high"] if r["ratio_ci_high"] is not None else r["ratio"]) - r["ratio"]
        ax.errorbar([r["ratio"]], [i], xerr=[[max(low, 0)], [max(high, 0)]], fmt="o", capsize=3,
                    color=colours.get(r["form"], "black"))
    ax.axvline(1.0, color="black", linewidth=0.8)
    ax.set_yticks(y, [short(r["name"], 52) + " / " + base_form.get(r.get("group"), "first") for r in rows],
                  fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("ratio of frame times (paired by round), 95% CI; 1 = as fast as the base named after '/'")
    handles = [plt.Line2D([], [], marker="o", linestyle="", color=c, label=f) for f, c in colours.items()
               if any(r["form"] == f for r in rows)]
    ax.legend(handles=handles, fontsize=8, loc="lower right")
    ax.grid(True, axis="x", alpha=0.3)
    return finish(fig), [r["name"] for r in rows]


def short(name, limit=60):
    return name if len(name) <= limit else name[:limit - 3] + "..."


def unrolling(run):
    series = loop_rows(run)
    if not series:
        return None
    fig, axes = figure("What unrolling costs: compile time and program size against steps", run.describe(), 1, 2)
    # Colour says the technique, marker and line the form: no two series look alike.
    colour = colours({key[0] for key in series})
    for key in sorted(series):
        for form, pts in sorted(series[key].items()):
            label = f"{key[0]} {form}"
            style = FORM_STYLE.get(form, "o-")
            xs = [p["linear_steps"] for p in pts]
            axes[0][0].plot(xs, [p["compile_ms"] or 0 for p in pts], style, markersize=4, label=label,
                            color=colour[key[0]])
            axes[0][1].plot(xs, [(p["program_bytes"] or 0) / 1024 for p in pts], style, markersize=4, label=label,
                            color=colour[key[0]])
    axes[0][0].set_ylabel("compile and link (ms)")
    axes[0][1].set_ylabel("program binary (KiB)")
    for ax in axes[0]:
        ax.set_xlabel("linear steps")
        ax.set_xscale("log", base=2)
        ax.grid(True, alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=7)
    fig.tight_layout(rect=(0, 0.04, 0.8, 0.95))
    return fig, loop_names(series)


def view_series(run):
    """Per technique, its series over views: the first members (or lone configs) that differ
    only in view, the one with the most views."""
    series = defaultdict(list)
    for r in run.ok_rows():
        if r["ratio"] in (None, 1):
            key = (r["technique"], r["mesh"], r["tessellation"], r["linear_steps"], r["form"])
            series[key].append(r)
    by_technique = {}
    for key, pts in series.items():
        if len({p["view"] for p in pts}) >= 2:
            if key[0] not in by_technique or len(pts) > len(by_technique[key[0]]):
                by_technique[key[0]] = sorted(pts, key=lambda p: p["view"])
    return by_technique


def views(run):
    by_technique = view_series(run)
    if not by_technique:
        return None
    fig, ax = figure("The same technique across views", run.describe())
    ax = ax[0][0]
    colour = colours(by_technique)
    # Relative to each technique's first view: techniques a hundred times apart share one axis.
    for technique, pts in sorted(by_technique.items()):
        first = pts[0]["median_ms"]
        rel = [dict(p, median_ms=p["median_ms"] / first,
                    ci_low_ms=(p["ci_low_ms"] or p["median_ms"]) / first,
                    ci_high_ms=(p["ci_high_ms"] or p["median_ms"]) / first) for p in pts]
        ax.errorbar([p["view"] for p in rel], [p["median_ms"] for p in rel], yerr=error_bars(rel),
                    marker="o", markersize=4, capsize=2, color=colour[technique],
                    label=f"{technique} ({first:.2f} ms at {pts[0]['view']:g} deg)")
    ax.set_xlabel("view angle from the surface normal (degrees)")
    ax.set_ylabel("median frame time relative to the first view")
    ax.axhline(1.0, color="black", linewidth=0.8)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout(rect=(0, 0.04, 1, 0.95))
    return fig, [p["name"] for pts in by_technique.values() for p in pts]


def view_grid(run):
    """Technique by view: each cell the technique's median at that view (its series of the views
    chart), coloured by its cost relative to the technique's first view, so a grazing view's
    price reads across the row and the techniques' costs down a column."""
    by_technique = view_series(run)
    if len(by_technique) < 2:
        return None
    techniques = sorted(by_technique, key=lambda t: by_technique[t][0]["median_ms"])
    view_list = sorted({p["view"] for pts in by_technique.values() for p in pts})
    rel = np.full((len(techniques), len(view_list)), np.nan)
    fig, ax = figure("Technique by view: median frame time (ms), shaded by cost against the technique's first view",
                     run.describe(), height=max(HEIGHT, 0.38 * len(techniques) + 2))
    ax = ax[0][0]
    for i, t in enumerate(techniques):
        first = by_technique[t][0]["median_ms"]
        for p in by_technique[t]:
            rel[i, view_list.index(p["view"])] = p["median_ms"] / first
    # A log scale centred on 1, as wide as the largest change (at least 5% each way).
    spread = max(1.05, float(np.exp(np.nanmax(np.abs(np.log(rel))))))
    image = ax.imshow(rel, cmap="RdBu_r", aspect="auto", norm=matplotlib.colors.LogNorm(1 / spread, spread))
    for i, t in enumerate(techniques):
        for p in by_technique[t]:
            j = view_list.index(p["view"])
            dark = abs(np.log(rel[i, j])) > 0.6 * np.log(spread)  # white on the deep shades
            ax.text(j, i, f"{p['median_ms']:.3g} ms\n{rel[i, j]:.2f}x", ha="center", va="center", fontsize=8,
                    color="white" if dark else "black")
    ax.set_xticks(range(len(view_list)), [f"{v:g} deg" for v in view_list])
    ax.set_yticks(range(len(techniques)), [f"{t} ({by_technique[t][0]['mesh']})" for t in techniques])
    ax.set_xlabel("view angle from the surface normal")
    bar = fig.colorbar(image, ax=ax, label="median / the technique's first view")
    ticks = [1 / spread, spread ** -0.5, 1, spread ** 0.5, spread]
    bar.set_ticks(ticks, labels=[f"{t:.2f}" for t in ticks])
    bar.minorticks_off()
    return finish(fig), [p["name"] for pts in by_technique.values() for p in pts]


def pareto(points):
    """The points no other beats on both axes (less time, more fidelity), by time."""
    front, best = [], -float("inf")
    for p in sorted(points, key=lambda p: (p[0], -p[1])):
        if p[1] > best:
            front.append(p)
            best = p[1]
    return front


def fidelity(run):
    """PSNR against median frame time per technique and step count, a panel per view, the Pareto
    frontier drawn: which technique buys the most fidelity per millisecond."""
    cells = defaultdict(list)  # (view, technique, steps label) -> rows over textures and forms
    for r in run.ok_rows():
        if r.get("psnr_db") is not None and r["psnr_db"] != float("inf") and r.get("group") is None:
            cells[(r["view"], r["technique"], step_label(r) if r["linear_steps"] else "")].append(r)
    if not cells:
        return None
    views = sorted({k[0] for k in cells})
    rows_high, cols = grid(len(views))
    fig, axes = figure("Fidelity against cost: PSNR to real geometry over frame time (mean over textures)",
                       run.describe(), rows_high, cols, height=max(HEIGHT, 3.6 * rows_high + 1))
    flat = [ax for row in axes for ax in row]
    colour = colours({k[1] for k in cells})
    for ax, view in zip(flat, views):
        points = []
        for (v, technique, steps), rows in sorted(cells.items()):
            if v != view:
                continue
            x = sum(r["median_ms"] for r in rows) / len(rows)
            y = sum(r["psnr_db"] for r in rows) / len(rows)
            points.append((x, y, technique, steps))
        for technique in sorted({p[2] for p in points}):
            pts = sorted((p for p in points if p[2] == technique), key=lambda p: p[0])
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", markersize=4, color=colour[technique],
                    label=technique, linewidth=1)
        front = pareto(points)
        ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="black", linewidth=1.2,
                linestyle="--", label="Pareto frontier")
        for p in front:
            ax.annotate(f"{p[2]} {p[3]}".strip(), (p[0], p[1]), fontsize=6, xytext=(3, -8),
                        textcoords="offset points")
        ax.set_xscale("log")
        ax.set_title(f"view {view:g} degrees", fontsize=10)
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel("PSNR against real geometry (dB)")
        ax.grid(True, which="both", alpha=0.3)
    for ax in flat[len(views):]:
        ax.set_visible(False)
    handles, labels = flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=7)
    fig.tight_layout(rect=(0, 0.04, 0.84, 0.95))
    return fig, [r["name"] for rows in cells.values() for r in rows]


VERDICT_COLOURS = {"regressed": "#c44e52", "slower": "#dd8452", "improved": "#55a868", "faster": "#8cc084",
                   "unchanged": "#4878a8",
                   "inconclusive": "#b8a030", "image-changed": "#8172b2", "failed": "#333333"}


def compare(base, current, decided, threshold):
    """Per config current/base as `texbench compare` judged it (`decided`: its JSON), in its
    order (the slowest first, top to bottom, as the page's table); returns the figure. No rule
    of its own: verdicts, ratios and intervals are the gate's."""
    table = [{"name": c["name"], "verdict": c["verdict"], "ratio": c["ratio"], "low": c["ci_low"],
              "high": c["ci_high"]}
             for c in decided["configs"] if c.get("ratio") is not None and c.get("ci_low") is not None]
    if not table:
        raise run_data.InputError(f"'{base.dir}' and '{current.dir}' have no successful config in common")
    height = max(HEIGHT, 0.22 * len(table) + 1.8)
    fig, ax = figure(f"Current over base, per config, as texbench compare judged it (threshold {threshold * 100:g}%)",
                     f"base: {base.describe()}\ncurrent: {current.describe()}", height=height)
    ax = ax[0][0]
    for i, t in enumerate(table):
        ax.errorbar([t["ratio"]], [i], xerr=[[max(t["ratio"] - t["low"], 0)], [max(t["high"] - t["ratio"], 0)]],
                    fmt="o", capsize=3, color=VERDICT_COLOURS.get(t["verdict"], "#999999"))
    ax.axvline(1.0, color="black", linewidth=0.8)
    ax.axvspan(1 - threshold / 2, 1 + threshold / 2, color="#dddddd", alpha=0.5, zorder=0)
    for edge in (1 - threshold, 1 + threshold):
        ax.axvline(edge, color="#888888", linewidth=0.8, linestyle="--")
    ax.set_yticks(range(len(table)), [short(t["name"]) for t in table], fontsize=7)
    ax.set_ylim(len(table) - 0.5, -0.5)  # the first (slowest) at the top, as in the table
    ax.set_xlabel(f"ratio current / base, {decided.get('level', 0.95) * 100:g}% interval ({decided.get('unit', '')})")
    handles = [plt.Line2D([], [], marker="o", linestyle="", color=c, label=v) for v, c in VERDICT_COLOURS.items()
               if any(t["verdict"] == v for t in table)]
    handles.append(matplotlib.patches.Patch(color="#dddddd", label=f"unchanged band: 1 +- {threshold * 50:g}%"))
    handles.append(plt.Line2D([], [], color="#888888", linestyle="--", linewidth=0.8,
                              label=f"threshold: 1 +- {threshold * 100:g}%"))
    ax.legend(handles=handles, fontsize=8, loc="lower right")
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    return fig


SINGLE_RUN = [
    ("techniques", "Cost per technique (rel_cost where the run has it, else median frame time)", technique_times),
    ("speed", "The machine's speed over the run", speed),
    ("triangles", "Frame time against triangle count", triangles),
    ("steps", "Frame time against step count, per loop form", steps),
    ("ratios", "Paired ratios per technique", ratios),
    ("unrolling", "Compile time and program size against steps", unrolling),
    ("views", "The same technique across views", views),
    ("view_grid", "Technique by view", view_grid),
    ("fidelity", "Fidelity against cost (runs with --fidelity)", fidelity),
]
