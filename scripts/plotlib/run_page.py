"""The page of one run: on its first screen what was measured on what and what came out, then
how to read it, the plots (each linking to its rows) and the results table.

Pure over a Run and the plots already drawn: `document(run, entries)` returns the HTML.
"""
import statistics
from collections import defaultdict

from . import charts, page
from .page import esc

FEW_FRAMES = 20     # below this many frames an interval rests on few samples
WIDE_CI = 0.05      # a median's or ratio's 95% interval wider than +-5% is too noisy to lean on
BUSY_CPU = 0.25     # other processes took a quarter of a core or more (texbench's own threshold)

# The table's first columns: what a reader needs first. The rest go behind the toggle.
FIRST = ["name", "technique", "median_ms", "ratio", "frames", "status"]


def half_width(value, low, high):
    if value in (None, 0) or low is None or high is None:
        return None
    return (high - low) / 2 / value


def flags(row):
    """What a reader should know before trusting a row's numbers (names used by the filter)."""
    out = []
    if row["status"] != "ok":
        out.append(row["status"])
        return out
    if row["frames"] is not None and row["frames"] < FEW_FRAMES:
        out.append("few-frames")
    wide = [w for w in (half_width(row["median_ms"], row["ci_low_ms"], row["ci_high_ms"]),
                        half_width(row["ratio"], row["ratio_ci_low"], row["ratio_ci_high"])
                        if row["ratio"] not in (None, 1) else None) if w is not None]
    if any(w > WIDE_CI for w in wide):
        out.append("wide-interval")
    busy = busy_figure(row)
    if busy is not None and busy >= BUSY_CPU:
        out.append("busy")
    return out


def busy_figure(row):
    """What busy is judged by, as texbench judges it (measuredBusy): the load on the CPUs the run
    used (other_cpu_own) where recorded, else the machine's (other_cpu); None when neither is."""
    own = _number(row.get("other_cpu_own"))
    return own if own is not None else _number(row.get("other_cpu"))


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


FLAG_TEXT = {
    "few-frames": f"fewer than {FEW_FRAMES} frames: its interval rests on few samples",
    "wide-interval": f"its 95% interval is wider than +-{WIDE_CI * 100:g}%: too noisy to lean on",
    "busy": f"other processes took {BUSY_CPU:g} cores or more of its CPUs while it was measured (other_cpu_own)",
}


def warn_mark(flag):
    """The warning sign beside a number, its reason on hover."""
    return f' <span class="warn" title="{esc(FLAG_TEXT[flag])}">&#9888;</span>'


def queries_trusted(meta):
    """Whether the run judged its GPU timer queries trustworthy; None where it had none."""
    trusted = meta.get("timer_trusted")
    if trusted is None and meta.get("gpu_queries"):  # runs written before meta said it in a word
        trusted = meta.get("timing_source") == "gpu-query"
    return trusted


def clock(meta):
    """One line of HTML: the timing source and whether the run trusted the GPU queries."""
    source = meta.get("timing_source", "?")
    reason = meta.get("timer_trust", "")
    trusted = queries_trusted(meta)
    if source == "gpu-query":
        text = "GPU timer queries (GL_TIME_ELAPSED), judged trustworthy"
    else:
        text = "CPU wall time to glFinish"
        if trusted is False:
            text += '; the GPU timer queries were judged <span class="warn" title="{}">untrusted &#9888;</span>'.format(
                esc(reason))
    return text + (f' <span class="ci">({esc(reason)})</span>' if reason else "")


def load_text(meta, rows, link=True):
    """The load average, and how many configs were measured busy (a link that filters the
    table to them where the page's table has flags)."""
    avg = meta.get("load_avg")
    text = "load average " + ", ".join(f"{x:.2f}" for x in avg) if isinstance(avg, list) else "load not recorded"
    busy = [r for r in rows if "busy" in flags(r)]
    if busy:
        worst = max(busy_figure(r) for r in busy)
        what = f"busy while {len(busy)} config{'s' if len(busy) != 1 else ''} {'were' if len(busy) != 1 else 'was'} measured"
        text += ("; " + (f'<a class="warn" href="#filter=flag:busy">{what}</a>' if link else
                         f'<span class="warn">{what}</span>') + f" (other processes up to {worst:.2f} cores)")
    elif any(busy_figure(r) is not None for r in rows):
        text += "; quiet while measuring (other processes under a quarter of a core of its CPUs throughout)"
    return text


def time_text(meta):
    t = meta.get("totals") or {}
    wall = meta.get("wall_s")
    parts = [f"{wall:.0f} s wall" if isinstance(wall, (int, float)) else "wall time not recorded"]
    for key, label in (("setup_s", "setup"), ("warmup_s", "warm-up"), ("measure_s", "measuring"),
                       ("final_s", "final frames"), ("statistics_s", "work counts"), ("launch_s", "launches")):
        if isinstance(t.get(key), (int, float)):
            parts.append(f"{label} {t[key]:.1f} s")
    if isinstance(t.get("frames"), int):
        parts.append(f"{t['frames']} frames")
    if isinstance(t.get("overhead_ms_per_frame"), (int, float)):
        parts.append(f"harness overhead {t['overhead_ms_per_frame'] * 1000:.1f} us a frame")
    return ", ".join(parts)


def measured_on(run):
    m = run.meta
    clock_html = clock(m)
    size = f"{m.get('width')}x{m.get('height')}" if "width" in m else m.get("size", "?")
    suite = esc(m.get("suite", "?"))
    if m.get("filter"):
        suite += f" (filter {esc(m['filter'])})"
    if m.get("shard"):
        suite += f" (shard {esc(m['shard'])})"
    done = m.get("configs_done", m.get("configs"))
    status = m.get("status", "?")
    status_html = esc(status) if status == "complete" else f'<span class="warn">{esc(status)}</span>'
    settings = m.get("settings") or {}
    placement = []
    if settings.get("lp_threads", -1) not in (-1, None):
        placement.append(f"LP_NUM_THREADS {settings['lp_threads']}")
    if settings.get("cpus"):
        placement.append("CPUs " + ",".join(str(c) for c in settings["cpus"]))
    command = m.get("command_line")
    items = [
        ("Renderer", f"{esc(m.get('renderer', '?'))} &middot; {esc(m.get('version', ''))} &middot; "
                     f"{esc(m.get('backend', '?'))} ({esc(m.get('device', ''))})", False),
        ("Size", esc(size), False),
        ("Date", esc(m.get("date", "?")), False),
        ("Clock", clock_html, True),
        ("Suite", f"{suite}: {esc(done)} of {esc(m.get('configs', '?'))} configs, {status_html}", False),
        ("texbench", f"{esc(m.get('texbench_version', '?'))} at {esc(m.get('git_commit', '?'))} "
                     f"({esc(m.get('build_type', '?'))})", False),
        ("Machine", f"{esc(m.get('cpu_model', '?'))}, {esc(m.get('cores', '?'))} cores, {esc(m.get('os', ''))}"
                    + (f"; {esc(', '.join(placement))}" if placement else ""), False),
        ("Load", load_text(m, run.rows), True),
        ("Time", esc(time_text(m)), True),
    ]
    if isinstance(command, list):
        items.append(("Command", "<code>" + esc(" ".join(command)) + "</code>", True))
    return page.facts(items)


def row_id(row):
    return f"cfg-{row['index']}" if row.get("index") is not None else page.anchor("cfg-", row["name"])


def link(row, text=None):
    return f'<a href="#{esc(row_id(row))}">{esc(text or row["name"])}</a>'


def interval(value, low, high, digits=3):
    """A time or ratio to `digits` significant digits (whole milliseconds from 1000 up)."""
    return page.interval(value, low, high, f".{digits}g" if value is None or value < 1000 else ".0f")


def technique_costs(run):
    """Each technique's plainest config (the techniques chart's), cheapest first, against the
    cheapest."""
    chosen = sorted(charts.default_config(run.ok_rows()).values(), key=lambda r: r["median_ms"])
    if not chosen:
        return "<p class=note>no config was timed</p>"
    # Against per-pixel Phong, the thesis's baseline, where the run has it (null, the empty
    # frame, is cheaper but no technique); else against the cheapest.
    reference = next((r for r in chosen if r["technique"] == "phong"), chosen[0])
    # Against the reference by relative cost where the run has it (the same rounds: the
    # machine's moments divide out), else by the medians, measured apart.
    rel = run.has_rel_cost()
    key = "rel_cost" if rel else "median_ms"
    cheapest = reference[key]
    spread = (run.meta.get("speed") or {}).get("spread")
    label = "median ms [95% CI]" + (f" (the machine's speed moved {100 * spread:.1f}% over the run)"
                                    if isinstance(spread, (int, float)) else "")
    out = [f'<table><thead><tr><th>technique</th><th>{esc(label)}</th>'
           f'<th>x {esc(reference["technique"])}{" (rel_cost)" if rel else ""}</th><th>its config</th></tr></thead><tbody>']
    for r in chosen:
        warn = "".join(warn_mark(f) for f in flags(r) if f in FLAG_TEXT)
        out.append(f'<tr><td>{esc(r["technique"])}</td>'
                   f'<td class="num">{interval(r["median_ms"], r["ci_low_ms"], r["ci_high_ms"])}{warn}</td>'
                   f'<td class="num">{r[key] / cheapest:.2f}</td><td>{link(r, charts.short(r["name"], 48))}</td>'
                   f'</tr>')
    out.append("</tbody></table>")
    return "".join(out)


def form_ratios(run):
    """The paired groups' ratios per technique and form: how many, their median and range, and
    how many intervals lie wholly above or below 1."""
    base_form = {}
    for r in run.ok_rows():
        if r.get("group") is not None and r["ratio"] == 1:
            base_form[r["group"]] = r["form"]
    kinds = defaultdict(list)
    for r in run.ok_rows():
        if r["ratio"] is not None and r["ratio"] != 1:
            kinds[(r["technique"], r["form"], base_form.get(r.get("group"), "first"))].append(r)
    if not kinds:
        return "<p class=note>this run has no paired groups (loop forms measured side by side)</p>"
    out = ['<table><thead><tr><th>technique</th><th>form / its base</th><th>configs</th><th>median ratio</th>'
           '<th>range</th><th>slower / faster</th></tr></thead><tbody>']
    for (technique, form, base), rows in sorted(kinds.items()):
        ratios = [r["ratio"] for r in rows]
        slower = sum(1 for r in rows if r["ratio_ci_low"] is not None and r["ratio_ci_low"] > 1)
        faster = sum(1 for r in rows if r["ratio_ci_high"] is not None and r["ratio_ci_high"] < 1)
        filt = esc(f"technique:{technique} form:{form}")
        out.append(f'<tr><td>{esc(technique)}</td><td>{esc(form)} / {esc(base)}</td>'
                   f'<td class="num"><a href="#filter={filt}">{len(rows)}</a></td>'
                   f'<td class="num">{statistics.median(ratios):.3f}</td>'
                   f'<td class="num">{min(ratios):.3f} to {max(ratios):.3f}</td>'
                   f'<td class="num">{slower} / {faster}</td></tr>')
    out.append("</tbody></table>")
    return "".join(out)


def attention(run):
    """Anything failed or too thin to lean on, each kind a link that filters the table to it."""
    counts = defaultdict(int)
    for r in run.rows:
        for f in flags(r):
            counts[f] += 1
    if not counts:
        return ('<p class="ok">Every config ran, with at least 20 frames and 95% intervals within '
                f'+-{WIDE_CI * 100:g}%.</p>')
    labels = {"failed": "failed (the error column says why)", "skipped": "skipped (not supported here)",
              **FLAG_TEXT}
    items = [f'<a href="#filter=flag:{esc(f)}">{n} {esc(f)}</a>: {esc(labels.get(f, f))}'
             for f, n in sorted(counts.items())]
    return '<div class="alert">' + "<br>".join(items) + "</div>"


def how_to_read(run):
    trusted = queries_trusted(run.meta)
    source = run.meta.get("timing_source", "cpu-wall")
    gpu = ("<dt>gpu_median_ms</dt><dd>the median of GL_TIME_ELAPSED, recorded where the driver has queries; "
           + ("this run judged them <b>untrusted</b> (see Clock above): do not read these figures as frame "
              "times.</dd>" if trusted is False else "the reported clock when timing_source is gpu-query.</dd>"))
    return (
        '<dl class="read">'
        f"<dt>median_ms</dt><dd>the median frame time in milliseconds on the run's clock ({esc(source)}): "
        "CPU wall time from the frame's first GL call to glFinish returning, or GPU timer queries when "
        "they were trusted. Its bracket is the 95% bootstrap interval of the median (2000 resamples; with "
        "repetitions, launches resampled first).</dd>"
        "<dt>ratio</dt><dd>a paired group's member over the group's first form (unrolled for the loops, "
        "one-pass for emboss), paired round by round: in each interleaved round the median of this form's "
        "frames over the first form's, then the median of those; bracket: its 95% interval over rounds. "
        "Under 1: cheaper than the first form.</dd>"
        "<dt>cv</dt><dd>a fraction, not a percentage: the standard deviation of the frame times over their "
        "mean (0.05 is 5%).</dd>"
        "<dt>frames</dt><dd>timed frames, warm-up excluded. "
        f'<span class="warn">&#9888;</span> marks fewer than {FEW_FRAMES} frames, an interval wider than '
        f"+-{WIDE_CI * 100:g}%, or a busy machine (other_cpu, cores other processes took).</dd>"
        + gpu +
        "<dt>status</dt><dd>ok, failed (error says why) or skipped (the renderer lacks what it needs).</dd>"
        "<dt>more</dt><dd>every column is described in docs/outputs.md; the table's filter takes text or "
        "key:value terms (technique:, form:, status:, flag:, chart:).</dd></dl>")


def constant_columns(columns, rows):
    """(constant {column: value}, empty [column]) over the rows: stated once above the table."""
    constant, empty = {}, []
    for c in columns:
        if c in FIRST:
            continue
        values = {page.fmt(r.get(c)) for r in rows}
        if values == {""}:
            empty.append(c)
        elif len(values) == 1 and len(rows) > 1:
            constant[c] = values.pop()
    return constant, empty


def results_table(run, chart_rows):
    """The results: the first columns, the rest behind the toggle (constant and empty columns
    stated above instead), sticky header, filter, grouping; each row linkable."""
    rows = run.rows
    constant, empty = constant_columns(run.columns, rows)
    trusted = queries_trusted(run.meta)
    rest = [c for c in run.columns if c not in FIRST and c not in constant and c not in empty
            and c not in ("ci_low_ms", "ci_high_ms", "ratio_ci_low", "ratio_ci_high")]
    numeric = {c: page.numeric_column(r.get(c) for r in rows) for c in rest}
    head = ['<th data-type="text">config</th>', '<th data-type="text">technique</th>',
            '<th data-type="num" title="median frame time, ms, with its 95% interval">median ms [95% CI]</th>',
            '<th data-type="num" title="over the paired group\'s first form, with its 95% interval">'
            'ratio [95% CI]</th>', '<th data-type="num">frames</th>', '<th data-type="text">status</th>']
    for c in rest:
        title = ""
        label = esc(c)
        if c == "gpu_median_ms" and trusted is False:
            title = ' title="GPU timer queries this run judged untrusted: not frame times"'
            label += ' <span class="warn">&#9888;</span>'
        head.append(f'<th class="extra" data-type="{"num" if numeric[c] else "text"}"{title}>{label}</th>')
    body = []
    for r in rows:
        fl = flags(r)
        charts_in = " ".join(sorted(chart for chart, names in chart_rows.items() if r["name"] in names))
        search = " ".join(str(r.get(k) or "") for k in ("name", "technique", "form", "mesh", "status")).lower()
        attrs = {"id": row_id(r), "data-search": search, "data-f-technique": r["technique"],
                 "data-f-form": r["form"], "data-f-mesh": r["mesh"], "data-f-status": r["status"],
                 "data-f-flag": " ".join(fl), "data-f-chart": charts_in,
                 "data-f-group": "" if r.get("group") is None else str(r["group"])}
        cls = r["status"] if r["status"] != "ok" else ""
        attr_text = " ".join(f'{k}="{esc(v)}"' for k, v in attrs.items())
        cells = [f'<td class="name">{esc(r["name"])}</td>', f'<td>{esc(r["technique"])}</td>']
        warn = "".join(warn_mark(f) for f in fl if f in ("wide-interval", "busy"))
        med = r["median_ms"]
        cells.append(f'<td class="num" data-sort="{page.fmt(med)}">'
                     f'{interval(med, r["ci_low_ms"], r["ci_high_ms"], 4)}{warn}</td>')
        ratio = r["ratio"]
        cells.append(f'<td class="num" data-sort="{page.fmt(ratio)}">'
                     f'{interval(ratio, r["ratio_ci_low"], r["ratio_ci_high"], 4) if ratio not in (None, 1) else esc(page.fmt(ratio))}</td>')
        few = warn_mark("few-frames") if "few-frames" in fl else ""
        cells.append(f'<td class="num" data-sort="{page.fmt(r["frames"])}">{esc(page.fmt(r["frames"]))}{few}</td>')
        status = esc(r["status"]) + (f' <span class="ci">{esc(r.get("error") or "")}</span>' if r.get("error") else "")
        cells.append(f"<td>{status}</td>")
        for c in rest:
            text = page.fmt(r.get(c))
            muted = " muted" if c == "gpu_median_ms" and trusted is False else ""
            cells.append(f'<td class="extra{" num" if numeric[c] else ""}{muted}">{esc(text)}</td>')
        body.append(f'<tr {attr_text}' + (f' class="{esc(cls)}"' if cls else "") + ">" + "".join(cells) + "</tr>")
    same = ", ".join(f"{esc(c)} {esc(v)}" for c, v in constant.items())
    notes = []
    if same:
        notes.append(f"<p>The same in every row: {same}.</p>")
    if empty:
        notes.append(f"<p class=note>Empty in every row: {esc(', '.join(empty))}.</p>")
    groups = [("technique", "technique"), ("group", "paired group"), ("mesh", "mesh")]
    return ("".join(notes) + page.controls("results", len(rows), len(rest), groups) +
            '<div class="table-wrap"><table class="sortable" id="results"><thead><tr>' + "".join(head) +
            "</tr></thead><tbody>" + "".join(body) + "</tbody></table></div>")


def plot_links(stem, names, run):
    if not names:
        return ""
    by_name = {r["name"]: r for r in run.rows}
    text = f'Drawn from <a href="#filter=chart:{esc(stem)}">{len(names)} configs (show them in the table)</a>'
    if len(names) <= 16:
        text += ": " + ", ".join(link(by_name[n], charts.short(n, 44)) for n in sorted(names) if n in by_name)
    return text


def frontier_note(run, link):
    """Where the run's frontier is (RUN/frontier, which run --fidelity writes), or how to get one."""
    if link:
        return (f'<p class="frontier-link">Which technique is cheapest for its quality on this renderer: '
                f'<a href="{esc(link)}">the quality and cost frontier</a> (texbench frontier; '
                f'<code>texbench frontier {esc(run.dir)} COMPILE_DIR</code> adds each GPU compiler\'s).</p>')
    if run.meta.get("fidelity"):
        return (f'<p class="note">No frontier page: <code>texbench frontier {esc(run.dir)} --plots</code> draws '
                f'which technique is cheapest for its quality.</p>')
    return ""


def document(run, drawn, frontier_link=None):
    """drawn: (stem, title, files or None, note, names drawn) per chart; frontier_link: the
    frontier page's address from this page, where there is one."""
    m = run.meta
    chart_rows = {stem: set(names or ()) for stem, _, files, _, names in drawn if files}
    entries = [(stem, title, files, note, plot_links(stem, sorted(names or ()), run))
               for stem, title, files, note, names in drawn]
    intro = (measured_on(run) + frontier_note(run, frontier_link) +
             '<div class="cols"><div><h2 id="costs">What each technique costs</h2>' + technique_costs(run) +
             '</div><div><h2 id="forms">Loop forms against their base</h2>' + form_ratios(run) +
             '<h2 id="attention">What to check</h2>' + attention(run) + "</div></div>")
    return page.document(f"texbench run: {m.get('suite', '')} on {m.get('renderer', '')}", [
        ("How to read this", how_to_read(run), "read"),
        ("Plots", page.plots(entries), "plots"),
        ("Results", results_table(run, chart_rows), "results-section"),
        ("Everything meta.json holds", "<details><summary>show</summary>" + page.record(
            [(k, v) for k, v in m.items()]) + "</details>", "meta"),
    ], intro)

