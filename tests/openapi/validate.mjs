// validate.mjs - syncplan's answers to every example (and to bad requests) against api/openapi.yaml.
import { execFileSync } from "node:child_process";
import { readFileSync, readdirSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

const require = createRequire(path.join(process.env.NODE_PATH, "x.js"));
const Ajv2020 = require("ajv/dist/2020").default;
const addFormats = require("ajv-formats");
const YAML = require("yaml");

const [bin, top] = process.argv.slice(2);
const doc = YAML.parse(readFileSync(path.join(top, "api/openapi.yaml"), "utf8"));
const ajv = new Ajv2020({ strict: false, allErrors: true });
addFormats(ajv);
ajv.addSchema({ $id: "openapi.json", components: doc.components });
const schema = (name) => ajv.getSchema(`openapi.json#/components/schemas/${name}`);

let passed = 0, failed = 0;
function check(label, name, value) {
  const v = schema(name);
  if (v(value)) { passed++; return; }
  failed++;
  console.error(`FAIL ${label}: not a ${name}: ${ajv.errorsText(v.errors)}`);
}

function solve(endpoint, input, file) {
  try {
    return { status: 0, body: execFileSync(bin, ["solve", endpoint, ...(file ? [file] : [])], { input }) };
  } catch (e) {
    return { status: e.status, body: e.stdout };
  }
}

const responseSchema = { plan: "Plan", pareto: "Pareto", sweep: "Sweep", batch: "Batch" };
const requestSchema = { plan: "PlanRequest", pareto: "ParetoRequest", sweep: "SweepRequest", batch: "BatchRequest" };
const dir = path.join(top, "api/examples");
for (const f of readdirSync(dir).filter((n) => n.endsWith(".json")).sort()) {
  const base = f.replace(/\.json$/, "");
  const ep = base.startsWith("pareto") ? "pareto" : base.startsWith("sweep") ? "sweep" : base.startsWith("batch") ? "batch" : "plan";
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
];
for (const [ep, body] of bad) {
  const r = solve(ep, body);
  check(`refusal of ${body.slice(0, 30)}`, "Problem", JSON.parse(r.body));
}
console.log(`openapi: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
