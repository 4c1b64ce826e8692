// docs.mjs - GET /docs in headless Chromium, offline: every path and operation of the OpenAPI
// document rendered, Redoc's scripts running under the server's CSP, nothing fetched elsewhere.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

const require = createRequire(path.join(process.env.NODE_PATH, "x.js"));
const { chromium } = require("playwright-core");
const [base, shots, top] = process.argv.slice(2);

let passed = 0, failed = 0;
function check(name, ok, detail) {
  if (ok) { passed++; return; }
  failed++;
  console.error(`FAIL docs: ${name}${detail === undefined ? "" : ": " + JSON.stringify(detail).slice(0, 400)}`);
}

// what the page must show: each path and each operation's summary, read from the document itself
const yaml = readFileSync(path.join(top, "api/openapi.yaml"), "utf8");
const paths = [...yaml.matchAll(/^  (\/[^:\s]*):\s*$/gm)].map((m) => m[1]);
const summaries = [...yaml.matchAll(/^      summary: (.*)$/gm)].map((m) => m[1].trim().replace(/^'(.*)'$/, "$1"));

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
const elsewhere = [], violations = [], errors = [];
// offline: every request that is not the server's own is refused and recorded
await page.route("**/*", (r) => {
  if (r.request().url().startsWith(base)) return r.continue();
  elsewhere.push(r.request().url());
  return r.abort();
});
page.on("console", (m) => { if (/Content Security Policy|Refused to/.test(m.text())) violations.push(m.text()); });
page.on("pageerror", (e) => errors.push(String(e)));
const answer = await page.goto(`${base}/docs`, { waitUntil: "load" });
check("GET /docs answers 200 text/html", answer.status() === 200 && /^text\/html/.test(answer.headers()["content-type"]),
      [answer.status(), answer.headers()["content-type"]]);
check("with a CSP of its own", /script-src 'sha256-/.test(answer.headers()["content-security-policy"] || ""),
      answer.headers()["content-security-policy"]);
// Redoc's scripts ran (its menu is built by them): each tag opens, listing its operations' summaries
await page.waitForSelector(".menu-content", { timeout: 20000 });
for (const tag of ["plans", "operations"]) await page.locator(".menu-content").getByText(tag, { exact: true }).first().click();
await page.waitForTimeout(300);
const menu = await page.$$eval(".menu-content a[href]", (as) => as.map((a) => ({ text: a.textContent, href: a.getAttribute("href") })));
const ops = menu.filter((m) => m.href.startsWith("#/"));
check("the document has paths and summaries to look for", paths.length >= 15 && paths.length === summaries.length,
      [paths.length, summaries.length]);
const missingSummaries = summaries.filter((s) => !ops.some((m) => m.text.includes(s)));
check("the menu lists every operation by its summary", missingSummaries.length === 0, missingSummaries);
// every operation's own view (its menu entry's link) shows its method and path; a view is read
// once its heading is the entry's summary (Redoc re-renders the menu meanwhile: no clicks)
const shown = new Set(), unopened = [];
for (const op of ops) {
  await page.evaluate((h) => { location.hash = h; }, op.href);
  const opened = await page.waitForFunction((t) => [...document.querySelectorAll("h1, h2")]
    .some((h) => h.textContent.trim() && t.startsWith(h.textContent.trim())), op.text, { timeout: 10000 })
    .then(() => true, () => false);
  if (!opened) unopened.push(op.href);
  const view = await page.evaluate(() => document.body.innerText);
  for (const p of paths) if (view.includes(p) && new RegExp(`(GET|POST)\\s*${p.replace(/[{}]/g, "\\$&")}(\\s|$)`).test(view)) shown.add(p);
  if (op.href === "#/plans/plan") await page.screenshot({ path: path.join(shots, "docs-plan.png") });
}
check("every operation's view opens with its summary as heading", unopened.length === 0, unopened);
const missingPaths = paths.filter((p) => !shown.has(p));
check("every path of api/openapi.yaml is shown with its method in its operation's view", missingPaths.length === 0, missingPaths);
check("the document's title", (await page.title()).includes("syncplan"), await page.title());
// Redoc's footer asks cdn.redoc.ly for its logo: the CSP refuses it (that is the CSP working);
// any other refusal is a script or style the page needs and does not get
const others = violations.filter((v) => !/cdn\.redoc\.ly\/redoc\/logo/.test(v));
check("no script or style refused by the CSP (the footer's remote logo aside)", others.length === 0, others);
check("no script error", errors.length === 0, errors);
check("nothing fetched from elsewhere (offline)", elsewhere.length === 0, elsewhere);
await page.goto(`${base}/docs`, { waitUntil: "load" });
await page.waitForTimeout(500);
await page.screenshot({ path: path.join(shots, "docs.png") });
await browser.close();
console.log(`browser docs: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
