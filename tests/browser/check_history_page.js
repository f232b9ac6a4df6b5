// The history page (texbench history page) in a real browser (Debian's chromium, headless,
// driven by puppeteer-core): opened from disk at 1400x1000, every request that leaves the disk
// refused. Every failed check is printed; the exit code is the number of failures (capped at
// 100), 2 for bad arguments.
//
// node check_history_page.js --page FILE --series N --changes N --commit ID --technique T
//                            [--screenshots DIR] [--chromium PATH]
//
// --series: the series the page draws (one path.series-line each); --changes: its change rows;
// --commit: a commit with a finding (needed when --changes is not 0); --technique: a technique
// with a change at that commit (needed when --series is not 0).
//
// It checks: no console error, exception or network request; the heading and the facts; exactly
// N series lines (path.series-line[data-series]) and no element a point; N change rows
// (tr.change-row, every finding opened) with the finding for ID (tr.finding[data-commit]),
// newest first; T's chart (section.chart#chart-T[data-technique]) labels a change marker with
// ID's first 8 characters (g.change-marker text.change-label: the page leaves out labels it has
// no room for, the largest changes labelled first); a hovered point's tooltip (#tooltip) names
// its config; the technique select (#filter-technique) leaves T's chart alone and writes the
// address; a config (#filter-config) matching nothing hides every chart and says so (#nothing);
// "/(" shows an error (#filter-error) and throws nothing; a regex narrows to T; a change row's
// link lands on its chart; opened at #technique=T the page starts filtered.
// Screenshots: DIR/history.png (the first screen), DIR/history-filtered.png (#technique=T).
"use strict";
const path = require("path");
const puppeteer = require("puppeteer-core");
const {openFromDisk} = require("./open_page");

const KEYS = ["page", "series", "changes", "commit", "technique", "screenshots", "chromium"];

function usage(why) {
  console.error(`check_history_page: ${why}; see the comment at the top of check_history_page.js`);
  process.exit(2);
}

function parseArgs(argv) {
  const out = {chromium: "/usr/bin/chromium"};
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, "");
    if (!KEYS.includes(key) || i + 1 >= argv.length) usage(`bad argument '${argv[i]}'`);
    out[key] = argv[i + 1];
  }
  if (!out.page) usage("give --page FILE");
  for (const k of ["series", "changes"]) {
    if (!/^\d+$/.test(out[k] || "")) usage(`give --${k} N`);
    out[k] = Number(out[k]);
  }
  if (out.changes > 0 && !out.commit) usage("--changes is not 0: give --commit ID");
  if (out.series > 0 && !out.technique) usage("--series is not 0: give --technique T");
  return out;
}

const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
}

// The page opened from disk (a fragment after it when given), every request that leaves the
// disk refused and recorded, every console error and uncaught exception recorded; it returns
// once the page says it is drawn.
async function open(browser, file, fragment) {
  const began = Date.now();
  const {page, seen} = await openFromDisk(browser, file, fragment);
  let ready = true;
  try {
    await page.waitForSelector("#app[data-ready]", {timeout: 10000});
  } catch (e) {
    ready = false;
  }
  seen.loadMs = Date.now() - began;
  seen.ready = ready;
  return {page, seen};
}

function quiet(name, seen) {
  check(seen.errors.length === 0, `${name}: no console error or exception (${seen.errors.join(" | ")})`);
  check(seen.network.length === 0, `${name}: no network request (${seen.network.join(" ")})`);
  check(seen.failed.length === 0, `${name}: every file it asks for loads (${seen.failed.join(" ")})`);
}

// The sections the reader sees, by technique.
function visibleCharts(page) {
  return page.$$eval("section.chart", (ss) => ss.filter((s) => !s.hidden && s.getClientRects().length > 0)
    .map((s) => s.getAttribute("data-technique")));
}

// The config filter set as a reader types it; resolves once the page has taken it.
async function typeConfig(page, text) {
  await page.$eval("#filter-config", (el, t) => {
    el.value = t;
    el.dispatchEvent(new Event("input", {bubbles: true}));
  }, text).catch(() => {});
  await page.waitForFunction((t) => {
    const h = location.hash;
    return t === "" ? !/config=/.test(h) : h.includes("config=" + encodeURIComponent(t));
  }, {timeout: 5000}, text).catch(() => {});
}

// Once the plots a filter change asked for are drawn (the page draws them a few at a time).
function drawn(page) {
  return page.waitForFunction(() => !document.getElementById("app").hasAttribute("data-drawing"), {timeout: 10000}).catch(() => {});
}

// Every finding opened, so that each change row is on show.
async function expandAll(page) {
  await page.$$eval("#changes-table tbody.collapsed tr.finding button.toggle", (bs) => bs.forEach((b) => b.click()));
}

function shownRows(page) {
  return page.$$eval("#changes-table tr.change-row", (trs) => trs.filter((tr) => tr.getClientRects().length > 0)
    .map((tr) => ({technique: tr.getAttribute("data-technique"), commit: tr.getAttribute("data-commit"), series: tr.getAttribute("data-series")})));
}

async function mainPage(browser, args) {
  const name = "history page";
  const {page, seen} = await open(browser, args.page);
  check(seen.ready, `${name}: drawn (#app[data-ready]) within 10 s`);
  const drawMs = await page.$eval("#app", (a) => Number(a.getAttribute("data-draw-ms") || NaN)).catch(() => NaN);
  console.log(`info ${name}: opened and drawn in ${seen.loadMs} ms; the script drew it in ${drawMs} ms`);
  check(drawMs >= 0 && drawMs < 2000, `${name}: the script draws it in under 2 s (${drawMs} ms)`);
  const head = await page.evaluate(() => ({
    h1: (document.querySelector("h1") || {}).textContent || "", title: document.title,
    facts: (document.querySelector(".facts") || {}).textContent || "",
  }));
  check(head.h1.startsWith("texbench history") && head.title.startsWith("texbench history"),
        `${name}: the heading says texbench history ('${head.h1}')`);
  for (const word of ["Commits", "Series", "Points", "Stacks", "Analysis", "busy"])
    check(head.facts.includes(word), `${name}: the facts say ${word}`);
  const scroll = await page.evaluate(() => document.scrollingElement.scrollWidth);
  check(scroll <= 1400, `${name}: no horizontal scrolling at 1400 px (page ${scroll} px wide)`);

  // The lines: one path a series, each named by its series.
  const lines = await page.$$eval("section.chart:not([hidden]) path.series-line", (ps) => ps.map((p) => p.getAttribute("data-series")));
  check(lines.length === args.series && new Set(lines).size === args.series,
        `${name}: ${lines.length} series lines (${new Set(lines).size} series) drawn, the history has ${args.series}`);
  const perPoint = await page.$$eval("svg.trend circle:not(.hover-dot), svg.trend rect:not(clipPath rect)", (es) => es.length);
  check(perPoint === 0, `${name}: no element a point (${perPoint} circles and rects)`);

  // The change list.
  if (args.changes === 0) {
    const none = await page.$eval("#changes ~ .changes-box", (b) => b.textContent).catch(() => "");
    check(none.includes("No change points found"), `${name}: the change list says there are none ('${none.trim()}')`);
  } else {
    await expandAll(page);
    const rows = await shownRows(page);
    check(rows.length === args.changes, `${name}: ${rows.length} change rows shown, the history has ${args.changes}`);
    const finding = await page.$$eval(`#changes-table tr.finding`, (trs, id) => {
      const tr = trs.find((t) => t.getAttribute("data-commit") === id);
      return tr ? {text: tr.textContent, shown: tr.getClientRects().length > 0, cls: tr.className, colour: getComputedStyle(tr.cells[0]).backgroundColor} : null;
    }, args.commit);
    check(finding && finding.shown && finding.text.includes(args.commit) && /series (slower|faster)/.test(finding.text),
          `${name}: the finding for ${args.commit} is listed ('${finding ? finding.text.trim().slice(0, 90) : "none"}')`);
    check(finding && /regression|improvement|mixed/.test(finding.cls) && finding.colour !== "rgba(0, 0, 0, 0)",
          `${name}: the finding is coloured by its direction (${finding ? finding.cls + " " + finding.colour : ""})`);
    const order = await page.$$eval("#changes-table tr.finding", (trs) => trs.map((t) => t.getAttribute("data-commit")));
    const indices = await page.evaluate((ids) => {
      const d = JSON.parse(document.getElementById("history-data").textContent);
      const at = new Map(d.commits.map((c) => [c.id, c.index]));
      return ids.map((id) => at.get(id));
    }, order);
    check(indices.every((v, i) => i === 0 || v <= indices[i - 1]), `${name}: the findings are newest first (${indices.join(" ")})`);
  }

  if (args.series > 0) {
    const T = args.technique;
    const sel = `section.chart[data-technique=${JSON.stringify(T)}]`;
    const allCharts = await visibleCharts(page);
    const chartId = await page.$eval(sel, (s) => s.id).catch(() => null);
    check(chartId === "chart-" + T, `${name}: technique ${T} has its chart, #chart-${T} (${chartId})`);
    if (args.commit) {
      const labels = await page.$$eval(`${sel} g.change-marker`, (gs) => gs.map((g) => {
        const label = g.querySelector("text.change-label");
        return {commit: g.getAttribute("data-commit"), text: label ? label.textContent : "", line: !!g.querySelector("line")};
      }));
      const mine = labels.find((l) => l.text.includes(args.commit.slice(0, 8)));
      check(!!mine && mine.line, `${name}: ${T}'s chart marks the change at ${args.commit.slice(0, 8)} (${labels.map((l) => l.text).filter(Boolean).join("; ") || "no label"})`);
    }

    // Hovering a point names its config.
    const configs = await page.evaluate(() => JSON.parse(document.getElementById("history-data").textContent).series
      .filter((s) => s && typeof s.config === "string" && s.config !== "").map((s) => s.config));
    const spot = await page.$$eval(`${sel} path.series-line`, (ps) => {
      const p = ps.find((q) => /^M\s*[-\d.]+[ ,][-\d.]+/.test(q.getAttribute("d") || ""));
      if (!p) return null;
      const m = /^M\s*([-\d.]+)[ ,]([-\d.]+)/.exec(p.getAttribute("d"));
      p.scrollIntoView({block: "center"});
      const r = p.ownerSVGElement.getBoundingClientRect();
      return {x: r.left + Number(m[1]), y: r.top + Number(m[2])};
    });
    if (spot) {
      await page.mouse.move(spot.x + 1, spot.y + 1);
      await page.waitForFunction(() => { const t = document.getElementById("tooltip"); return t && !t.hidden; }, {timeout: 2000}).catch(() => {});
    }
    const tip = await page.$eval("#tooltip", (t) => (t.hidden ? "" : t.textContent)).catch(() => "");
    check(tip !== "" && configs.some((c) => tip.includes(c)) && /ms/.test(tip) && /busy/.test(tip),
          `${name}: hovering a point shows a tooltip naming its config ('${tip.slice(0, 100)}')`);
    await page.mouse.move(1, 1);
    const gone = await page.$eval("#tooltip", (t) => t.hidden).catch(() => false);
    check(gone, `${name}: the tooltip goes when the mouse leaves`);

    // The technique filter.
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.select("#filter-technique", T).catch(() => {});
    const only = await visibleCharts(page);
    check(only.length === 1 && only[0] === T, `${name}: filtering by ${T} leaves only its chart (${only.join(", ")})`);
    const hash = await page.evaluate(() => location.hash);
    check(hash.includes("technique=" + encodeURIComponent(T)), `${name}: the filter is kept in the address (${hash})`);
    if (args.changes > 0) {
      const rows = await shownRows(page);
      check(rows.every((r) => r.technique === T), `${name}: the change list holds only ${T}'s rows (${rows.length})`);
    }
    await page.select("#filter-technique", "").catch(() => {});
    await drawn(page);
    const back = await visibleCharts(page);
    const again = await page.$$eval("section.chart:not([hidden]) path.series-line", (ps) => ps.length);
    check(back.length === allCharts.length && again === args.series,
          `${name}: 'All' brings the ${allCharts.length} charts and ${args.series} lines back (${back.length}, ${again})`);

    // A config that matches nothing hides every chart and says so.
    await typeConfig(page, "no-such-config-zq");
    const empty = await page.evaluate(() => ({
      charts: Array.from(document.querySelectorAll("section.chart")).filter((s) => s.getClientRects().length > 0).length,
      note: (() => { const n = document.getElementById("nothing"); return n && n.getClientRects().length > 0 ? n.textContent : ""; })(),
    }));
    check(empty.charts === 0 && /match/i.test(empty.note), `${name}: a config matching nothing hides every chart (${empty.charts} shown) and says so ('${empty.note}')`);
    if (args.changes > 0) check((await shownRows(page)).length === 0, `${name}: ... and every change row`);

    // A bad regular expression: an error beside the box, no exception.
    const before = seen.errors.length;
    await typeConfig(page, "/(");
    const error = await page.$eval("#filter-error", (e) => (e.hidden || e.getClientRects().length === 0 ? "" : e.textContent)).catch(() => "");
    check(error !== "" && seen.errors.length === before, `${name}: '/(' shows an error ('${error}') and throws nothing`);
    const regex = "/^" + T.replace(/[.*+?^${}()|[\]\\]/g, "\\$&") + "(:|$)";
    await typeConfig(page, regex);
    const byRegex = await visibleCharts(page);
    check(byRegex.length === 1 && byRegex[0] === T, `${name}: the regex ${regex} leaves ${T}'s chart (${byRegex.join(", ")})`);
    await typeConfig(page, "");

    // A change row's link goes to its chart.
    if (args.changes > 0) {
      await expandAll(page);
      const link = `#changes-table tr.change-row[data-commit=${JSON.stringify(args.commit)}] a[href^="#chart-"]`;
      const target = await page.$eval(link, (a) => a.getAttribute("href")).catch(() => "");
      if (target) {
        await page.click(link);
        await new Promise((r) => setTimeout(r, 100));
      }
      const landed = await page.evaluate((id) => {
        const s = document.getElementById(id);
        if (!s) return null;
        const top = s.getBoundingClientRect().top;
        // At the top of the window, or as near as the page's end lets it come, its chart on screen.
        const end = window.scrollY + window.innerHeight >= document.scrollingElement.scrollHeight - 2;
        return {top, shown: !s.hidden, near: top >= -2 && (top < 200 || (end && top < window.innerHeight - 300)),
                targeted: s.classList.contains("targeted") || location.hash === "#" + id};
      }, target.slice(1));
      check(!!landed && landed.shown && landed.targeted && landed.near,
            `${name}: a change row's link (${target}) scrolls to its chart (top ${landed ? Math.round(landed.top) : "?"} px)`);
    }
  }
  if (args.screenshots) {
    await page.goto("file://" + path.resolve(args.page), {waitUntil: "load"});
    await page.waitForSelector("#app[data-ready]", {timeout: 10000}).catch(() => {});
    await page.screenshot({path: path.join(args.screenshots, "history.png")});
  }
  quiet(name, seen);
  await page.close();
}

// Opened with a filter in its address, the page starts filtered.
async function linkedPage(browser, args) {
  const T = args.technique;
  const name = `history page #technique=${T}`;
  const {page, seen} = await open(browser, args.page, "#technique=" + encodeURIComponent(T));
  const shown = await visibleCharts(page);
  const value = await page.$eval("#filter-technique", (s) => s.value).catch(() => null);
  check(shown.length === 1 && shown[0] === T && value === T, `${name}: starts with only ${T}'s chart, the select on it (${shown.join(", ")}; '${value}')`);
  const lines = await page.$$eval("section.chart:not([hidden]) path.series-line", (ps) => ps.length);
  const want = await page.evaluate((t) => JSON.parse(document.getElementById("history-data").textContent).series
    .filter((s) => s && typeof s === "object" && (s.technique || String(s.config || "").split(":")[0]) === t).length, T);
  check(lines === want, `${name}: draws ${T}'s ${want} series (${lines})`);
  if (args.screenshots) await page.screenshot({path: path.join(args.screenshots, "history-filtered.png")});
  quiet(name, seen);
  await page.close();
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const browser = await puppeteer.launch({
    executablePath: args.chromium,
    headless: true,
    // Root in CI has no user namespace for the sandbox; the page is our own file.
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  try {
    await mainPage(browser, args);
    if (args.series > 0) await linkedPage(browser, args);
  } finally {
    await browser.close();
  }
  console.log(failures.length ? `${failures.length} checks failed` : "every check passed");
  process.exit(Math.min(failures.length, 100));
}

main().catch((e) => {
  console.error(`check_history_page: ${e.message.split("\n")[0]}`);
  process.exit(101);
});
