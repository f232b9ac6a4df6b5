"""The compile page's charts, one function a chart: each takes CompileData and returns a figure,
or None when the run holds nothing that chart can show (the page says so)."""
from collections import Counter, defaultdict

from .charts import DPI, WIDTH, colours, finish, plt


def ladder(data, technique):
    """The unrolled form's fragment SIMD8 programs of one technique over the linear budget at its
    most common binary budget, per target: {target: [(linear, row), ...]}."""
    rows = [r for r in data.fragment8() if r["technique"] == technique and r["form"] == "unrolled"]
    if not rows:
        return {}
    binary = Counter(r["binary_steps"] for r in rows).most_common(1)[0][0]
    out = defaultdict(dict)
    for r in rows:
        if r["binary_steps"] == binary:
            out[r["target"]].setdefault(r["linear_steps"], r)
    return {t: sorted(p.items()) for t, p in out.items() if len(p) >= 3}


def against_steps(data, stat, ylabel):
    techniques = [t for t in dict.fromkeys(r["technique"] for r in data.fragment8()) if ladder(data, t)
                  and any(p[1].get(stat) is not None for ps in ladder(data, t).values() for p in ps)]
    if not techniques:
        return None
    cols = min(2, len(techniques))
    rows_high = (len(techniques) + cols - 1) // cols
    fig, axes = plt.subplots(rows_high, cols, figsize=(WIDTH, 3.2 * rows_high + 0.8), dpi=DPI, squeeze=False)
    fig.suptitle(f"{ylabel} of the unrolled fragment program (Intel SIMD8, AMD's wave, NVIDIA's) against the linear "
                 "step budget", fontsize=11)
    palette = colours(data.target_names or ["t"])
    for i, technique in enumerate(techniques):
        ax = axes[i // cols][i % cols]
        for target, points in ladder(data, technique).items():
            points = [p for p in points if p[1].get(stat) is not None]  # cycles: Intel's alone
            if not points:
                continue
            xs = [p[0] for p in points]
            ys = [p[1][stat] for p in points]
            ax.plot(xs, ys, "o-", label=target, color=palette.get(target), markersize=3)
            spills = [p[0] for p in points if (p[1]["spills"] or 0) > 0]
            if spills:
                ax.axvline(min(spills), color=palette.get(target), linestyle=":", linewidth=1)
        binary = int(ladder(data, technique)[next(iter(ladder(data, technique)))][0][1]["binary_steps"])
        ax.set_title(technique + (f" (binary steps {binary})" if binary else ""), fontsize=10)
        ax.set_xlabel("linear steps")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for j in range(len(techniques), rows_high * cols):
        axes[j // cols][j % cols].axis("off")
    axes[0][0].legend(fontsize=8, ncol=2)
    fig.text(0.5, 0.01, "dotted line: the least budget whose program spills. Mesa's cycle estimate; not a frame time",
             ha="center", fontsize=8, color="#555555")
    return finish(fig)


def instructions(data):
    return against_steps(data, "instructions", "instructions")


def cycles(data):
    return against_steps(data, "cycles", "estimated cycles")


def estimate(data):
    """Estimated cycles per pixel (a model) per technique and target, beside the CPU's ns/fragment."""
    # Intel's SIMD8 rows: the one unit (cycles) a bar chart can put side by side.
    rows = [e for e in data.estimates if e["simd"] == "8" and e.get("est_cycles_per_pixel") is not None]
    if not rows:
        return None
    per = defaultdict(dict)  # technique -> target -> mean estimate over its configs
    cpu = defaultdict(list)
    for e in rows:
        per[e["technique"]].setdefault(e["target"], []).append(e["est_cycles_per_pixel"])
        cpu[e["technique"]].append(e["cpu_ns_per_fragment"])
    techniques = sorted(per)
    targets = [t for t in data.target_names if any(t in per[k] for k in techniques)]
    fig, (left, right) = plt.subplots(1, 2, figsize=(WIDTH, 5), dpi=DPI, gridspec_kw={"width_ratios": [3, 1]})
    fig.suptitle("Estimated cycles per pixel (a model: straight-line cycles at the steps taken, SIMD8) "
                 "and the CPU renderer's measured ns per fragment", fontsize=10)
    palette = colours(targets)
    width = 0.8 / max(1, len(targets))
    for i, target in enumerate(targets):
        ys = [sum(per[k].get(target, [0])) / max(1, len(per[k].get(target, [0]))) for k in techniques]
        left.bar([x + i * width for x in range(len(techniques))], ys, width, label=target, color=palette[target])
    left.set_xticks([x + 0.4 - width / 2 for x in range(len(techniques))])
    left.set_xticklabels(techniques)
    left.set_ylabel("estimated cycles per pixel")
    left.legend(fontsize=8, ncol=4)
    right.bar(range(len(techniques)), [sum(cpu[k]) / len(cpu[k]) for k in techniques], color="#777777")
    right.set_xticks(range(len(techniques)))
    right.set_xticklabels(techniques, rotation=45)
    right.set_ylabel(f"ns per fragment ({rows[0]['cpu_renderer']})")
    return finish(fig)


CHARTS = [
    ("compile_instructions", "Instructions against the step budget, per target", instructions),
    ("compile_cycles", "Estimated cycles against the step budget, per Intel target", cycles),
    ("compile_estimate", "Estimated cycles per pixel on Intel's targets, beside the CPU renderer's cost", estimate),
]
