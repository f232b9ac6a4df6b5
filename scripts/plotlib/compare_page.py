"""The page of two runs: on its first screen the gate's answer (verdict counts, pass or fail, the
configs that regressed), then what was compared with what, the chart and every config in the
chart's order, each verdict coloured and explained in texbench compare's own words.

Pure over the two Runs, compare's JSON and the chart drawn: `document(...)` returns the HTML.
"""
from . import page, run_page
from .page import esc

VERDICTS = ["regressed", "slower", "image-changed", "failed", "improved", "faster", "inconclusive", "unchanged",
            "missing", "new", "skipped"]

MEANING = {
    "regressed": "the whole interval lies above 1 + threshold, and \"slower\" survives Holm's correction",
    "slower": "a real slowdown of uncertain size: the interval lies above 1 (and \"slower\" survives Holm's "
              "correction) but reaches below 1 + threshold; fails the gate only with --fail-on slower",
    "improved": "the whole interval lies below 1 - threshold, and \"faster\" survives Holm's correction",
    "faster": "a real speed-up of uncertain size: the interval lies below 1 (and \"faster\" survives Holm's "
              "correction) but reaches above 1 - threshold",
    "unchanged": "the whole interval lies within 1 +- threshold/2 (the shaded band)",
    "inconclusive": "not enough evidence: the interval holds 1 and reaches past the band, or it clears 1 but the "
                    "change does not survive Holm's correction over the configs compared; each row says which",
    "image-changed": "the current frame differs from the base's (PSNR below the tolerance): no speed-up counts",
    "failed": "timed in the base, failed or skipped now; or failed in both runs",
    "missing": "in the base only", "new": "in the current run only (or untimed in the base, timed now)",
    "skipped": "skipped now and untimed in the base too (the stack lacks what it needs): not a failure",
}


def counts_badges(decided):
    counts = decided.get("counts", {})
    return '<div class="badges">' + "".join(
        f'<span class="verdict-{esc(v)}">{esc(v)} {counts[v]}</span>' for v in VERDICTS if counts.get(v)) + "</div>"


def answer(decided, threshold):
    failed = decided.get("failed")
    also = [v for v in decided.get("fail_on", []) if v != "regressed"]
    strict = f" (or was {' or '.join(also)}: --fail-on)" if also else ""
    box = (f'<div class="alert"><b>The gate fails</b> (texbench compare exits 1): something regressed{esc(strict)}, '
           'drew something else or no longer runs.</div>' if failed else
           '<div class="ok"><b>The gate passes</b> (texbench compare exits 0): nothing regressed, changed its '
           'image or stopped running.</div>')
    notes = "".join(f'<p class="note">{esc(decided[k])}</p>' for k in ("drift_note", "busy_note") if decided.get(k))
    notes += "".join(f'<p class="note">compared despite a mismatch: {esc(m)}</p>'
                     for m in decided.get("mismatches", []))
    return (box + counts_badges(decided) +
            f"<p>texbench compare: {esc(decided.get('summary', ''))} (threshold {threshold:g}%; the verdicts, "
            "ratios, intervals and reasons on this page are its own)</p>" + notes)


def worst_first(decided):
    """The configs that fail the gate, as compare ordered them (the slowest first), then the
    slowdowns of uncertain size that do not fail it (`slower` without --fail-on slower)."""
    failing = {"regressed", "image-changed", "failed", *decided.get("fail_on", [])}
    bad = [c for c in decided["configs"] if c["verdict"] in failing]
    slower = [c for c in decided["configs"] if c["verdict"] == "slower" and "slower" not in failing]

    def table(rows, heading, anchor):
        body = "".join(
            f'<tr class="{esc(c["verdict"])}"><td class="name"><a href="#{esc(row_id(c))}">{esc(c["name"])}</a></td>'
            f'<td>{esc(c["verdict"])}</td><td class="num">{interval(c)}</td>'
            f'<td>{esc(c.get("why") or c.get("note") or "")}</td></tr>' for c in rows)
        return (f'<h2 id="{anchor}">{heading}</h2><table><thead><tr><th>config</th><th>verdict</th>'
                '<th>ratio [95% CI]</th><th>why</th></tr></thead><tbody>' + body + "</tbody></table>")
    return ((table(bad, "What fails the gate", "worst") if bad else "") +
            (table(slower, "Slower, by an amount the interval cannot put past the threshold (passes the gate; "
                   "--fail-on slower fails it)", "slower") if slower else ""))


def interval(c):
    return page.interval(c.get("ratio"), c.get("ci_low"), c.get("ci_high"), ".4f")


def row_id(c):
    return page.anchor("cmp-", c["name"])


def sides(base, current):
    """What was compared with what: the two runs side by side."""
    def facts(run):
        m = run.meta
        clock_html = run_page.clock(m)
        size = f"{m.get('width')}x{m.get('height')}" if "width" in m else m.get("size", "?")
        return {"directory": esc(run.dir), "renderer": f"{esc(m.get('renderer', '?'))} ({esc(m.get('backend', '?'))})",
                "clock": clock_html, "size": esc(size), "suite": esc(m.get("suite", "?")),
                "date": esc(m.get("date", "?")),
                "texbench": f"{esc(m.get('texbench_version', '?'))} at {esc(m.get('git_commit', '?'))}",
                "load": run_page.load_text(m, run.rows, link=False), "time": esc(run_page.time_text(m))}
    b, c = facts(base), facts(current)
    rows = "".join(f"<tr><th>{esc(k)}</th><td>{b[k]}</td><td>{c[k]}</td></tr>" for k in b)
    return "<table><thead><tr><th></th><th>base</th><th>current</th></tr></thead><tbody>" + rows + "</tbody></table>"


def configs_table(decided):
    """Every config compare judged, in its order (the chart's, top to bottom)."""
    head = ['<th data-type="text">config</th>', '<th data-type="text">verdict</th>',
            '<th data-type="num">ratio [95% CI]</th>', '<th data-type="num">base ms</th>',
            '<th data-type="num">current ms</th>', '<th data-type="num">pairs</th>', '<th data-type="text">why</th>']
    body = []
    for c in decided["configs"]:
        technique = c["name"].split(":")[0]
        attrs = (f'id="{esc(row_id(c))}" class="{esc(c["verdict"])}" data-search="{esc(c["name"].lower())}" '
                 f'data-f-verdict="{esc(c["verdict"])}" data-f-technique="{esc(technique)}"')
        cells = [f'<td class="name">{esc(c["name"])}</td>', f'<td>{esc(c["verdict"])}</td>',
                 f'<td class="num" data-sort="{page.fmt(c.get("ratio"))}">{interval(c)}</td>',
                 f'<td class="num">{page.fmt(c.get("base_ms")) if c.get("base_ms") else ""}</td>',
                 f'<td class="num">{page.fmt(c.get("current_ms")) if c.get("current_ms") else ""}</td>',
                 f'<td class="num">{page.fmt(c.get("pairs"))}</td>',
                 f'<td>{esc(c.get("why") or c.get("note") or "")}</td>']
        body.append(f"<tr {attrs}>" + "".join(cells) + "</tr>")
    return (page.controls("results", len(body), 0, [("verdict", "verdict"), ("technique", "technique")]) +
            '<div class="table-wrap"><table class="sortable" id="results"><thead><tr>' + "".join(head) +
            "</tr></thead><tbody>" + "".join(body) + "</tbody></table></div>")


def how_to_read(decided, threshold):
    meanings = "".join(f'<dt><span class="verdict-{esc(v)}">{esc(v)}</span></dt><dd>{esc(MEANING[v])}</dd>'
                       for v in VERDICTS)
    unit = decided.get("unit", "")
    return ('<dl class="read">'
            "<dt>ratio</dt><dd>current over base: above 1 the current run is slower. With the two directories of "
            "one <code>texbench ab</code> (unit pairs) it is estimated pair by pair from launches that took turns; "
            "for runs made apart, by a bootstrap of each run's medians, with the between-run spread or the drift "
            f"allowance added (the note above says which). This comparison's unit: {esc(unit or 'none')}.</dd>"
            f"<dt>95% CI</dt><dd>the interval the ratio lies in with 95% confidence; the chart's whiskers.</dd>"
            f"<dt>band</dt><dd>the shaded band is 1 +- {threshold / 2:g}%, half the threshold; the dashed lines are "
            f"1 +- {threshold:g}%, the threshold (<code>--threshold</code>).</dd>" + meanings + "</dl>")


def document(base, current, decided, threshold, chart_files):
    intro = answer(decided, threshold) + worst_first(decided)
    return page.document("texbench: current against base", [
        ("How to read this", how_to_read(decided, threshold), "read"),
        ("What was compared", sides(base, current), "sides"),
        ("Current / base per config", page.plots([("compare", "Current / base per config", chart_files, "", "")]),
         "chart"),
        ("Every config, in the chart's order", configs_table(decided), "configs"),
    ], intro)
