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
// the figure is an <img> of the SVG of the bundle answer: the test reads it as the page got it
let lastBundle = Promise.resolve({}), posts = 0;
const cspViolations = [];
page.on("request", (r) => { if (r.method() === "POST") posts++; });
page.on("response", (r) => {
  if (r.url().includes("format=bundle") && r.status() === 200) lastBundle = r.json().catch(() => ({}));
});
page.on("console", (m) => { if (/Content Security Policy|Refused to/.test(m.text())) cspViolations.push(m.text()); });
const answered = () => page.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent), null, { timeout: 20000 });
async function solveAndWait() {
  await page.$eval("#status", (e) => { e.textContent = ""; });
  await page.click("#solve");
  await answered();
}
/* picks an example as a user does; what is on screen at once must not be the previous answer */
async function pickAndWait(p, name) {
  const before = posts;
  await p.selectOption("#example", name);
  const stale = await p.evaluate((n) => {
    const f = document.querySelector("#figure");
    return (f.querySelector("img") && f.dataset.example !== n) || document.querySelector("#headline").children.length > 0 &&
      f.dataset.example !== n;
  }, name);
  await p.waitForFunction((n) => /^\d{3}/.test(document.querySelector("#status").textContent) &&
    (!document.querySelector("#status").textContent.startsWith("200") || document.querySelector("#figure").dataset.example === n),
    name, { timeout: 20000 });
  return { stale, posts: posts - before };
}
/* the SVG's label boxes (legends, markers' labels, notes, warnings, axis titles) that overlap a
 * plot frame or one another, from the SVG's own getBBox in the browser */
async function overlaps(p, svgText) {
  await p.setContent(`<body style="margin:0">${svgText}</body>`);
  return p.evaluate(() => {
    const svg = document.querySelector("svg");
    const frames = [...svg.querySelectorAll("g.plot")].map((g) => ({
      x: +g.dataset.left, y: +g.dataset.top, width: +g.dataset.width, height: +g.dataset.height }));
    const labels = [];
    const add = (what, e) => { const b = e.getBBox(); if (b.width > 0) labels.push({ what, x: b.x, y: b.y, width: b.width, height: b.height }); };
    svg.querySelectorAll("g.legend, g.warning, text.note, g.colour-scale").forEach((e) => add(e.getAttribute("class") + ":" + (e.textContent || "").slice(0, 40), e));
    svg.querySelectorAll("g.marker text").forEach((e) => add("marker:" + e.textContent, e));
    const cut = (a, b) => a.x < b.x + b.width - 0.5 && b.x < a.x + a.width - 0.5 && a.y < b.y + b.height - 0.5 && b.y < a.y + a.height - 0.5;
    const found = [];
    labels.forEach((l, i) => {
      frames.forEach((f, k) => { if (cut(l, f)) found.push(`${l.what} over plot ${k}`); });
      labels.slice(i + 1).forEach((m) => { if (cut(l, m)) found.push(`${l.what} over ${m.what}`); });
    });
    return { found, labels: labels.length, frames: frames.length };
  });
}
const sigDigits = (t) => t.replace(/^-/, "").replace(/e.*$/, "").replace(".", "").replace(/^0+/, "").length;
/* the series of the figure shown, parsed from the SVG answer as XML (never as the page) */
async function figureSeries() {
  await page.waitForSelector("#figure img", { timeout: 20000 });
  return page.evaluate((text) => {
    const svg = new DOMParser().parseFromString(text, "image/svg+xml").documentElement;
    return { series: [...svg.querySelectorAll("g[data-series]")].map((g) => g.getAttribute("data-series")),
             plot: !!svg.querySelector("g.plot") };
  }, (await lastBundle).svg || "");
}

const first = await page.goto(base + "/");
await page.waitForSelector("body[data-ready='1']");
await answered();
check("the pane is not blank on first load: the first example is solved at once",
      (await statusOf()).startsWith("200") && !!(await page.$("#figure img")) && posts === 1, { status: await statusOf(), posts });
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
const labelPage = await browser.newPage({ viewport: { width: 800, height: 500 } });
const exact = (o) => typeof o === "number" ? String(o) : undefined;
for (const [k, name] of names.entries()) {
  /* the previous example is another one: picking from the last to the first and onwards */
  const picked = await pickAndWait(page, name);
  const ep = await page.$eval("#endpoint", (e) => e.value);
  check(`${name}: picking it leaves no answer of the previous example on screen`, !picked.stale || k === 0 && names.length === 1);
  check(`${name}: one computation (one POST) per solve`, picked.posts === 1, picked.posts);
  const st = await statusOf();
  check(`${name}: 200 through the page`, st.startsWith("200"), st);
  const { series, plot } = await figureSeries();
  const plan = ep === "plan" || ep === "inverse";
  const noTrajectory = plan && !plot;
  check(`${name}: the figure has its series`, series.length > 0 || noTrajectory, series);
  const api = JSON.parse(execFileSync(bin, ["solve", ep], { input: JSON.stringify(examples[name]) }));
  if (plan) {
    const { shown, title } = await page.$eval('#headline dd[data-key="t_s"]', (e) => ({ shown: e.textContent, title: e.title }));
    const want = exact(ep === "inverse" ? api.plan.t_s : api.t_s);
    check(`${name}: the t_s shown is the API's, shortened, the exact one on hover`,
          title === want && Number(shown) === Number(Number(want).toPrecision(6)), { shown, title, want });
  }
  const numbers = await page.$$eval("#headline dd", (ds) => ds.map((d) => ({ text: d.textContent, title: d.title,
    lines: Math.round(d.getBoundingClientRect().height / parseFloat(getComputedStyle(d).lineHeight)) })));
  check(`${name}: headline numbers in at most 6 significant digits on one line, exact in their title`,
        numbers.every((n) => n.text === "—" || (n.title === "" && Number.isNaN(Number(n.text))) || (sigDigits(n.text) <= 6 && Number(n.title) !== undefined &&
                      Math.abs(Number(n.text) - Number(n.title)) <= 1e-5 * Math.abs(Number(n.title)) && n.lines <= 1)), numbers);
  /* every warning of the answer in the banner, in its severity's colour */
  const warned = [];
  JSON.stringify(api, (key, v) => { if (key === "warnings" && Array.isArray(v)) warned.push(...v.map((w) => w.code)); return v; });
  const banner = await page.$$eval("#warnings li", (ls) => ls.map((l) => ({ code: l.dataset.code, severity: l.className,
    visible: l.getBoundingClientRect().height > 0, colour: getComputedStyle(l).backgroundColor })));
  check(`${name}: every warning of the answer is in the banner`, warned.every((c) => banner.some((b) => b.code === c)), { warned, banner });
  const svgSeverity = await page.evaluate((t) => Object.fromEntries([...new DOMParser().parseFromString(t, "image/svg+xml")
    .querySelectorAll("g.warning")].map((g) => [g.getAttribute("data-code"), g.getAttribute("data-severity")])), (await lastBundle).svg || "");
  check(`${name}: each warning coloured by its severity`, banner.every((b) => b.visible && (b.severity === "error"
    ? b.colour === "rgb(253, 231, 233)" : b.colour === "rgb(255, 244, 214)") && (!svgSeverity[b.code] || svgSeverity[b.code] === b.severity)), banner);
  if (["design-blocker-indexes-early.json", "design-over-energy-limit.json"].includes(name)) {
    check(`${name}: its failing design is a red banner`, banner.some((b) => b.severity === "error" && b.visible), banner);
  }
  /* every figure kind, the kit's shifts and optimum included (the optimum's bars have no plot frame) */
  const lap = await overlaps(labelPage, (await lastBundle).svg || "");
  check(`${name}: no legend or label box over the data region or another label`,
        lap.found.length === 0 && (lap.frames + lap.labels > 0 || ep === "optimize"), lap);
  if (ep === "gearbox") {
    const { shown, title } = await page.$eval('#headline dd[data-key="t_s"]', (e) => ({ shown: e.textContent, title: e.title }));
    const want = String(api.worst.overall.t_s.value);
    check(`${name}: the longest t_s shown is the API's, shortened, exact on hover`,
          title === want && Number(shown) === Number(Number(want).toPrecision(6)), { shown, title, want });
    // the figure is shown as an image: its cells are counted in the SVG the page received
    const cells = await page.evaluate((text) => new DOMParser().parseFromString(text, "image/svg+xml")
      .documentElement.querySelectorAll("rect[data-row]").length, (await lastBundle).svg || "");
    check(`${name}: a cell per row and figure`, cells === api.rows.length * 6, cells);
  }
  if (ep === "shift") {
    const { shown, title } = await page.$eval('#headline dd[data-key="shift_time"]', (e) => ({ shown: e.textContent, title: e.title }));
    const want = exact(api.shift_time);
    check(`${name}: the shift time shown is the API's, shortened, exact on hover`,
          title === want && Number(shown) === Number(Number(want).toPrecision(6)), { shown, title, want });
    check(`${name}: the figure shows the phases and the contact force`,
          series.includes("phases") && series.includes("contact force (mechanism)"), series);
  }
  const csvShown = await page.$eval("#csv", (a) => !a.hidden);
  check(`${name}: a CSV to download`, csvShown);
  if (["vibration-phase0.json", "design-single-cone.json", "sweep-grid.json", "tolerance-design-lhs.json",
       "design-blocker-indexes-early.json", "gearbox-layshaft.json", "shift-robot-position.json"].includes(name)) {
    await page.screenshot({ path: path.join(shots, `playground-${name.replace(/\.json$/, "")}.png`) });
  }
}

// a bad request: every pointer listed, and the member highlighted in the editor
await pickAndWait(page, "plan.json");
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
await pickAndWait(page, "vibration-phase0.json");
const before = await page.$eval("#figure", (f) => f.innerHTML);
const t0 = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
check("the slider follows a member", (await page.$eval("#slider-pointer", (e) => e.value)) === "/loads/vehicle/1/phase");
await page.$eval("#slider", (e) => { e.value = "800"; e.dispatchEvent(new Event("input")); });
// the new answer is in: the figure changed (it is cleared at once when a solve starts), the
// status is a status code again and the headline has its t_s
await page.waitForFunction((prev) => document.querySelector("#figure").innerHTML !== prev &&
                                     document.querySelector("#figure").innerHTML !== "" &&
                                     /^\d{3}/.test(document.querySelector("#status").textContent) &&
                                     document.querySelector('#headline dd[data-key="t_s"]') !== null,
                            before, { timeout: 20000 });
const t1 = await page.$eval('#headline dd[data-key="t_s"]', (e) => e.textContent);
check("moving the slider redraws the figure and t_s", t0 !== t1, { t0, t1 });
await page.focus("#slider");
await page.keyboard.press("ArrowRight");
check("the slider works from the keyboard", (await page.$eval("#slider", (e) => e.value)) === "801");
await page.screenshot({ path: path.join(shots, "playground.png") });

// the keyboard alone: every control reached by Tab, Enter solves (one computation), arrows pick
await page.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent) && document.querySelector("#status").textContent !== "solving…");
await page.focus("#example");
const reached = [];
for (let i = 0; i < 8; i++) { reached.push(await page.evaluate(() => document.activeElement.id)); await page.keyboard.press("Tab"); }
check("Tab reaches every control in order", ["example", "endpoint", "editor", "token", "solve", "slider-pointer", "slider"]
  .every((id) => reached.includes(id)), reached);
await page.focus("#token");
let postsBefore = posts;
await page.$eval("#status", (e) => { e.textContent = ""; });
await page.keyboard.press("Enter");
await answered();
check("Enter in a field solves, with one computation", (await statusOf()).startsWith("200") && posts - postsBefore === 1, posts - postsBefore);
await page.focus("#editor");
postsBefore = posts;
await page.$eval("#status", (e) => { e.textContent = ""; });
await page.keyboard.press("Control+Enter");
await answered();
check("Ctrl+Enter in the editor solves, with one computation", (await statusOf()).startsWith("200") && posts - postsBefore === 1, posts - postsBefore);
await page.focus("#example");
const was = await page.$eval("#example", (e) => e.value);
postsBefore = posts;
await page.keyboard.press(was === names[0] ? "ArrowDown" : "ArrowUp");
await page.waitForFunction((w) => document.querySelector("#figure").dataset.example && document.querySelector("#figure").dataset.example !== w, was, { timeout: 20000 });
check("an arrow key on the picker picks and solves another example", posts - postsBefore === 1, posts - postsBefore);

// 400 px wide: nothing to scroll sideways, for the widest answers
const narrow = await browser.newPage({ viewport: { width: 400, height: 900 } });
await narrow.goto(base + "/");
await narrow.waitForSelector("body[data-ready='1']");
for (const name of ["vibration-phase0.json", "design-blocker-indexes-early.json", "batch.json", "tolerance-design-lhs.json", "sweep-grid.json"]) {
  await pickAndWait(narrow, name);
  await narrow.$eval("details", (d) => { d.open = true; });
  const w = await narrow.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth }));
  check(`${name}: usable at 400 px without horizontal scrolling`, w.scroll <= w.client && w.client <= 400, w);
  if (name === "design-blocker-indexes-early.json") await narrow.screenshot({ path: path.join(shots, "playground-400px.png"), fullPage: true });
}

// a server that asks for a token: 401 without it, 200 with it in the token field
const auth = await browser.newPage({ viewport: { width: 1200, height: 900 } });
await auth.goto(authBase + "/");
await auth.waitForSelector("body[data-ready='1']");
await auth.waitForFunction(() => /^\d{3}/.test(document.querySelector("#status").textContent));
await auth.selectOption("#example", "plan.json");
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
               ["plan", "design-triple-cone-ramp"], ["gearbox", "gearbox-layshaft"],
               ["shift", "shift-robot-position"], ["shift", "shift-bump-distribution"], ["shift", "shift-clash"],
               ["optimize", "optimize-triple-cone-ramp"]];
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
