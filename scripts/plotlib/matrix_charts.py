"""The matrix page's charts: each renderer's ranking of the techniques, their costs relative to
the reference config, and the loop forms' ratios, all with the renderers side by side."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .charts import DPI, WIDTH, finish, short  # noqa: E402

MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]


def renderer_colours(labels):
    palette = plt.get_cmap("tab10").colors
    return {label: palette[i % len(palette)] for i, label in enumerate(labels)}


def interval_points(rows, k, key, step, n):
    """Renderer k's estimates `key` of the rows that have one: y (the row's slot, offset by k so
    that the renderers stand side by side), value, and the interval's distances below and above."""
    ys, vs, lo, hi = [], [], [], []
    for i, c in enumerate(rows):
        e = c["renderers"][k].get(key)
        if not e:
            continue
        ys.append(i + (k - (n - 1) / 2) * step)
        vs.append(e["value"])
        lo.append(max(e["value"] - e["ci_low"], 0))
        hi.append(max(e["ci_high"] - e["value"], 0))
    return ys, vs, lo, hi


def ranks(m):
    """A bump chart: x is the renderer, y a config's rank (1 = cheapest) there; lines that cross
    are techniques whose order the renderers disagree on."""
    rows = [c for c in m.ranked() if sum(1 for cell in c["renderers"] if cell["rank"] > 0) >= 2]
    if len(rows) < 2:
        return None
    fig, ax = plt.subplots(figsize=(WIDTH, max(5, 0.32 * len(rows) + 2)), dpi=DPI)
    fig.suptitle("Rank of each technique's cost per renderer (1 = cheapest)", fontsize=13)
    cmap = plt.get_cmap("tab20").colors
    xs = list(range(len(m.labels)))
    for i, c in enumerate(rows):
        pts = [(x, cell["rank"]) for x, cell in zip(xs, c["renderers"]) if cell["rank"] > 0]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=cmap[i % len(cmap)], linewidth=1.5)
        first, last = pts[0], pts[-1]
        ax.annotate(short(c["name"], 34), (first[0], first[1]), xytext=(-6, 0), textcoords="offset points",
                    ha="right", va="center", fontsize=7)
        ax.annotate(short(c["name"], 34), (last[0], last[1]), xytext=(6, 0), textcoords="offset points",
                    ha="left", va="center", fontsize=7)
    ax.set_xticks(xs)
    ax.set_xticklabels(m.labels)
    ax.set_xlim(-1.2, len(xs) - 1 + 1.2)
    ax.invert_yaxis()
    ax.set_ylabel("rank")
    ax.set_yticks(range(1, len(rows) + 1))
    ax.grid(axis="y", alpha=0.3)
    agreement = "; ".join(
        f"{g['a']} ~ {g['b']}: tau {g['kendall_tau']['value']:.2f} "
        f"[{g['kendall_tau']['ci_low']:.2f}, {g['kendall_tau']['ci_high']:.2f}]"
        for g in m.agreement if g.get("kendall_tau") and g["kendall_tau"].get("value") is not None)
    fig.text(0.5, 0.01, "Kendall's tau-b with 95% bootstrap interval: " + agreement, ha="center", fontsize=8,
             color="#555555")
    return finish(fig)


def relative(m):
    """Horizontal bars, log scale: each representative config's cost over the reference config
    of its own run, one bar per renderer, with 95% intervals."""
    # `null` draws nothing (softpipe times it at a few microseconds of GPU time): on a log axis
    # it would stretch the scale over five decades and crowd every technique into one.
    rows = [c for c in m.ranked()
            if c["technique"] != "null" and any(cell.get("relative") for cell in c["renderers"])]
    if not rows:
        return None
    colours = renderer_colours(m.labels)
    n = len(m.labels)
    fig, ax = plt.subplots(figsize=(WIDTH, max(5, 0.22 * n * len(rows) + 2)), dpi=DPI)
    fig.suptitle(f"Cost relative to {m.reference} (same run), log scale", fontsize=13)
    height = 0.8 / n
    for k, label in enumerate(m.labels):
        ys, vs, lo, hi = interval_points(rows, k, "relative", height, n)
        ax.barh(ys, vs, height=height, color=colours[label], label=label, xerr=[lo, hi], capsize=2,
                error_kw={"elinewidth": 0.8})
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([short(c["name"], 40) for c in rows], fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.axvline(1, color="#333333", linewidth=0.8)
    ax.set_xlabel(f"median / median of {m.reference}")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(axis="x", alpha=0.3, which="both")
    fig.text(0.5, 0.01, "null (the empty frame) left out; each bar is over its own run's reference",
             ha="center", fontsize=8, color="#555555")
    return finish(fig)


def ratios(m):
    """Each loop form's ratio to its group's first form, per renderer, with its 95% interval:
    a point right of 1 means the form is slower there."""
    rows = m.with_ratios()
    if not rows:
        return None
    colours = renderer_colours(m.labels)
    n = len(m.labels)
    fig, ax = plt.subplots(figsize=(WIDTH, max(4, 0.3 * n * len(rows) + 2)), dpi=DPI)
    fig.suptitle("Loop forms against their group's first form (unrolled; one-pass for emboss)", fontsize=13)
    step = 0.7 / n
    for k, label in enumerate(m.labels):
        ys, vs, lo, hi = interval_points(rows, k, "ratio", step, n)
        ax.errorbar(vs, ys, xerr=[lo, hi], fmt=MARKERS[k % len(MARKERS)], color=colours[label], label=label,
                    capsize=3, markersize=5)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([f"{short(c['name'], 44)}  / {c['group_first'].split(':form=')[-1].split(':')[0]}"
                        for c in rows], fontsize=8)
    ax.invert_yaxis()
    ax.axvline(1, color="#333333", linewidth=0.8)
    ax.set_xlabel("ratio (95% interval)")
    ax.legend(fontsize=8)
    ax.grid(axis="x", alpha=0.3)
    return finish(fig)


CHARTS = [
    ("ranks", "Rank of each technique per renderer", ranks),
    ("relative", "Costs relative to the reference config", relative),
    ("form_ratios", "Loop-form ratios per renderer", ratios),
]
