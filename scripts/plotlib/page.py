"""index.html: the run's metadata, every plot, the results table. One file with its styles and
its sorting script inline, so it opens from disk with no server and no network."""
import html

STYLE = """
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; font-size: 12px; margin-bottom: 2em; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; }
th { background: #eee; user-select: none; }
table.sortable th { cursor: pointer; }
table.sortable th::after { content: attr(data-arrow); }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.regressed td { background: #f6d5d5; }
tr.improved td { background: #d8efd8; }
tr.failed td, tr.skipped td { color: #888; }
img { max-width: 100%; border: 1px solid #ddd; margin-bottom: 0.5em; }
.note { color: #666; font-style: italic; }
"""

# Click a header (or focus it and press Enter or Space) to sort by it; the header shows the
# direction (aria-sort and an arrow). A cell is a number only when all of it is one, so hashes
# such as "1f85..." sort as text; empty cells sort last either way.
SCRIPT = """
function isNumber(text) {
  return /^[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?$/.test(text.trim());
}
function compareCells(x, y) {
  if (x === "" || y === "") return (x === "") - (y === "");
  if (isNumber(x) && isNumber(y)) return parseFloat(x) - parseFloat(y);
  return x.localeCompare(y);
}
document.querySelectorAll("table.sortable").forEach(function (table) {
  var headers = table.querySelectorAll("th");
  headers.forEach(function (th, col) {
    th.tabIndex = 0;
    th.setAttribute("role", "button");
    var sort = function () {
      var body = table.tBodies[0], rows = Array.from(body.rows);
      var up = th.getAttribute("aria-sort") !== "ascending";
      headers.forEach(function (h) { h.removeAttribute("aria-sort"); h.dataset.arrow = ""; });
      th.setAttribute("aria-sort", up ? "ascending" : "descending");
      th.dataset.arrow = up ? " \u25b2" : " \u25bc";
      rows.sort(function (a, b) {
        var x = a.cells[col].textContent, y = b.cells[col].textContent;
        if (x === "" || y === "") return (x === "") - (y === "");
        var r = compareCells(x, y);
        return up ? r : -r;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    };
    th.addEventListener("click", sort);
    th.addEventListener("keydown", function (e) {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sort(); }
    });
  });
});
"""

META_KEYS = ["date", "renderer", "vendor", "version", "glsl_version", "backend", "device", "timing_source",
             "timer_trust", "suite", "filter", "shard", "size", "repetitions", "isolate", "seed", "configs",
             "configs_done", "status", "wall_s", "cpu_model", "cores", "os", "host", "git_commit", "build_type"]


def esc(value):
    return html.escape("" if value is None else str(value))


def is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def table(columns, rows, row_class=None, sortable=True):
    out = ['<table class="sortable"><thead><tr>' if sortable else "<table><thead><tr>"]
    out += [f"<th>{esc(c)}</th>" for c in columns]
    out.append("</tr></thead><tbody>")
    for r in rows:
        cls = f' class="{esc(row_class(r))}"' if row_class else ""
        out.append(f"<tr{cls}>")
        for c in columns:
            v = r.get(c)
            text = "" if v is None else (f"{v:.6g}" if isinstance(v, float) else str(v))
            out.append(f'<td class="num">{esc(text)}</td>' if is_number(text) else f"<td>{esc(text)}</td>")
        out.append("</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def meta_table(meta):
    rows = [{"field": k, "value": meta[k] if not isinstance(meta[k], (list, dict)) else str(meta[k])}
            for k in META_KEYS if k in meta]
    return table(["field", "value"], rows, sortable=False)  # a record, not a list: its order is meaning


def plots(entries):
    """entries: (title, file name or None, note)."""
    out = []
    for title, files, note in entries:
        out.append(f"<h3>{esc(title)}</h3>")
        if files:
            out += [f'<img src="{esc(f)}" alt="{esc(title)}">' for f in files]
        else:
            out.append(f'<p class="note">{esc(note)}</p>')
    return "\n".join(out)


def document(title, sections):
    body = "\n".join(f"<h2>{esc(h)}</h2>\n{content}" for h, content in sections)
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{esc(title)}</title>"
            f"<style>{STYLE}</style></head><body>\n<h1>{esc(title)}</h1>\n{body}\n"
            f"<script>{SCRIPT}</script></body></html>\n")
