// validate.mjs - syncplan's answers to every example (and to bad requests) against api/openapi.yaml.
import { execFileSync } from "node:child_process";
import { readFileSync, readdirSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

const require = createRequire(path.join(process.env.NODE_PATH, "x.js"));
const Ajv2020 = require("ajv/dist/2020").default;
const addFormats = require("ajv-formats");
const YAML = require("yaml");

const [bin, top, base] = process.argv.slice(2); // with base: validate HTTP answers from base
const doc = YAML.parse(readFileSync(path.join(top, "api/openapi.yaml"), "utf8"));
const ajv = new Ajv2020({ strict: false, allErrors: true });
addFormats(ajv);
ajv.addSchema({ $id: "openapi.json", components: doc.components });
const schema = (name) => ajv.getSchema(`openapi.json#/components/schemas/${name}`);

// the endpoint of an example from its file name: the one rule of tests/lib.sh (ENDPOINT_PREFIXES)
const prefixes = readFileSync(path.join(top, "tests/lib.sh"), "utf8")
  .match(/^ENDPOINT_PREFIXES="([^"]*)"/m)[1].split(/\s+/);
const endpointOf = (name) => prefixes.find((p) => name.startsWith(p)) ?? "plan";
const responseSchema = { plan: "Plan", pareto: "Pareto", sweep: "Sweep", batch: "Batch",
                         inverse: "Inverse", tolerance: "Tolerance", gearbox: "Gearbox", shift: "Shift",
                         optimize: "Optimize" };
const requestSchema = { plan: "PlanRequest", pareto: "ParetoRequest", sweep: "SweepRequest",
                        batch: "BatchRequest", inverse: "InverseRequest", tolerance: "ToleranceRequest",
                        gearbox: "GearboxRequest", shift: "ShiftRequest",
                        optimize: "OptimizeAnyRequest" };

let passed = 0, failed = 0;
function check(label, name, value) {
  const v = schema(name);
  if (v(value)) { passed++; return; }
  failed++;
  console.error(`FAIL ${label}: not a ${name}: ${ajv.errorsText(v.errors)}`);
}

async function fetchAnswer(endpoint, body) {
  const r = await fetch(`${base}/v1/${endpoint}`, {
    method: "POST", headers: { "Content-Type": "application/json" }, body });
  return { status: r.status, type: r.headers.get("content-type"), body: await r.text() };
}

function solve(endpoint, input, file) {
  try {
    return { status: 0, body: execFileSync(bin, ["solve", endpoint, ...(file ? [file] : [])], { input }) };
  } catch (e) {
    return { status: e.status, body: e.stdout };
  }
}

if (base) {
  const dir = path.join(top, "api/examples");
  for (const f of readdirSync(dir).filter((n) => n.endsWith(".json")).sort()) {
    const ep = endpointOf(f.replace(/\.json$/, ""));
    const r = await fetchAnswer(ep, readFileSync(path.join(dir, f)));
    if (r.status !== 200 || r.type !== "application/json") { failed++; console.error(`FAIL ${f}: ${r.status} ${r.type}`); continue; }
    check(`HTTP ${f}`, responseSchema[ep], JSON.parse(r.body));
  }
  const refusals = [
    ["plan", "{\"inertia\": }", 400], ["plan", "{\"inertia\":{}}", 422], ["sweep", "{\"sweep\":1}", 422],
    ["batch", "{\"plans\":[{}]}", 200], ["plan", " ".repeat(1100000), 413]];
  for (const [ep, body, want] of refusals) {
    const r = await fetchAnswer(ep, body);
    if (r.status !== want) { failed++; console.error(`FAIL ${ep} ${body.slice(0, 20)}: status ${r.status}`); continue; }
    check(`HTTP ${want} for ${body.slice(0, 20)}`, want === 200 ? "Batch" : "Problem", JSON.parse(r.body));
  }
  for (const [p, name] of [["/healthz", null], ["/readyz", "Status"], ["/nope", "Problem"]]) {
    const r = await fetch(base + p);
    const doc = await r.json();
    if (name) check(`HTTP ${p}`, name, doc);
    else if (!(doc.status === "ok" && typeof doc.version === "string")) { failed++; console.error("FAIL /healthz"); } else passed++;
  }
  const spec = await (await fetch(base + "/openapi.yaml")).text();
  if (YAML.parse(spec).openapi === "3.1.0") passed++; else { failed++; console.error("FAIL /openapi.yaml"); }
  console.log(`openapi-http: ${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

const dir = path.join(top, "api/examples");
for (const f of readdirSync(dir).filter((n) => n.endsWith(".json")).sort()) {
  const ep = endpointOf(f.replace(/\.json$/, ""));
  const file = path.join(dir, f);
  check(`example ${f} (request)`, requestSchema[ep], JSON.parse(readFileSync(file, "utf8")));
  const r = solve(ep, undefined, file);
  check(`example ${f} (answer)`, responseSchema[ep], JSON.parse(r.body));
}
// every kind of refusal is a Problem
const bad = [
  ["plan", "{\"inertia\": }"],
  ["plan", "{\"inertia\":{\"sleeve\":-1,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":1,\"ring_ratio\":1,\"gear_step\":1},\"loads\":{\"vehicle\":1,\"drag\":1,\"control\":1}}"],
  ["plan", "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":1}}"],
  ["pareto", "{\"x\":1}"],
  ["inverse", "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"target\":{\"t_s\":0.025},\"control_max\":90}"],
  ["tolerance", "{\"tolerances\":[]}"],
  ["gearbox", "{\"shafts\":[]}"],
  ["shift", "{\"shift\":{\"mass\":-1}}"],
  ["plan", "{\"inertia\":{\"sleeve\":1e-300,\"ring\":1e-300,\"gear\":0.01},\"speed\":{\"omega\":1,\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,\"drag\":0,\"control\":1e300}}"],
];
for (const [ep, body] of bad) {
  const r = solve(ep, body);
  check(`refusal of ${body.slice(0, 30)}`, "Problem", JSON.parse(r.body));
}
console.log(`openapi: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
