// playground.mjs - the playground in headless Chromium: every example solved through the page,
// its figure and headline checked against the API, a bad request's pointers listed and
// highlighted, the slider redrawing, the token field, and every figure kind rendered non-blank.
import { execFileSync } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

const require = createRequire(path.join(process.env.NODE_PATH, "x.js"));
const { chromium } = require("playwright-core");
const [base, authBase, token, shots, bin, top] = process.argv.slice(2);

let passed = 0, failed = 0;
function check(name, ok, detail) {
  if (ok) { passed++; return; }
  failed++;
  console.error(`FAIL ${name}${detail === undefined ? "" : ": " + JSON.stringify(detail).slice(0, 300)}`);
}

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1400, height: 1050 } });
const statusOf = () => page.$eval("#status", (e) => e.textContent);
// the figure is an <img> of the SVG answer: the test reads that answer as the page got it
let lastSvg = "";
const cspViolations = [];
page.on("response", async (r) => { if (r.url().includes("format=svg")) lastSvg = await r.text().catch(() => ""); });
page.on("console", (m) => { if (/Content Security Policy|Refused to/.test(m.text())) cspViolations.push(m.text()); });
async function solveAndWait() {
  await page.$eval("#status", (e) => { e.textContent = ""; });
  await page.click("#solve");
  await page.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent), null, { timeout: 20000 });
}
/* the series of the figure shown, parsed from the SVG answer as XML (never as the page) */
async function figureSeries() {
  await page.waitForSelector("#figure img", { timeout: 20000 });
  return page.evaluate((text) => {
    const svg = new DOMParser().parseFromString(text, "image/svg+xml").documentElement;
    return { series: [...svg.querySelectorAll("g[data-series]")].map((g) => g.getAttribute("data-series")),
             plot: !!svg.querySelector("g.plot") };
  }, lastSvg);
}

const first = await page.goto(base + "/");
await page.waitForSelector("body[data-ready='1']");
const csp = first.headers()["content-security-policy"] || "";
check("the playground's CSP pins its script by hash and forbids framing",
      /script-src 'sha256-[A-Za-z0-9+/=]+'/.test(csp) && csp.includes("frame-ancestors 'none'") &&
      !csp.includes("unsafe-inline") && first.headers()["x-content-type-options"] === "nosniff", csp);
check("the playground is revalidated by its ETag", /^"[0-9a-f]{16}"$/.test(first.headers()["etag"] || ""), first.headers());
const unlabelled = await page.evaluate(() => [...document.querySelectorAll("input, select, textarea, button")]
  .filter((e) => !(e.labels && e.labels.length) && !e.getAttribute("aria-label") &&
                 !(e.tagName === "BUTTON" && e.textContent.trim()))
  .map((e) => e.id || e.outerHTML.slice(0, 60)));
check("every control has a label", unlabelled.length === 0, unlabelled);
check("nothing is loaded from elsewhere", !(await page.content()).match(/(src|href)="https?:/));

// every example through the page: status, a figure with series, t_s as the API gives it
const examples = JSON.parse(readFileSync(path.join(top, "build/browser/examples.json"), "utf8"));
const names = await page.$$eval("#example option", (os) => os.map((o) => o.textContent));
check("the picker offers every example", names.length === Object.keys(examples).length && names.length > 0, names);
for (const name of names) {
  await page.selectOption("#example", name);
  const ep = await page.$eval("#endpoint", (e) => e.value);
  await solveAndWait();
  const st = await statusOf();
  check(`${name}: 200 through the page`, st.startsWith("200"), st);
  const { series, plot } = await figureSeries();
  const plan = ep === "plan" || ep === "inverse";
  const noTrajectory = plan && !plot;
  check(`${name}: the figure has its series`, series.length > 0 || noTrajectory, series);
  const api = JSON.parse(execFileSync(bin, ["solve", ep], { input: JSON.stringify(examples[name]) }));
  if (plan) {
    const shown = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
    const want = String(ep === "inverse" ? api.plan.t_s : api.t_s);
    check(`${name}: the t_s shown is the API's`, shown === want, { shown, want });
  }
  if (ep === "gearbox") {
    const shown = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
    check(`${name}: the longest t_s shown is the API's`, shown === String(api.worst.overall.t_s.value), shown);
    // the figure is shown as an image: its cells are counted in the SVG the page received
    const cells = await page.evaluate((text) => new DOMParser().parseFromString(text, "image/svg+xml")
      .documentElement.querySelectorAll("rect[data-row]").length, lastSvg);
    check(`${name}: a cell per row and figure`, cells === api.rows.length * 6, cells);
  }
  const csvShown = await page.$eval("#csv", (a) => !a.hidden);
  check(`${name}: a CSV to download`, csvShown);
  if (["vibration-phase0.json", "design-single-cone.json", "sweep-grid.json", "tolerance-design-lhs.json",
       "gearbox-layshaft.json"].includes(name)) {
    await page.screenshot({ path: path.join(shots, `playground-${name.replace(/\.json$/, "")}.png`) });
  }
}

// a bad request: every pointer listed, and the member highlighted in the editor
await page.selectOption("#example", "plan.json");
await page.fill("#editor", JSON.stringify({
  inertia: { sleeve: -1, ring: 0.001, gear: 0.01 }, speed: { omega: 100, ring_ratio: 2, gear_step: 1.5 },
  loads: { vehicle: 5, drag: 1, control: 60 }, colour: "red" }, null, 2));
await solveAndWait();
check("a bad request shows its status", (await statusOf()).startsWith("422"));
const pointers = await page.$$eval("#problems li button", (bs) => bs.map((b) => b.dataset.pointer));
check("its pointers are listed", ["/inertia/sleeve", "/speed/gear_step", "/colour"].every((p) => pointers.includes(p)), pointers);
await page.click('#problems li button[data-pointer="/speed/gear_step"]');
const selected = await page.$eval("#editor", (e) => e.value.slice(e.selectionStart, e.selectionEnd));
check("clicking a pointer highlights its member in the editor", selected === "1.5", selected);
check("and marks it in the list", await page.$eval('#problems li.highlighted button', (b) => b.dataset.pointer) === "/speed/gear_step");
await page.click('#problems li button[data-pointer="/inertia/sleeve"]');
check("another pointer, another member", await page.$eval("#editor", (e) => e.value.slice(e.selectionStart, e.selectionEnd)) === "-1");
await page.screenshot({ path: path.join(shots, "playground-problems.png") });
// a server text that looks like markup stays text: a member named as an element
await page.fill("#editor", JSON.stringify({ "<img src=x id=injected>": 1, "<b id=bold>": 2 }));
await solveAndWait();
const injected = await page.evaluate(() => !!document.getElementById("injected") || !!document.getElementById("bold"));
const listed = await page.$$eval("#problems li button", (bs) => bs.map((b) => b.textContent).join(" "));
check("no text of the server is inserted as HTML", !injected && listed.includes("<img src=x id=injected>"), listed);

// the slider sweeps the vibration's phase live and the figure changes
await page.selectOption("#example", "vibration-phase0.json");
await solveAndWait();
const before = await page.$eval("#figure", (f) => f.innerHTML);
const t0 = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
check("the slider follows a member", (await page.$eval("#slider-pointer", (e) => e.value)) === "/loads/vehicle/1/phase");
await page.$eval("#slider", (e) => { e.value = "800"; e.dispatchEvent(new Event("input")); });
await page.waitForFunction((prev) => document.querySelector("#figure").innerHTML !== prev, before, { timeout: 20000 });
const t1 = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
check("moving the slider redraws the figure and t_s", t0 !== t1, { t0, t1 });
await page.focus("#slider");
await page.keyboard.press("ArrowRight");
check("the slider works from the keyboard", (await page.$eval("#slider", (e) => e.value)) === "801");
await page.screenshot({ path: path.join(shots, "playground.png") });

// a server that asks for a token: 401 without it, 200 with it in the token field
const auth = await browser.newPage({ viewport: { width: 1200, height: 900 } });
await auth.goto(authBase + "/");
await auth.waitForSelector("body[data-ready='1']");
await auth.selectOption("#example", "plan.json");
await auth.click("#solve");
await auth.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent));
check("without the token: 401", (await auth.$eval("#status", (e) => e.textContent)).startsWith("401"));
await auth.fill("#token", token);
await auth.$eval("#status", (e) => { e.textContent = ""; });
await auth.click("#solve");
await auth.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent));
check("with the token: 200", (await auth.$eval("#status", (e) => e.textContent)).startsWith("200"));

// every kind of figure renders to a non-blank image in Chromium
const kinds = [["plan", "vibration-phase0"], ["sweep", "sweep-phase"], ["sweep", "sweep-grid"], ["pareto", "pareto"],
               ["tolerance", "tolerance-design-lhs"], ["batch", "batch"], ["inverse", "inverse-vibration-window"],
               ["plan", "design-triple-cone-ramp"], ["gearbox", "gearbox-layshaft"]];
const fig = await browser.newPage({ viewport: { width: 800, height: 500 } });
for (const [ep, name] of kinds) {
  const svg = execFileSync(bin, ["solve", "--format", "svg", ep, path.join(top, "api/examples", name + ".json")]).toString();
  writeFileSync(path.join(shots, `figure-${name}.svg`), svg);
  await fig.setContent(`<body style="margin:0">${svg}</body>`);
  const inked = await fig.evaluate(async (text) => {
    const img = new Image();
    img.src = "data:image/svg+xml;base64," + btoa(unescape(encodeURIComponent(text)));
    await img.decode();
    const c = document.createElement("canvas");
    c.width = 800; c.height = 500;
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, 800, 500).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    return n;
  }, svg);
  check(`figure ${name} renders non-blank`, inked > 3000, inked);
  await fig.screenshot({ path: path.join(shots, `figure-${name}.png`) });
}

check("no Content-Security-Policy violation in the page", cspViolations.length === 0, cspViolations);
await browser.close();
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
