"""index.html's shell and parts: styles, the tables' script, facts, tables, plots. One file with
its styles and script inline, so it opens from disk with no server and no network.

The pages themselves are composed in run_page.py (one run), compare_page.py (two runs) and
scripts/plot (a matrix); this module knows nothing of runs.
"""
import html
import json

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.2em 2em; color: #222; max-width: 1800px; }
h1 { font-size: 1.45em; margin: 0 0 0.4em; }
h2 { font-size: 1.15em; margin: 1.4em 0 0.4em; border-bottom: 1px solid #ddd; }
h3 { font-size: 1em; margin: 1em 0 0.3em; }
p { margin: 0.3em 0; }
a { color: #245a8d; }
table { border-collapse: collapse; font-size: 12px; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; vertical-align: top; }
th { background: #eee; }
table.sortable th { cursor: pointer; user-select: none; white-space: nowrap; }
table.sortable th:focus { outline: 2px solid #245a8d; outline-offset: -2px; }
table.sortable th::after { content: attr(data-arrow); }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.name { white-space: nowrap; }
.ci { color: #666; font-size: 11px; }
.warn { color: #a35a00; font-weight: bold; cursor: help; }
.muted { color: #999; }
tr.regressed td { background: #f6d5d5; }
tr.improved td { background: #d8efd8; }
tr.slower td { background: #f8e3cf; }
tr.faster td { background: #e6f3dc; }
tr.unchanged td { background: #e6eef7; }
tr.inconclusive td { background: #f3f0e0; }
tr.image-changed td { background: #e8def3; }
tr.failed td, tr.skipped td, tr.missing td, tr.new td { background: #eeeeee; color: #666; }
tr:target td { outline: 2px solid #245a8d; }
tr.group-head th { background: #dde4ec; text-align: left; font-size: 12px; position: static; }
.table-wrap { max-height: 85vh; overflow: auto; border: 1px solid #ccc; margin-bottom: 1em; }
.table-wrap table { border: none; }
.table-wrap thead th { position: sticky; top: 0; z-index: 2; box-shadow: 0 1px 0 #ccc; }
.table-wrap tbody td:first-child { position: sticky; left: 0; z-index: 1; background: #fff; }
.table-wrap tr.regressed td:first-child { background: #f6d5d5; }
.table-wrap tr.improved td:first-child { background: #d8efd8; }
.table-wrap tr.slower td:first-child { background: #f8e3cf; }
.table-wrap tr.faster td:first-child { background: #e6f3dc; }
.table-wrap tr.unchanged td:first-child { background: #e6eef7; }
.table-wrap tr.inconclusive td:first-child { background: #f3f0e0; }
.extra { display: none; }
table.show-extra .extra { display: table-cell; }
.controls { display: flex; gap: 1.2em; align-items: center; flex-wrap: wrap; margin: 0.4em 0; font-size: 13px; }
.controls input[type=search] { width: 26em; padding: 3px 6px; }
.facts { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 0.2em 1.5em; font-size: 13px;
         background: #f6f7f9; border: 1px solid #dde; padding: 0.6em 0.9em; }
.facts div { overflow-wrap: anywhere; }
.facts b { color: #555; font-weight: 600; }
.facts .wide { grid-column: 1 / -1; }
.cols { display: grid; grid-template-columns: repeat(auto-fit, minmax(420px, 1fr)); gap: 0.5em 2em; align-items: start; }
.badges span { display: inline-block; padding: 2px 8px; margin: 0 4px 4px 0; border-radius: 3px; font-size: 13px; }
.verdict-regressed { background: #f6d5d5; } .verdict-improved { background: #d8efd8; }
.verdict-slower { background: #f8e3cf; } .verdict-faster { background: #e6f3dc; }
.verdict-unchanged { background: #e6eef7; } .verdict-inconclusive { background: #f3f0e0; }
.verdict-image-changed { background: #e8def3; }
.verdict-failed, .verdict-missing, .verdict-new, .verdict-skipped { background: #eeeeee; }
.alert { border-left: 4px solid #c44e52; padding: 0.2em 0.7em; margin: 0.4em 0; background: #fbeeee; }
.ok { border-left: 4px solid #55a868; padding: 0.2em 0.7em; margin: 0.4em 0; background: #eef7ee; }
.note { color: #666; font-style: italic; }
dl.read { font-size: 13px; display: grid; grid-template-columns: max-content 1fr; gap: 0.2em 1em; margin: 0.3em 0; }
dl.read dt { font-weight: 600; } dl.read dd { margin: 0; }
img { max-width: 100%; border: 1px solid #ddd; margin-bottom: 0.3em; }
.plot-links { font-size: 12px; margin-bottom: 1.2em; }
"""

# The comparator and the filter's matcher stand alone (tests/plots runs them under node): a
# column is numeric or text as a whole (decided when the page is written, so hashes such as
# "1f85..." sort as text however they begin); empty cells sort last either way.
FUNCTIONS = """
function isNumber(text) {
  return /^[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?$/.test(text.trim());
}
function compareCells(x, y, numeric) {
  if (x === "" || y === "") return (x === "") - (y === "");
  if (numeric) return parseFloat(x) - parseFloat(y);
  return x.localeCompare(y);
}
function rowMatches(data, terms) {
  // data: {search: "lower-case text", key: "value", ...}; a term "key:value" matches that key
  // (space-separated lists, such as the charts a row is drawn in, match any member), any other
  // term a substring of the row's text. Every term must match.
  return terms.every(function (term) {
    var colon = term.indexOf(":");
    if (colon > 0 && Object.prototype.hasOwnProperty.call(data, term.slice(0, colon))) {
      var want = term.slice(colon + 1);
      return (data[term.slice(0, colon)] || "").split(" ").indexOf(want) >= 0;
    }
    return (data.search || "").indexOf(term) >= 0;
  });
}
"""

# Wiring: every table.sortable sorts by a header's click, Enter or Space (aria-sort and an arrow
# show the state); a table with controls also filters, groups and shows its extra columns. A
# link to #filter=TERMS fills the filter; a link to a row clears a filter that hides it.
WIRING = """
function cellKey(cell) {
  return cell.hasAttribute("data-sort") ? cell.getAttribute("data-sort") : cell.textContent.trim();
}
function rowData(row) {
  var d = {search: row.getAttribute("data-search") || row.textContent.toLowerCase()};
  Array.from(row.attributes).forEach(function (a) {
    if (a.name.indexOf("data-f-") === 0) d[a.name.slice(7)] = a.value.toLowerCase();
  });
  return d;
}
function setUp(table) {
  var state = {col: -1, up: true};
  var headers = Array.from(table.tHead.rows[0].cells);
  var body = table.tBodies[0];
  var controls = document.querySelector('[data-controls="' + table.id + '"]');
  var filter = controls && controls.querySelector("input[type=search]");
  var group = controls && controls.querySelector("select");
  var extra = controls && controls.querySelector("input[type=checkbox]");
  var count = controls && controls.querySelector(".count");
  function render() {
    body.querySelectorAll("tr.group-head").forEach(function (r) { r.remove(); });
    var rows = Array.from(body.rows);
    if (state.col >= 0) {
      var numeric = headers[state.col].getAttribute("data-type") === "num";
      rows.sort(function (a, b) {
        var x = cellKey(a.cells[state.col]), y = cellKey(b.cells[state.col]);
        if (x === "" || y === "") return (x === "") - (y === "");
        var r = compareCells(x, y, numeric);
        return state.up ? r : -r;
      });
    }
    var terms = filter ? filter.value.toLowerCase().split(/\\s+/).filter(Boolean) : [];
    var shown = 0;
    rows.forEach(function (r) {
      r.hidden = !rowMatches(rowData(r), terms);
      if (!r.hidden) shown++;
    });
    var by = group ? group.value : "";
    if (by) {
      var keys = [], members = {};
      rows.forEach(function (r) {
        var k = r.getAttribute("data-f-" + by) || "(none)";
        if (!members[k]) { members[k] = []; keys.push(k); }
        members[k].push(r);
      });
      keys.sort(function (a, b) { return compareCells(a, b, isNumber(a) && isNumber(b)); });
      rows = [];
      keys.forEach(function (k) {
        var visible = members[k].filter(function (r) { return !r.hidden; }).length;
        var head = document.createElement("tr");
        head.className = "group-head";
        head.hidden = visible === 0;
        var th = document.createElement("th");
        th.colSpan = headers.length;
        th.textContent = by + " " + k + " (" + visible + ")";
        head.appendChild(th);
        rows.push(head);
        rows = rows.concat(members[k]);
      });
    }
    rows.forEach(function (r) { body.appendChild(r); });
    if (count) count.textContent = shown + " of " + body.querySelectorAll("tr:not(.group-head)").length + " rows";
  }
  headers.forEach(function (th, col) {
    th.tabIndex = 0;
    th.setAttribute("role", "button");
    var sort = function () {
      state.up = state.col === col ? !state.up : true;
      state.col = col;
      headers.forEach(function (h) { h.removeAttribute("aria-sort"); h.setAttribute("data-arrow", ""); });
      th.setAttribute("aria-sort", state.up ? "ascending" : "descending");
      th.setAttribute("data-arrow", state.up ? " \\u25b2" : " \\u25bc");
      render();
    };
    th.addEventListener("click", sort);
    th.addEventListener("keydown", function (e) {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sort(); }
    });
  });
  if (filter) filter.addEventListener("input", render);
  if (group) group.addEventListener("change", render);
  if (extra) extra.addEventListener("change", function () { table.classList.toggle("show-extra", extra.checked); });
  table.render = render;
  table.setFilter = function (text) { if (filter) { filter.value = text; render(); } };
  render();
}
function followHash() {
  var hash = decodeURIComponent(location.hash.slice(1));
  if (hash.indexOf("filter=") === 0) {
    var table = document.getElementById("results");
    if (table && table.setFilter) {
      table.setFilter(hash.slice(7));
      table.scrollIntoView();
    }
    return;
  }
  var row = hash && document.getElementById(hash);
  if (row && row.tagName === "TR" && row.hidden) {
    var owner = row.closest("table");
    if (owner.setFilter) owner.setFilter("");
    row.scrollIntoView();
  }
}
document.querySelectorAll("table.sortable").forEach(setUp);
window.addEventListener("hashchange", followHash);
followHash();
"""

SCRIPT = FUNCTIONS + WIRING


def esc(value):
    return html.escape("" if value is None else str(value))


def is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def fmt(value):
    """A cell's text: floats to 6 significant digits, nothing for None."""
    if value is None:
        return ""
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def anchor(prefix, name):
    """An id for a row named `name` that any fragment and selector can hold."""
    return prefix + "".join(c if c.isalnum() else "_" for c in name)


def interval(value, low, high, spec):
    """A value with its interval beside it, both formatted by `spec` (".4g", ".4f")."""
    if value is None:
        return ""
    text = format(value, spec)
    if low is not None and high is not None:
        text += f' <span class="ci">[{format(low, spec)}, {format(high, spec)}]</span>'
    return text


def numeric_column(values):
    """A column sorts as numbers only when every non-empty cell is one."""
    texts = [fmt(v) for v in values if fmt(v) != ""]
    return bool(texts) and all(is_number(t) for t in texts)


def table(columns, rows, row_class=None, sortable=True, table_id=None):
    """A plain table of dict rows (the matrix page's and the record tables)."""
    numeric = {c: numeric_column(r.get(c) for r in rows) for c in columns}
    ident = f' id="{esc(table_id)}"' if table_id else ""
    out = [f'<table class="sortable"{ident}><thead><tr>' if sortable else f"<table{ident}><thead><tr>"]
    out += [f'<th data-type="{"num" if numeric[c] else "text"}">{esc(c)}</th>' for c in columns]
    out.append("</tr></thead><tbody>")
    for r in rows:
        cls = f' class="{esc(row_class(r))}"' if row_class and row_class(r) else ""
        out.append(f"<tr{cls}>")
        for c in columns:
            text = fmt(r.get(c))
            out.append(f'<td class="num">{esc(text)}</td>' if numeric[c] else f"<td>{esc(text)}</td>")
        out.append("</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def record(pairs):
    """A record (field, value) as a two-column table that does not sort: its order is meaning."""
    rows = [{"field": k, "value": v if not isinstance(v, (list, dict)) else json.dumps(v)} for k, v in pairs]
    return table(["field", "value"], rows, sortable=False)


def facts(items):
    """The first screen's facts: (label, text, wide) triples as a grid; text is already HTML."""
    return '<div class="facts">' + "".join(
        f'<div{" class=wide" if wide else ""}><b>{esc(label)}</b> {text}</div>' for label, text, wide in items) + "</div>"


def controls(table_id, rows, extra_columns, group_choices):
    """The filter box, the grouping choice and the extra columns' toggle of one table."""
    options = '<option value="">no grouping</option>' + "".join(
        f'<option value="{esc(v)}">group by {esc(label)}</option>' for v, label in group_choices)
    toggle = (f'<label><input type="checkbox"> show all columns (+{extra_columns})</label>'
              if extra_columns else "")
    return (f'<div class="controls" data-controls="{esc(table_id)}">'
            f'<label>Filter <input type="search" aria-label="filter the rows" '
            f'placeholder="text, or technique:pom form:const status:failed flag:few-frames"></label>'
            f'<label><select aria-label="group the rows">{options}</select></label>{toggle}'
            f'<span class="count">{rows} rows</span></div>')


def plots(entries):
    """entries: (stem, title, file names or None, note, links HTML)."""
    out = []
    for stem, title, files, note, links in entries:
        out.append(f'<h3 id="plot-{esc(stem)}">{esc(title)}</h3>')
        if files:
            out += [f'<img src="{esc(f)}" alt="{esc(title)}">' for f in files]
            if links:
                out.append(f'<div class="plot-links">{links}</div>')
        else:
            out.append(f'<p class="note">{esc(note)}</p>')
    return "\n".join(out)


def document(title, sections, intro=""):
    """sections: (heading, HTML, id); intro: HTML before the first section (the first screen)."""
    body = "\n".join(f'<h2 id="{esc(ident)}">{esc(h)}</h2>\n{content}' for h, content, ident in sections)
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<meta name=\"viewport\" content=\"width=device-width\"><title>{esc(title)}</title>"
            f"<style>{STYLE}</style></head><body>\n<h1>{esc(title)}</h1>\n{intro}\n{body}\n"
            f"<script>{SCRIPT}</script></body></html>\n")
