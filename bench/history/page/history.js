// The history page (texbench history page): frame time across commits, drawn from the JSON in
// #history-data into #app. Self-contained: no network, no library; plain ES2017.
//
// What the browser check (tests/browser/check_history_page.js) relies on:
//   #app[data-ready]                 set when the page is first drawn; data-draw-ms: how long it took;
//                                    #app[data-drawing] while plots wait to be drawn (after a filter change)
//   section.chart#chart-T[data-technique=T]   one a technique, [hidden] when no line is left
//   path.series-line[data-series=ID] one a drawn series (path.series-ci: its interval bars)
//   g.change-marker[data-commit=ID]  a change point in a chart; its text.change-label "77aa00bb x1.50"
//   tr.finding[data-commit=ID]       a commit's finding in #changes-table; tr.change-row its per-series rows
//   #filter-technique, #filter-stack, #filter-config, #filter-error, #filter-count, #nothing, #tooltip
"use strict";
(() => {
  const SVGNS = "http://www.w3.org/2000/svg";
  // Matplotlib's tab10, then darker partners (light shades vanish on white).
  const PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                   "#bcbd22", "#17becf", "#174f78", "#b35a09", "#1e701e", "#961b1c", "#674186", "#613b34",
                   "#9e5388", "#4d4d4d", "#83841a", "#0f8391"];
  const COLLAPSE_OVER = 60;      // more change rows than this: the findings start collapsed
  const LEGEND_MAX = 60;         // legend entries a chart shows
  const HOVER_RADIUS = 30;       // px from a point that still shows its tooltip
  const CHART_HEIGHT = 300;
  const MARGIN = {l: 58, r: 16, t: 48, b: 30};
  const LABEL_ROWS = [12, 24, 36];
  const DRAW_SLICE_MS = 40;      // the plots drawn in one go before the page gets a turn

  const app = document.getElementById("app");
  if (!app) return;
  const started = performance.now();

  // ---- small helpers ------------------------------------------------------------------------
  function h(tag, attrs, children) {
    const e = document.createElement(tag);
    if (attrs) {
      for (const k of Object.keys(attrs)) {
        const v = attrs[k];
        if (v === undefined || v === null || v === false) continue;
        if (k === "text") e.textContent = String(v);
        else e.setAttribute(k, v === true ? "" : String(v));
      }
    }
    if (children) for (const c of children) if (c !== null && c !== undefined && c !== "") e.append(c);
    return e;
  }
  function sv(tag, attrs, text) {
    const e = document.createElementNS(SVGNS, tag);
    if (attrs) for (const k of Object.keys(attrs)) e.setAttribute(k, String(attrs[k]));
    if (text !== undefined) e.textContent = text;
    return e;
  }
  const arr = (v) => (Array.isArray(v) ? v : []);
  const str = (v) => (v === undefined || v === null ? "" : String(v));
  const num = (v) => (typeof v === "number" && isFinite(v) ? v : NaN);
  const isInt = (v) => typeof v === "number" && Number.isInteger(v);
  const short = (id) => str(id).slice(0, 8);
  const r1 = (v) => Math.round(v * 10) / 10;
  function fmtMs(v) {
    if (!isFinite(v)) return "?";
    const a = Math.abs(v);
    return v.toFixed(a >= 100 ? 1 : a >= 10 ? 2 : 3);
  }
  function fmtRel(v) { return isFinite(v) ? v.toFixed(Math.abs(v - 1) < 0.1 ? 3 : 2) : "?"; }
  function fmtRatio(v) { return isFinite(v) ? "x" + fmtRel(v) : "x?"; }
  function fmtP(v) {
    if (!isFinite(v)) return "?";
    if (v === 0) return "0";
    return v < 0.001 ? v.toExponential(1) : String(Number(v.toPrecision(2)));
  }
  function fmtTime(t) {
    const m = /^(\d{4}-\d\d-\d\d)[T ](\d\d:\d\d)/.exec(str(t));
    return m ? m[1] + " " + m[2] : str(t);
  }
  function fmtDate(t) {
    const m = /^\d{4}-\d\d-\d\d/.exec(str(t));
    return m ? m[0] : str(t);
  }
  // " [low, high]", or nothing when neither is known.
  function span(lo, hi, f) { return isFinite(lo) || isFinite(hi) ? ` [${f(lo)}, ${f(hi)}]` : ""; }
  function fmtCount(n) { return String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ","); }
  function plural(n, one, many) { return fmtCount(n) + " " + (n === 1 ? one : many || one + "s"); }
  // The last position in sorted `a` (first n) whose value is < v, or -1.
  function before(a, n, v) {
    let lo = 0, hi = n;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (a[mid] < v) lo = mid + 1; else hi = mid; }
    return lo - 1;
  }

  // ---- the data ------------------------------------------------------------------------------
  let raw;
  try {
    const node = document.getElementById("history-data");
    raw = JSON.parse(node ? node.textContent : "null");
  } catch (e) {
    app.append(h("h1", {text: "texbench history"}), h("p", {class: "alert", text: "This page's data cannot be read: " + e.message}));
    app.setAttribute("data-ready", "");
    return;
  }
  if (!raw || typeof raw !== "object") {
    app.append(h("h1", {text: "texbench history"}), h("p", {class: "alert", text: "This page holds no history data."}));
    app.setAttribute("data-ready", "");
    return;
  }

  // One series' points as typed arrays, ordered by commit, the unreadable ones left out. Its own
  // function so that the engine optimises it early (it runs once a series).
  function readPoints(all, reference) {
    let n = 0, ordered = true, last = -Infinity;
    for (let i = 0; i < all.length; i++) {
      const p = all[i];
      if (!Array.isArray(p) || !isFinite(num(p[0])) || !isFinite(num(p[1]))) continue;
      if (p[0] < last) ordered = false;
      last = p[0];
      n++;
    }
    let pts = all;
    if (n !== all.length || !ordered) {
      pts = all.filter((p) => Array.isArray(p) && isFinite(num(p[0])) && isFinite(num(p[1])));
      if (!ordered) pts.sort((a, b) => a[0] - b[0]);
    }
    const idx = new Float64Array(n), med = new Float64Array(n), lo = new Float64Array(n), hi = new Float64Array(n);
    const busy = new Uint8Array(n);
    let nb = 0;
    for (let i = 0; i < n; i++) {
      const p = pts[i];
      idx[i] = p[0]; med[i] = p[1];
      const a = p[2], b = p[3];
      lo[i] = typeof a === "number" ? a : NaN;
      hi[i] = typeof b === "number" ? b : NaN;
      if (p[4]) { busy[i] = 1; nb++; }
    }
    let ref = reference;
    if (!(ref > 0)) ref = n && med[0] > 0 ? med[0] : 1;
    const rel = new Float64Array(n), rlo = new Float64Array(n), rhi = new Float64Array(n);
    for (let i = 0; i < n; i++) { rel[i] = med[i] / ref; rlo[i] = lo[i] / ref; rhi[i] = hi[i] / ref; }
    return {n, idx, med, lo, hi, busy, nb, rel, rlo, rhi, ref};
  }

  function prepare(d) {
    const commits = arr(d.commits).filter((c) => c && typeof c === "object")
      .map((c, i) => ({id: str(c.id), time: str(c.time), index: isInt(c.index) ? c.index : i}));
    const commitAt = new Map(), commitById = new Map();
    for (const c of commits) {
      if (!commitAt.has(c.index)) commitAt.set(c.index, c);
      if (!commitById.has(c.id)) commitById.set(c.id, c);
    }
    const stacks = arr(d.stacks).filter((s) => s && typeof s === "object").map((s) => ({id: str(s.id), label: str(s.label)}));
    const stackLabel = new Map(stacks.map((s) => [s.id, s.label || s.id]));

    const series = [], seriesById = new Map(), techniques = [], byTechnique = new Map();
    let xmin = Infinity, xmax = -Infinity, points = 0, busyPoints = 0;
    for (const c of commits) { xmin = Math.min(xmin, c.index); xmax = Math.max(xmax, c.index); }
    for (const s of arr(d.series)) {
      if (!s || typeof s !== "object") continue;
      const config = str(s.config);
      const technique = str(s.technique) || config.split(":")[0] || "(unnamed)";
      const {n, idx, med, lo, hi, busy, nb, rel, rlo, rhi, ref} = readPoints(arr(s.points), num(s.reference_ms));
      if (n) { xmin = Math.min(xmin, idx[0]); xmax = Math.max(xmax, idx[n - 1]); }
      points += n;
      busyPoints += nb;
      const stack = str(s.stack);
      const one = {id: str(s.id), config, lower: config.toLowerCase(), technique, stack,
                   stackLabel: stackLabel.get(stack) || stack, ref, n, nb, idx, med, lo, hi, busy, rel, rlo, rhi,
                   changes: [], slot: 0, label: config};
      series.push(one);
      if (!seriesById.has(one.id)) seriesById.set(one.id, one);
      if (!byTechnique.has(technique)) { byTechnique.set(technique, []); techniques.push(technique); }
      one.slot = byTechnique.get(technique).length;
      byTechnique.get(technique).push(one);
    }
    if (!isFinite(xmin)) { xmin = 0; xmax = 0; }

    const changes = [];
    for (const c of arr(d.changes)) {
      if (!c || typeof c !== "object") continue;
      const ser = seriesById.get(str(c.series)) || null;
      const config = str(c.config) || (ser ? ser.config : "");
      const technique = str(c.technique) || (ser ? ser.technique : config.split(":")[0]);
      const stack = str(c.stack) || (ser ? ser.stack : "");
      const afterCommit = str(c.after_commit);
      let after = isInt(c.after_index) ? c.after_index : NaN;
      if (!isFinite(after) && commitById.has(afterCommit)) after = commitById.get(afterCommit).index;
      const ratio = num(c.ratio);
      let direction = str(c.direction);
      if (direction !== "regression" && direction !== "improvement") direction = ratio < 1 ? "improvement" : "regression";
      let prev = after - 1;
      if (ser && isFinite(after)) { const k = before(ser.idx, ser.n, after); if (k >= 0) prev = ser.idx[k]; }
      const one = {series: ser, seriesId: str(c.series), config, lower: config.toLowerCase(), technique, stack,
                   stackLabel: stackLabel.get(stack) || stack, afterCommit, beforeCommit: str(c.before_commit),
                   after, prev, ratio, ratioLow: num(c.ratio_low), ratioHigh: num(c.ratio_high), p: num(c.p_value),
                   direction, inWindow: c.in_window === true, before: [num(c.level_before_ms), num(c.level_before_low_ms), num(c.level_before_high_ms)],
                   afterLevel: [num(c.level_after_ms), num(c.level_after_low_ms), num(c.level_after_high_ms)]};
      changes.push(one);
      if (ser) ser.changes.push(one);
    }
    // Findings: one a commit, newest first; in each, regressions first, the largest first.
    const findingMap = new Map();
    for (const c of changes) {
      if (!findingMap.has(c.afterCommit)) findingMap.set(c.afterCommit, {commit: c.afterCommit, index: c.after, changes: []});
      const f = findingMap.get(c.afterCommit);
      if (isFinite(c.after) && !(c.after <= f.index)) f.index = c.after;
      f.changes.push(c);
    }
    const size = (c) => (isFinite(c.ratio) && c.ratio > 0 ? Math.abs(Math.log(c.ratio)) : 0);
    const findings = Array.from(findingMap.values());
    for (const f of findings) {
      f.changes.sort((a, b) => (a.direction === b.direction ? size(b) - size(a) : a.direction === "regression" ? -1 : 1));
      f.time = (commitById.get(f.commit) || commitAt.get(f.index) || {}).time || "";
    }
    findings.sort((a, b) => {
      const x = isFinite(a.index) ? a.index : -Infinity, y = isFinite(b.index) ? b.index : -Infinity;
      return x !== y ? y - x : a.commit.localeCompare(b.commit);
    });
    // Legend labels: the config less its technique and the parts every series of the chart shares.
    for (const t of techniques) {
      const list = byTechnique.get(t);
      const parts = list.map((s) => s.config.split(":").slice(1));
      const common = parts[0].filter((p) => parts.every((q) => q.includes(p)));
      const stacksHere = new Set(list.map((s) => s.stack));
      list.forEach((s, i) => {
        let label = parts[i].filter((p) => !common.includes(p)).join(":");
        if (stacksHere.size > 1) label = (label ? label + " " : "") + "@" + s.stack;
        s.label = label || s.config;
      });
      list.common = list.length > 1 ? common : [];
    }
    return {title: str(d.title), generated: str(d.generated), minChange: num(d.min_change), pValue: num(d.p_value),
            window: str(d.window), busyLeftOut: num(d.busy_left_out),
            commits, commitAt, commitById, stacks, stackLabel, series, seriesById, techniques, byTechnique,
            changes, findings, xmin, xmax, points, busyPoints};
  }

  const model = prepare(raw);
  const state = {technique: "", stack: "", config: ""};
  let matcher = makeMatcher("");

  function makeMatcher(text) {
    if (text === "") return {test: () => true, error: ""};
    if (text[0] === "/") {
      let body = text.slice(1);
      if (body.length > 0 && body.endsWith("/")) body = body.slice(0, -1);
      try {
        const re = new RegExp(body, "i");
        return {test: (lower, config) => re.test(config), error: ""};
      } catch (e) {
        return {test: () => true, error: "bad regular expression: " + e.message};
      }
    }
    const low = text.toLowerCase();
    return {test: (lower) => lower.includes(low), error: ""};
  }
  function seriesShown(s) {
    return (state.technique === "" || s.technique === state.technique) &&
           (state.stack === "" || s.stack === state.stack) && matcher.test(s.lower, s.config);
  }
  function changeShown(c) {
    if (c.series) return seriesShown(c.series);
    return (state.technique === "" || c.technique === state.technique) &&
           (state.stack === "" || c.stack === state.stack) && matcher.test(c.lower, c.config);
  }

  // ---- the page's frame ---------------------------------------------------------------------
  function factsBlock() {
    const m = model;
    const items = [];
    const add = (label, text, wide) => items.push(h("div", wide ? {class: "wide"} : null, [h("b", {text: label}), " " + text]));
    const first = m.commits[0], last = m.commits[m.commits.length - 1];
    add("Commits", m.commits.length ? `${fmtCount(m.commits.length)}: ${short(first.id)} (${fmtDate(first.time)}) .. ${short(last.id)} (${fmtDate(last.time)})` : "none");
    add("Series", `${fmtCount(m.series.length)} in ${plural(m.techniques.length, "technique")}`);
    const pct = m.points ? ` (${(100 * m.busyPoints / m.points).toFixed(1)}%)` : "";
    add("Points", `${fmtCount(m.points)}, ${fmtCount(m.busyPoints)} measured busy${pct}` +
        (isFinite(m.busyLeftOut) ? `; the analysis left out ${fmtCount(m.busyLeftOut)} busy` : ""));
    const regs = m.changes.filter((c) => c.direction === "regression").length;
    add("Changes", `${fmtCount(m.changes.length)} in ${plural(m.findings.length, "commit")}: ${fmtCount(regs)} slower, ${fmtCount(m.changes.length - regs)} faster`);
    const mc = isFinite(m.minChange) ? `${Number((m.minChange * 100).toPrecision(3))}%` : "?";
    add("Analysis", `a change of at least ${mc} at p < ${fmtP(m.pValue)}`);
    add("Generated", fmtTime(m.generated) || "?");
    if (m.window) {
      const inside = m.changes.filter((c) => c.inWindow);
      const slower = inside.filter((c) => c.direction === "regression").length;
      add("Window", `${m.window}: ${plural(inside.length, "change")} in it, ${fmtCount(slower)} slower`, true);
    }
    add("Stacks", m.stacks.length ? m.stacks.map((s) => `${s.id}: ${s.label}`).join("; ") : "none", true);
    return h("div", {class: "facts"}, items);
  }

  const h1 = h("h1", null, ["texbench history", model.title ? " " : null, model.title ? h("span", {class: "db", text: model.title}) : null]);
  app.append(h1, factsBlock());

  // ---- the change list ----------------------------------------------------------------------
  const changesHead = h("h2", {id: "changes", text: "Changes"});
  const changesNote = h("span", {class: "count", id: "changes-count"});
  const changesToggle = h("button", {type: "button", id: "changes-toggle"});
  const changesBox = h("div", {class: "changes-box"});
  app.append(changesHead);
  const findingViews = [];
  if (model.changes.length === 0) {
    changesBox.append(h("p", {class: "ok", id: "no-changes", text: "No change points found."}));
    app.append(changesBox);
  } else {
    const table = h("table", {id: "changes-table", class: "changes"});
    const cols = ["Config", "Stack", "Before (ms)", "After (ms)", "Ratio", "p", "Direction"];
    table.append(h("thead", null, [h("tr", null, cols.map((c) => h("th", {text: c})))]));
    const collapsed = model.changes.length > COLLAPSE_OVER;
    for (const f of model.findings) {
      const body = h("tbody", {class: "finding-group" + (collapsed ? " collapsed" : ""), "data-commit": f.commit});
      const toggle = h("button", {type: "button", class: "toggle", "aria-expanded": collapsed ? "false" : "true",
                                  title: "show or hide this commit's series", text: collapsed ? "\u25b8" : "\u25be"});
      const summary = h("span", {class: "summary"});
      const techniques = Array.from(new Set(f.changes.map((c) => c.technique)));
      const links = h("span", {class: "charts"}, ["charts: "].concat(...techniques.map((t, i) =>
        [i ? ", " : "", chartLink(t, t)])));
      const when = h("span", {class: "muted",
                              text: [fmtTime(f.time), f.changes[0].beforeCommit ? "after " + short(f.changes[0].beforeCommit) : ""].filter(Boolean).join(", ")});
      const windowTag = f.changes.some((c) => c.inWindow) ? h("span", {class: "in-window", text: "in the window"}) : null;
      const headRow = h("tr", {class: "finding", "data-commit": f.commit},
                        [h("td", {colspan: cols.length}, [toggle, " ", h("code", {class: "commit", text: f.commit}), ": ", summary, " ", when, " ", windowTag, windowTag ? " " : null, links])]);
      body.append(headRow);
      const rows = [];
      for (const c of f.changes) {
        const ms = (v) => h("td", {class: "num"}, [fmtMs(v[0]), h("span", {class: "ci", text: span(v[1], v[2], fmtMs)})]);
        const row = h("tr", {class: "change-row " + c.direction, "data-series": c.seriesId, "data-technique": c.technique, "data-commit": f.commit}, [
          h("td", {class: "name"}, [chartLink(c.technique, c.config)]),
          h("td", {class: "stack", title: c.stackLabel, text: c.stackLabel}),
          ms(c.before), ms(c.afterLevel),
          h("td", {class: "num"}, [fmtRatio(c.ratio), h("span", {class: "ci", text: span(c.ratioLow, c.ratioHigh, fmtRel)})]),
          h("td", {class: "num", text: fmtP(c.p)}),
          h("td", {text: c.direction}),
        ]);
        rows.push({row, change: c});
        body.append(row);
      }
      toggle.addEventListener("click", () => setCollapsed(body, !body.classList.contains("collapsed")));
      table.append(body);
      findingViews.push({finding: f, body, headRow, summary, rows});
    }
    changesToggle.addEventListener("click", () => {
      const open = findingViews.some((v) => v.body.classList.contains("collapsed"));
      for (const v of findingViews) setCollapsed(v.body, !open);
      updateToggleAll();
    });
    changesHead.append(" ", changesNote, " ", changesToggle);
    changesBox.append(h("div", {class: "table-wrap"}, [table]), h("p", {class: "note", id: "no-change-match", hidden: true, text: "No change matches the filters."}));
    app.append(changesBox);
    updateToggleAll();
  }
  // A link to a technique's chart; plain text when the history draws none for it.
  function chartLink(technique, text) {
    return model.byTechnique.has(technique) ? h("a", {href: "#chart-" + technique, "data-technique": technique, text}) : h("span", {text});
  }
  function setCollapsed(body, yes) {
    body.classList.toggle("collapsed", yes);
    const t = body.querySelector("button.toggle");
    t.setAttribute("aria-expanded", yes ? "false" : "true");
    t.textContent = yes ? "\u25b8" : "\u25be";
    updateToggleAll();
  }
  function updateToggleAll() {
    const any = findingViews.some((v) => v.body.classList.contains("collapsed"));
    changesToggle.textContent = any ? "expand all" : "collapse all";
    changesToggle.setAttribute("aria-expanded", any ? "false" : "true");
  }
  function summaryText(list, total) {
    const part = (dir, word) => {
      const rs = list.filter((c) => c.direction === dir).map((c) => c.ratio).filter(isFinite);
      const n = list.filter((c) => c.direction === dir).length;
      if (!n) return "";
      const lo = Math.min(...rs), hi = Math.max(...rs);
      const range = !rs.length ? "" : lo === hi ? ` (${fmtRatio(lo)})` : ` (${fmtRatio(lo)} .. ${fmtRatio(hi)})`;
      return `${n} series ${word}${range}`;
    };
    const text = [part("regression", "slower"), part("improvement", "faster")].filter(Boolean).join(", ");
    return total > list.length ? `${text}; ${total - list.length} more hidden by the filters` : text;
  }

  // ---- the filters --------------------------------------------------------------------------
  const techniqueSelect = h("select", {id: "filter-technique", "aria-label": "technique"},
    [h("option", {value: "", text: "All"})].concat(model.techniques.map((t) =>
      h("option", {value: t, text: `${t} (${model.byTechnique.get(t).length})`}))));
  const stackSelect = h("select", {id: "filter-stack", "aria-label": "stack"},
    [h("option", {value: "", text: "All"})].concat(model.stacks.map((s) =>
      h("option", {value: s.id, title: s.label, text: s.label || s.id}))));
  const configInput = h("input", {type: "search", id: "filter-config", "aria-label": "config", spellcheck: "false",
                                  placeholder: "substring, or /regex", title: "a substring of the config name (any case); starting with / a regular expression"});
  const errorBox = h("span", {class: "filter-error", id: "filter-error", role: "alert", hidden: true});
  const clearButton = h("button", {type: "button", id: "filter-clear", text: "clear"});
  const countBox = h("span", {class: "count", id: "filter-count"});
  const filters = h("div", {class: "controls", id: "filters"}, [
    h("label", null, ["Technique ", techniqueSelect]),
    h("label", null, ["Stack ", stackSelect]),
    h("label", null, ["Config ", configInput]),
    errorBox, clearButton, countBox]);
  app.append(h("h2", {id: "trends", text: "Trends"}), filters);
  const nothing = h("p", {class: "note", id: "nothing", hidden: true, text: "No series matches the filters."});
  app.append(nothing);
  if (model.series.length === 0) app.append(h("p", {class: "note", id: "no-series", text: "This history holds no series."}));

  // ---- the charts ---------------------------------------------------------------------------
  const chartsBox = h("div", {id: "charts"});
  app.append(chartsBox);
  const tooltip = h("div", {id: "tooltip", class: "tooltip", role: "tooltip", hidden: true});
  document.body.append(tooltip);

  const charts = model.techniques.map((t, n) => {
    const list = model.byTechnique.get(t);
    const sub = h("span", {class: "sub"});
    const section = h("section", {class: "chart", id: "chart-" + t, "data-technique": t, tabindex: "-1"});
    const plot = h("div", {class: "plot"});
    const legend = h("div", {class: "legend"});
    const common = list.common.length ? h("div", {class: "common", text: "every series here: " + list.common.join(", ")}) : null;
    section.append(h("h3", null, [t, " ", sub]), plot, legend);
    if (common) section.append(common);
    chartsBox.append(section);
    const chart = {technique: t, n, list, section, plot, legend, sub, key: "", members: null, pending: null, view: null, hot: null};
    plot.addEventListener("mousemove", (e) => hover(chart, e));
    plot.addEventListener("mouseleave", () => unhover(chart));
    legend.addEventListener("mouseover", (e) => {
      const item = e.target.closest && e.target.closest(".legend-item");
      if (item && chart.view) highlight(chart, chart.view.byId.get(item.getAttribute("data-series")) || null);
    });
    legend.addEventListener("mouseleave", () => highlight(chart, null));
    return chart;
  });

  function niceStep(span, count) {
    const raw = span / Math.max(1, count);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const f = raw / p;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 2.5 ? 2.5 : f <= 5 ? 5 : 10) * p;
  }

  // One series' line, interval bars, busy points and dots as path text. The line joins the points
  // measured idle (all of them when every one was busy); busy points are hollow circles on their own.
  function seriesPaths(s, X, XS, YS, dots) {
    let line = "", bars = "", busy = "", spots = "";
    const allBusy = s.nb === s.n;
    for (let i = 0; i < s.n; i++) {
      const x = XS(s.idx[i]), y = YS(s.rel[i]);
      if (allBusy || !s.busy[i]) line += (line ? "L" : "M") + x + " " + y;
      const a = s.rlo[i], b = s.rhi[i];
      if (a === a && b === b) bars += "M" + x + " " + YS(a) + "V" + YS(b);
      if (s.busy[i]) busy += "M" + r1(X(s.idx[i]) - 2.5) + " " + y + "a2.5 2.5 0 1 0 5 0a2.5 2.5 0 1 0 -5 0";
      else if (dots || s.n - s.nb < 2) spots += "M" + x + " " + y + "h0";
    }
    return {line, bars, busy, spots};
  }

  // The change points of a chart's visible series, one group an after commit.
  function changeGroups(vis) {
    const groups = new Map();
    for (const s of vis) {
      for (const c of s.changes) {
        if (!isFinite(c.after) || c.after < model.xmin || c.after > model.xmax) continue;
        if (!groups.has(c.afterCommit)) groups.set(c.afterCommit, {commit: c.afterCommit, after: c.after, prev: c.prev, list: []});
        const g = groups.get(c.afterCommit);
        if (c.prev > g.prev) g.prev = c.prev;
        g.list.push(c);
      }
    }
    return groups;
  }

  // The legend (the visible series, their names clipped) and the count beside the heading: made at
  // once when the filters change, so that the page's layout does not wait for the plots.
  function drawLegend(chart, vis) {
    const items = vis.slice(0, LEGEND_MAX).map((s) => h("span", {class: "legend-item", "data-series": s.id, title: `${s.config} on ${s.stackLabel}`},
      [h("i", {style: `background:${PALETTE[s.slot % PALETTE.length]}`}), s.label]));
    if (vis.length > LEGEND_MAX) items.push(h("span", {class: "legend-more", text: `+${vis.length - LEGEND_MAX} more`}));
    chart.legend.replaceChildren(...items);
    const groups = changeGroups(vis);
    const nch = Array.from(groups.values()).reduce((a, g) => a + g.list.length, 0);
    chart.sub.textContent = `${vis.length} of ${plural(chart.list.length, "series", "series")}` + (nch ? `, ${plural(nch, "change")} at ${plural(groups.size, "commit")}` : "");
  }

  function drawChart(chart, vis, width) {
    const M = MARGIN, H = CHART_HEIGHT, W = Math.max(360, Math.floor(width));
    const pw = W - M.l - M.r, ph = H - M.t - M.b;
    const x0 = model.xmin - 0.5, x1 = model.xmax + 0.5;
    const kx = pw / (x1 - x0);
    const X = (i) => M.l + (i - x0) * kx;
    // The y range: the medians measured idle (all of them when none was), and 1.0.
    let lo = Infinity, hi = -Infinity;
    for (const pass of [0, 1]) {
      for (const s of vis) {
        for (let i = 0; i < s.n; i++) {
          if (pass === 0 && s.busy[i]) continue;
          const v = s.rel[i];
          if (isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
        }
      }
      if (lo <= hi) break;
    }
    if (!(lo <= hi)) { lo = 1; hi = 1; }
    lo = Math.min(lo, 1); hi = Math.max(hi, 1);
    if (hi - lo < 0.02) { const mid = (hi + lo) / 2; lo = mid - 0.01; hi = mid + 0.01; }
    const pad = (hi - lo) * 0.08;
    lo -= pad; hi += pad;
    const ky = ph / (hi - lo);
    // Points off the scale (busy ones; the range is the idle points') sit on its edge.
    const Y = (v) => { const y = M.t + (hi - v) * ky; return y < M.t + 2 ? M.t + 2 : y > M.t + ph - 2 ? M.t + ph - 2 : y; };

    const svg = sv("svg", {class: "trend", width: W, height: H, role: "img",
                           "aria-label": `${chart.technique}: frame time relative to each series' first level, ${vis.length} series`});
    const clipId = "clip-" + chart.n;
    const defs = sv("defs");
    const clip = sv("clipPath", {id: clipId});
    clip.append(sv("rect", {x: M.l, y: M.t, width: pw, height: ph}));
    defs.append(clip);
    svg.append(defs);

    // The grid and the y axis.
    const step = niceStep(hi - lo, 6);
    const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) + (Math.abs(step / Math.pow(10, Math.floor(Math.log10(step))) - 2.5) < 1e-6 ? 1 : 0);
    const grid = [], yAxis = sv("g", {class: "y-axis"});
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) {
      const y = r1(Y(v));
      if (Math.abs(v - 1) > step * 1e-3) grid.push(`M${M.l} ${y}H${M.l + pw}`);
      yAxis.append(sv("text", {x: M.l - 6, y: y + 3.5, "text-anchor": "end"}, v.toFixed(decimals)));
    }
    svg.append(sv("path", {class: "grid", d: grid.join("")}));
    svg.append(sv("path", {class: "unity", d: `M${M.l} ${r1(Y(1))}H${M.l + pw}`}));
    yAxis.append(sv("text", {class: "axis-title", transform: `translate(14 ${M.t + ph / 2}) rotate(-90)`, "text-anchor": "middle"}, "median / first level"));
    svg.append(yAxis);

    // The x axis: short commit ids, thinned so that they do not overlap.
    const xAxis = sv("g", {class: "x-axis"});
    const every = Math.max(1, Math.ceil((model.xmax - model.xmin + 1) / Math.max(1, Math.floor(pw / 66))));
    const ticks = [];
    for (let i = Math.ceil(model.xmin / every) * every; i <= model.xmax; i += every) {
      const c = model.commitAt.get(i);
      if (!c) continue;
      const x = r1(X(i));
      ticks.push(`M${x} ${M.t + ph}v4`);
      const label = sv("text", {x, y: M.t + ph + 15, "text-anchor": "middle"}, short(c.id));
      label.append(sv("title", null, `${c.id} ${fmtTime(c.time)}`));
      xAxis.append(label);
    }
    xAxis.append(sv("path", {class: "ticks", d: `M${M.l} ${M.t + ph}H${M.l + pw}` + ticks.join("")}));
    svg.append(xAxis);

    // The series: interval bars, lines, busy points hollow, one path of each a series.
    const area = sv("g", {class: "plot-area", "clip-path": `url(#${clipId})`});
    const cis = sv("g", {class: "cis"}), lines = sv("g", {class: "lines"}), marks = sv("g", {class: "marks"});
    const paths = new Map(), byId = new Map();
    const dots = kx >= 5;
    // Coordinates to a tenth of a pixel, each one's text made once a draw (100,000 points).
    const xText = new Array(model.xmax - model.xmin + 1), yText = new Array(H * 10 + 1);
    const XS = (i) => {
      const k = i - model.xmin;
      if (k >= 0 && k < xText.length && (k | 0) === k) return xText[k] || (xText[k] = String(r1(X(i))));
      return String(r1(X(i)));
    };
    const YS = (v) => { const k = Math.round(Y(v) * 10); return yText[k] || (yText[k] = String(k / 10)); };
    for (const s of vis) {
      const colour = PALETTE[s.slot % PALETTE.length];
      const {line, bars, busy, spots} = seriesPaths(s, X, XS, YS, dots);
      cis.append(sv("path", {class: "series-ci", "data-series": s.id, stroke: colour, d: bars}));
      const path = sv("path", {class: "series-line", "data-series": s.id, stroke: colour, d: line});
      lines.append(path);
      if (spots) marks.append(sv("path", {class: "series-dots", "data-series": s.id, stroke: colour, d: spots}));
      if (busy) marks.append(sv("path", {class: "series-busy", "data-series": s.id, stroke: colour, d: busy}));
      paths.set(s, path);
      byId.set(s.id, s);
    }
    area.append(cis, lines, marks);
    svg.append(area);

    // Change points: one marker a commit, between it and the commit before.
    const groups = changeGroups(vis);
    const markers = sv("g", {class: "changes"});
    // Labels go where they overlap no other, the largest changes first; one with no room is left
    // out (its line stays, its title holds the finding).
    const taken = LABEL_ROWS.map(() => []);
    const fits = (row, x0, x1) => taken[row].every(([a, b]) => x1 + 6 < a || x0 > b + 6);
    const weight = (g) => g.list.length * 10 + Math.max(...g.list.map((c) => (c.ratio > 0 ? Math.abs(Math.log(c.ratio)) : 0)));
    const placed = new Map();
    for (const g of Array.from(groups.values()).sort((a, b) => weight(b) - weight(a))) {
      const x = r1(X((g.after + g.prev) / 2));
      const rs = g.list.map((c) => c.ratio).filter(isFinite);
      const lo2 = Math.min(...rs), hi2 = Math.max(...rs);
      const ratio = !rs.length ? "" : lo2 === hi2 ? fmtRatio(lo2) : `${fmtRatio(lo2)}..${fmtRel(hi2)}`;
      const label = `${short(g.commit)} ${ratio}` + (g.list.length > 1 ? ` (${g.list.length})` : "");
      const w = label.length * 6.1;
      let spot = null;
      for (const right of [true, false]) {
        const x0 = right ? x + 3 : x - 3 - w, x1 = right ? x + 3 + w : x - 3;
        if (x0 < 2 || x1 > W - 2) continue;
        const row = LABEL_ROWS.findIndex((_, r) => fits(r, x0, x1));
        if (row >= 0) { spot = {row, right}; taken[row].push([x0, x1]); break; }
      }
      placed.set(g, {x, label, spot});
    }
    for (const g of Array.from(groups.values()).sort((a, b) => a.after - b.after)) {
      const {x, label, spot} = placed.get(g);
      const regs = g.list.filter((c) => c.direction === "regression").length;
      const dir = regs === g.list.length ? "regression" : regs === 0 ? "improvement" : "mixed";
      const m = sv("g", {class: "change-marker " + dir, "data-commit": g.commit, "data-after-index": g.after});
      m.append(sv("title", null, `${g.commit}: ${summaryText(g.list, g.list.length)}`));
      const y = spot ? LABEL_ROWS[spot.row] : LABEL_ROWS[LABEL_ROWS.length - 1];
      m.append(sv("line", {x1: x, x2: x, y1: y + 3, y2: M.t + ph}));
      if (spot) m.append(sv("text", {class: "change-label", x: spot.right ? x + 3 : x - 3, y, "text-anchor": spot.right ? "start" : "end"}, label));
      markers.append(m);
    }
    svg.append(markers);
    const dot = sv("circle", {class: "hover-dot", r: 4.5, cx: -100, cy: -100});
    svg.append(dot);

    chart.plot.replaceChildren(svg);
    chart.view = {svg, X, Y, x0, kx, vis, paths, byId, dot, M, pw, ph};
    chart.hot = null;

  }

  // ---- hovering -----------------------------------------------------------------------------
  function highlight(chart, s) {
    const v = chart.view;
    if (!v || chart.hot === s) return;
    if (chart.hot && v.paths.get(chart.hot)) v.paths.get(chart.hot).classList.remove("hot");
    chart.hot = s;
    if (s && v.paths.get(s)) v.paths.get(s).classList.add("hot");
    v.svg.classList.toggle("hovering", !!s);
  }
  function unhover(chart) {
    tooltip.hidden = true;
    if (chart.view) chart.view.dot.setAttribute("cx", -100);
    highlight(chart, null);
  }
  function hover(chart, e) {
    const v = chart.view;
    if (!v) return;
    const rect = v.svg.getBoundingClientRect();
    const mx = e.clientX - rect.left, my = e.clientY - rect.top;
    if (mx < v.M.l - HOVER_RADIUS || mx > v.M.l + v.pw + HOVER_RADIUS || my < v.M.t - HOVER_RADIUS || my > v.M.t + v.ph + HOVER_RADIUS) {
      unhover(chart);
      return;
    }
    const at = v.x0 + (mx - v.M.l) / v.kx, reach = HOVER_RADIUS / v.kx;
    let best = null, bi = -1, bd = HOVER_RADIUS * HOVER_RADIUS;
    for (const s of v.vis) {
      for (let i = Math.max(0, before(s.idx, s.n, at - reach) + 1); i < s.n && s.idx[i] <= at + reach; i++) {
        const dx = v.X(s.idx[i]) - mx, dy = v.Y(s.rel[i]) - my, d = dx * dx + dy * dy;
        if (d < bd) { bd = d; best = s; bi = i; }
      }
    }
    if (!best) { unhover(chart); return; }
    highlight(chart, best);
    v.dot.setAttribute("cx", r1(v.X(best.idx[bi])));
    v.dot.setAttribute("cy", r1(v.Y(best.rel[bi])));
    v.dot.setAttribute("stroke", PALETTE[best.slot % PALETTE.length]);
    showTooltip(best, bi, e.clientX, e.clientY);
  }
  function showTooltip(s, i, cx, cy) {
    const index = s.idx[i];
    const c = model.commitAt.get(index);
    const lines = [
      h("div", {class: "tt-config", text: s.config}),
      h("div", {class: "muted", text: s.stackLabel}),
      h("div", null, [h("code", {text: c ? c.id : "#" + index}), c && c.time ? " " + fmtTime(c.time) : ""]),
      h("div", {text: `median ${fmtMs(s.med[i])} ms${span(s.lo[i], s.hi[i], fmtMs)}`}),
      h("div", {text: `relative ${fmtRel(s.rel[i])} (first level ${fmtMs(s.ref)} ms)`}),
      h("div", {class: s.busy[i] ? "busy" : "", text: s.busy[i] ? "busy: yes, the machine was busy while measured" : "busy: no"}),
    ];
    for (const ch of s.changes) {
      if (ch.after === index) lines.push(h("div", {class: "tt-change " + ch.direction, text: `${ch.direction} here: ${fmtRatio(ch.ratio)}${span(ch.ratioLow, ch.ratioHigh, fmtRel)}, p ${fmtP(ch.p)}`}));
    }
    tooltip.replaceChildren(...lines);
    tooltip.hidden = false;
    const w = tooltip.offsetWidth, hh = tooltip.offsetHeight;
    let x = cx + 14, y = cy + 14;
    if (x + w > window.innerWidth - 4) x = Math.max(4, cx - w - 14);
    if (y + hh > window.innerHeight - 4) y = Math.max(4, cy - hh - 14);
    tooltip.style.left = x + "px";
    tooltip.style.top = y + "px";
  }

  // ---- applying the filters -----------------------------------------------------------------
  function chartWidth() { return chartsBox.clientWidth || 1200; }
  function apply(force) {
    matcher = makeMatcher(state.config);
    errorBox.hidden = !matcher.error;
    errorBox.textContent = matcher.error;
    configInput.classList.toggle("bad", !!matcher.error);
    configInput.setAttribute("aria-invalid", matcher.error ? "true" : "false");
    const width = chartWidth();
    let shownSeries = 0, shownCharts = 0;
    for (const chart of charts) {
      const vis = chart.list.filter(seriesShown);
      shownSeries += vis.length;
      chart.section.hidden = vis.length === 0;
      if (!vis.length) continue;
      shownCharts++;
      const members = vis.map((s) => s.slot).join(",");
      if (force || members !== chart.members) { drawLegend(chart, vis); chart.members = members; }
      const key = width + "|" + members;
      if (force || key !== chart.key) { chart.pending = {vis, width}; chart.key = key; }
    }
    drawPending();
    let shownChanges = 0, shownFindings = 0;
    for (const f of findingViews) {
      const list = [];
      for (const r of f.rows) {
        const yes = changeShown(r.change);
        r.row.hidden = !yes;
        if (yes) list.push(r.change);
      }
      f.body.hidden = list.length === 0;
      if (list.length) { shownFindings++; shownChanges += list.length; }
      const regs = list.filter((c) => c.direction === "regression").length;
      f.headRow.className = "finding " + (regs === list.length ? "regression" : regs === 0 ? "improvement" : "mixed");
      f.summary.textContent = summaryText(list, f.rows.length);
    }
    if (findingViews.length) {
      document.getElementById("no-change-match").hidden = shownChanges > 0;
      changesNote.textContent = shownChanges === model.changes.length
        ? `${plural(model.changes.length, "change")} at ${plural(model.findings.length, "commit")}, newest first`
        : `${fmtCount(shownChanges)} of ${plural(model.changes.length, "change")} at ${fmtCount(shownFindings)} of ${plural(model.findings.length, "commit")}, newest first`;
    }
    nothing.hidden = !(model.series.length > 0 && shownSeries === 0);
    countBox.textContent = `${fmtCount(shownSeries)} of ${plural(model.series.length, "series", "series")} in ${fmtCount(shownCharts)} of ${plural(charts.length, "chart")}`;
    clearButton.disabled = !state.technique && !state.stack && !state.config;
  }

  // The plots are drawn a few at a time, the ones nearest the window first, so that the page
  // shows and answers while 100,000 points are drawn.
  let pendingTimer = 0, drawnOnce = false;
  function drawPending() {
    clearTimeout(pendingTimer);
    pendingTimer = 0;
    const todo = charts.filter((c) => c.pending && !c.section.hidden);
    if (todo.length) {
      const view = window.innerHeight;
      const far = (c) => { const r = c.section.getBoundingClientRect(); return r.bottom < 0 ? -r.bottom : r.top > view ? r.top - view : 0; };
      const order = todo.map((c) => [far(c), c]).sort((a, b) => a[0] - b[0]);
      const began = performance.now();
      for (const [, c] of order) {
        const p = c.pending;
        c.pending = null;
        unhover(c);
        drawChart(c, p.vis, p.width);
        if (performance.now() - began > DRAW_SLICE_MS) break;
      }
    }
    const more = charts.some((c) => c.pending && !c.section.hidden);
    if (more) pendingTimer = setTimeout(drawPending, 0);
    if (more !== app.hasAttribute("data-drawing")) app.toggleAttribute("data-drawing", more);
    if (!more && !drawnOnce) {
      drawnOnce = true;
      app.setAttribute("data-draw-ms", (performance.now() - started).toFixed(1));
      app.setAttribute("data-ready", "");
    }
  }

  // ---- the state in location.hash ------------------------------------------------------------
  function hashText() {
    const parts = [];
    for (const k of ["technique", "stack", "config"]) if (state[k]) parts.push(k + "=" + encodeURIComponent(state[k]));
    return parts.join("&");
  }
  function readHash() {
    const text = location.hash.replace(/^#/, "");
    const out = {technique: "", stack: "", config: "", target: ""};
    if (text.startsWith("chart-")) { out.target = text; return out; }
    for (const part of text.split("&")) {
      const eq = part.indexOf("=");
      if (eq < 0) continue;
      let value = part.slice(eq + 1);
      try { value = decodeURIComponent(value.replace(/\+/g, "%20")); } catch (e) { /* left as written */ }
      const key = part.slice(0, eq);
      if (key in out) out[key] = value;
    }
    return out;
  }
  function writeHash() {
    const text = hashText();
    if (location.hash.replace(/^#/, "") === text) return;
    const url = location.href.replace(/#.*$/, "") + (text ? "#" + text : "");
    try { history.replaceState(null, "", url); } catch (e) { location.replace(text ? "#" + text : "#"); }
  }
  function setControls() {
    techniqueSelect.value = model.byTechnique.has(state.technique) ? state.technique : "";
    state.technique = techniqueSelect.value;
    stackSelect.value = model.stackLabel.has(state.stack) ? state.stack : "";
    state.stack = stackSelect.value;
    if (configInput.value !== state.config) configInput.value = state.config;
  }
  function fromHash() {
    const want = readHash();
    if (want.target) { goTo(want.target.slice(6), false); return; }
    if (want.technique === state.technique && want.stack === state.stack && want.config === state.config) return;
    state.technique = want.technique; state.stack = want.stack; state.config = want.config;
    setControls();
    apply(false);
    writeHash();
  }
  function goTo(technique, keepFilters) {
    const chart = charts.find((c) => c.technique === technique);
    if (!chart) return;
    if (chart.section.hidden || !keepFilters) {
      if (chart.section.hidden) { state.technique = technique; state.stack = ""; state.config = ""; setControls(); apply(false); }
      writeHash();
    }
    for (const c of charts) c.section.classList.toggle("targeted", c === chart);
    chart.section.scrollIntoView({block: "start"});
    chart.section.focus({preventScroll: true});
  }

  techniqueSelect.addEventListener("change", () => { state.technique = techniqueSelect.value; apply(false); writeHash(); });
  stackSelect.addEventListener("change", () => { state.stack = stackSelect.value; apply(false); writeHash(); });
  let typing = 0;
  configInput.addEventListener("input", () => {
    clearTimeout(typing);
    typing = setTimeout(() => { state.config = configInput.value; apply(false); writeHash(); }, model.points > 20000 ? 120 : 30);
  });
  clearButton.addEventListener("click", () => {
    clearTimeout(typing);
    state.technique = ""; state.stack = ""; state.config = "";
    setControls(); apply(false); writeHash();
  });
  // A link to a chart scrolls to it and keeps the filters in the address (they own the hash).
  document.addEventListener("click", (e) => {
    const a = e.target.closest && e.target.closest('a[href^="#chart-"]');
    if (!a || e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey) return;
    e.preventDefault();
    goTo(a.getAttribute("href").slice(7), true);
  });
  window.addEventListener("hashchange", fromHash);
  let resizing = 0, lastWidth = chartWidth();
  window.addEventListener("resize", () => {
    clearTimeout(resizing);
    resizing = setTimeout(() => { if (chartWidth() !== lastWidth) { lastWidth = chartWidth(); apply(false); } }, 150);
  });
  document.addEventListener("keydown", (e) => {
    if (e.key === "Escape") for (const c of charts) unhover(c);
  });

  const first = readHash();
  state.technique = first.technique; state.stack = first.stack; state.config = first.config;
  setControls();
  apply(true);
  if (!first.target) writeHash();
  else goTo(first.target.slice(6), true);
})();
