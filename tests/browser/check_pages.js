// The report pages in a real browser (Debian's chromium, headless, driven by puppeteer-core):
// opened from disk as a reader opens them, at 1400x1000. Every failed check is printed; the
// exit code is the number of failures (capped at 100), 2 for bad arguments.
//
// node check_pages.js --run RUN_PAGE --rows N [--compare COMPARE_PAGE --order NAME,NAME,...]
//                     [--screenshots DIR] [--chromium PATH]
"use strict";
const fs = require("fs");
const path = require("path");
const puppeteer = require("puppeteer-core");
const {openFromDisk} = require("./open_page");

function parseArgs(argv) {
  const out = {chromium: "/usr/bin/chromium"};
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, "");
    if (!["run", "rows", "compare", "order", "screenshots", "chromium"].includes(key) || i + 1 >= argv.length) {
      console.error(`check_pages: bad argument '${argv[i]}'; see the comment at the top of check_pages.js`);
      process.exit(2);
    }
    out[key] = argv[i + 1];
  }
  if (!out.run || !out.rows) {
    console.error("check_pages: give --run RUN_PAGE and --rows N");
    process.exit(2);
  }
  return out;
}

const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
}

// A page opened from disk (open_page.js).
async function open(browser, file) {
  return openFromDisk(browser, file);
}

async function common(name, page, seen) {
  check(seen.errors.length === 0, `${name}: no console error (${seen.errors.join(" | ")})`);
  check(seen.network.length === 0, `${name}: no network request (${seen.network.join(" ")})`);
  check(seen.failed.length === 0, `${name}: every file it asks for loads (${seen.failed.join(" ")})`);
  const images = await page.$$eval("img", (imgs) => imgs.map((i) => ({src: i.getAttribute("src"), ok: i.complete && i.naturalWidth > 0})));
  check(images.length > 0 && images.every((i) => i.ok),
        `${name}: every image loads (${images.filter((i) => !i.ok).map((i) => i.src).join(" ") || images.length + " images"})`);
  const scroll = await page.evaluate(() => document.scrollingElement.scrollWidth);
  check(scroll <= 1400, `${name}: no horizontal scrolling at 1400 px (page ${scroll} px wide)`);
}

// The rows of #results as the reader sees them: visible data rows, each cell's sort key.
function visibleRows(page) {
  return page.$$eval("#results tbody tr:not(.group-head)", (rows) => rows.filter((r) => !r.hidden).map((r) => ({
    id: r.id,
    name: r.cells[0].textContent.trim(),
    keys: Array.from(r.cells).map((c) => (c.hasAttribute("data-sort") ? c.getAttribute("data-sort") : c.textContent.trim())),
  })));
}

// Independent of the page's comparator: numbers by value, text by the browser's collation,
// empty cells last in either direction.
function ordered(keys, numeric, up) {
  const filled = keys.filter((k) => k !== "");
  const firstEmpty = keys.indexOf("");
  if (firstEmpty >= 0 && keys.slice(firstEmpty).some((k) => k !== "")) return false;
  for (let i = 1; i < filled.length; i++) {
    const a = filled[i - 1], b = filled[i];
    const c = numeric ? parseFloat(a) - parseFloat(b) : a.localeCompare(b);
    if (numeric && (isNaN(parseFloat(a)) || isNaN(parseFloat(b)))) return false;
    if (up ? c > 0 : c < 0) return false;
  }
  return true;
}

async function sorting(name, page) {
  const toggle = await page.$('[data-controls="results"] input[type=checkbox]');
  if (toggle) await toggle.click();  // the extra columns too
  const headers = await page.$$eval("#results thead th", (ths) => ths.map((th) => ({text: th.textContent.trim(), type: th.getAttribute("data-type")})));
  const wrong = [];
  for (let col = 0; col < headers.length; col++) {
    for (const up of [true, false]) {
      await page.click(`#results thead th:nth-child(${col + 1})`);
      const state = await page.$eval(`#results thead th:nth-child(${col + 1})`, (th) => th.getAttribute("aria-sort"));
      const keys = (await visibleRows(page)).map((r) => r.keys[col]);
      if (state !== (up ? "ascending" : "descending") || !ordered(keys, headers[col].type === "num", up))
        wrong.push(`${headers[col].text} ${up ? "up" : "down"}`);
    }
  }
  check(wrong.length === 0, `${name}: each of ${headers.length} columns sorts both ways, its state shown (${wrong.join(", ")})`);
  if (toggle) await toggle.click();
  // The keyboard: a header reached with Tab sorts with Enter.
  await page.focus("#results thead th:nth-child(1)");
  await page.keyboard.press("Enter");
  const byKey = await page.$eval("#results thead th:nth-child(1)", (th) => th.getAttribute("aria-sort"));
  const focusable = await page.$eval("#results thead th:nth-child(1)", (th) => th.tabIndex === 0);
  check(focusable && byKey === "ascending", `${name}: headers are reached by keyboard and sort with Enter`);
}

async function filtering(name, page, total, term, expectFn) {
  await page.$eval('[data-controls="results"] input[type=search]', (el, t) => {
    el.value = t;
    el.dispatchEvent(new Event("input"));
  }, term);
  const rows = await visibleRows(page);
  check(rows.length > 0 && rows.length < total && rows.every(expectFn),
        `${name}: filter '${term}' narrows ${total} rows to ${rows.length} that match`);
  const count = await page.$eval('[data-controls="results"] .count', (el) => el.textContent);
  check(count.startsWith(`${rows.length} of ${total}`), `${name}: the count says '${count}'`);
  await page.$eval('[data-controls="results"] input[type=search]', (el) => {
    el.value = "";
    el.dispatchEvent(new Event("input"));
  });
}

async function runPage(browser, args) {
  const {page, seen} = await open(browser, args.run);
  const name = "run page";
  await common(name, page, seen);
  const total = Number(args.rows);
  const rows = await visibleRows(page);
  check(rows.length === total, `${name}: ${rows.length} rows, results.csv has ${total}`);
  // The first screen: what was measured on what, and what came out.
  const fold = await page.evaluate(() => {
    const bottom = (sel) => { const e = document.querySelector(sel); return e ? e.getBoundingClientRect().bottom : 1e9; };
    const facts = document.querySelector(".facts");
    return {facts: bottom(".facts"), costs: bottom("#costs + table"), forms: bottom("#forms"), text: facts ? facts.textContent : ""};
  });
  check(fold.facts < 1000 && fold.costs < 1000 && fold.forms < 1000,
        `${name}: the facts, the technique costs and the loop forms are on the first screen (bottoms ${Math.round(fold.facts)}, ${Math.round(fold.costs)}, ${Math.round(fold.forms)})`);
  for (const word of ["Renderer", "Clock", "Size", "Suite", "Date", "texbench", "Load"])
    check(fold.text.includes(word), `${name}: the first screen says ${word}`);
  // The first columns fit the table's own width at 1400 px: no scrolling to see them.
  const fit = await page.$eval("#results", (t) => ({table: t.scrollWidth, wrap: t.parentElement.clientWidth}));
  check(fit.table <= fit.wrap, `${name}: the results' first columns fit (${fit.table} px in ${fit.wrap} px)`);
  const sticky = await page.$eval("#results thead th", (th) => getComputedStyle(th).position);
  check(sticky === "sticky", `${name}: the header is sticky`);
  await sorting(name, page);
  await filtering(name, page, total, "pom", (r) => r.name.toLowerCase().includes("pom"));
  await filtering(name, page, total, "technique:relief", (r) => r.name.startsWith("relief:"));
  // Grouping by technique: one heading a technique, every row under its own.
  await page.select('[data-controls="results"] select', "technique");
  const groups = await page.$$eval("#results tbody tr", (trs) => {
    let head = null, ok = true;
    const heads = [];
    for (const tr of trs) {
      if (tr.classList.contains("group-head")) { head = tr.textContent.split(" ")[1]; heads.push(head); continue; }
      if (tr.getAttribute("data-f-technique") !== head) ok = false;
    }
    return {ok, heads};
  });
  const techniques = new Set(rows.map((r) => r.name.split(":")[0]));
  check(groups.ok && groups.heads.length === techniques.size,
        `${name}: grouped by technique, ${groups.heads.length} groups for ${techniques.size} techniques`);
  await page.select('[data-controls="results"] select', "");
  // A chart links to its rows: the filter then holds exactly the configs it drew.
  const links = await page.$$eval(".plot-links a[href^='#filter=chart:']", (as) => as.map((a) => a.getAttribute("href")));
  check(links.length > 0, `${name}: ${links.length} charts link to their rows`);
  if (links.length) {
    await page.click(`a[href="${links[0]}"]`);
    await page.waitForFunction(() => document.querySelector('[data-controls="results"] input[type=search]').value !== "");
    const shown = await visibleRows(page);
    const chart = links[0].split(":")[1];
    const members = await page.$$eval(`#results tbody tr[data-f-chart~="${chart}"]`, (trs) => trs.length);
    check(shown.length === members && shown.length > 0, `${name}: '${chart}' shows its ${members} rows`);
  }
  // A row link from the costs table lands on a visible row.
  const rowLink = await page.$eval("#costs + table a", (a) => a.getAttribute("href"));
  await page.click(`#costs + table a[href="${rowLink}"]`);
  const target = await page.$eval(rowLink, (tr) => !tr.hidden && location.hash === "#" + tr.id);
  check(target, `${name}: the costs table links to its row (${rowLink})`);
  if (args.screenshots) {
    await page.goto("file://" + path.resolve(args.run), {waitUntil: "load"});
    await page.screenshot({path: path.join(args.screenshots, "report-run.png")});
  }
  await page.close();
}

async function comparePage(browser, args) {
  const {page, seen} = await open(browser, args.compare);
  const name = "two-run page";
  await common(name, page, seen);
  const verdict = await page.evaluate(() => {
    const box = document.querySelector(".alert, .ok");
    return box ? box.getBoundingClientRect().bottom : 1e9;
  });
  check(verdict < 1000, `${name}: the gate's answer is on the first screen (bottom ${Math.round(verdict)} px)`);
  const rows = await page.$$eval("#results tbody tr", (trs) => trs.map((tr) => ({
    name: tr.cells[0].textContent.trim(), cls: tr.className, verdict: tr.cells[1].textContent.trim(),
    why: tr.cells[6].textContent.trim(), colour: getComputedStyle(tr.cells[1]).backgroundColor,
  })));
  const order = args.order.split("\n");
  check(JSON.stringify(rows.map((r) => r.name)) === JSON.stringify(order),
        `${name}: the table is in texbench compare's order (the chart's)`);
  check(rows.every((r) => r.cls === r.verdict), `${name}: every row carries its verdict`);
  const plain = rows.filter((r) => r.colour === "rgba(0, 0, 0, 0)" || r.colour === "rgb(255, 255, 255)");
  check(plain.length === 0, `${name}: every verdict is coloured (${plain.map((r) => r.verdict).join(", ")})`);
  const unexplained = rows.filter((r) => r.why === "");
  check(unexplained.length === 0, `${name}: every verdict is explained (${unexplained.map((r) => r.name).join(", ")})`);
  await filtering(name, page, rows.length, "verdict:" + rows[0].verdict, (r) => true);
  if (args.screenshots) {
    await page.screenshot({path: path.join(args.screenshots, "report-compare.png")});
  }
  await page.close();
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (args.compare && args.order === undefined) {
    console.error("check_pages: --compare needs --order (texbench compare's config names, one a line)");
    process.exit(2);
  }
  if (args.order && fs.existsSync(args.order)) args.order = fs.readFileSync(args.order, "utf8").trim();
  const browser = await puppeteer.launch({
    executablePath: args.chromium,
    headless: true,
    // Root in CI has no user namespace for the sandbox; the pages are our own files.
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--allow-file-access-from-files"],
  });
  try {
    await runPage(browser, args);
    if (args.compare) await comparePage(browser, args);
  } finally {
    await browser.close();
  }
  console.log(failures.length ? `${failures.length} checks failed` : "every check passed");
  process.exit(Math.min(failures.length, 100));
}

main().catch((e) => {
  console.error(`check_pages: ${e.message.split("\n")[0]}`);
  process.exit(101);
});
