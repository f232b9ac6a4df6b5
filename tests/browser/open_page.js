// What both browser checks share: a page opened from disk as a reader opens it, at 1400x1000,
// every request that leaves the disk refused and recorded, every console error, uncaught
// exception and file that fails to load recorded in `seen`.
"use strict";
const path = require("path");

async function openFromDisk(browser, file, fragment) {
  const page = await browser.newPage();
  await page.setViewport({width: 1400, height: 1000});
  const seen = {errors: [], network: [], failed: []};
  page.on("console", (m) => { if (m.type() === "error") seen.errors.push(m.text()); });
  page.on("pageerror", (e) => seen.errors.push(String(e)));
  page.on("requestfailed", (r) => { if (r.url().startsWith("file:")) seen.failed.push(r.url()); });
  await page.setRequestInterception(true);
  page.on("request", (r) => {
    if (r.url().startsWith("file:") || r.url().startsWith("data:")) return r.continue();
    seen.network.push(r.url());
    return r.abort();
  });
  await page.goto("file://" + path.resolve(file) + (fragment || ""), {waitUntil: "load"});
  return {page, seen};
}

module.exports = {openFromDisk};
