// validate.mjs - docker/k8s/*.yaml against the Kubernetes schemas (kubernetes-models), plus the
// settings syncplan relies on: probes, non-root, read-only root, a grace period over the drain.
import { readFileSync, readdirSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import { pathToFileURL } from "node:url";

const require = createRequire(path.join(process.env.NODE_PATH, "x.js"));
const YAML = require("yaml");
// kubernetes-models is ESM only: import its modules by file URL from the tools' node_modules
const km = (sub) => import(pathToFileURL(path.join(process.env.NODE_PATH, "kubernetes-models", sub, "index.js")).href);
const models = {
  "apps/v1/Deployment": (await km("apps/v1")).Deployment,
  "v1/Service": (await km("v1")).Service,
  "autoscaling/v2/HorizontalPodAutoscaler": (await km("autoscaling/v2")).HorizontalPodAutoscaler,
  "policy/v1/PodDisruptionBudget": (await km("policy/v1")).PodDisruptionBudget,
};
const dir = process.argv[2];
let passed = 0, failed = 0;
const ok = (cond, what) => { if (cond) passed++; else { failed++; console.error(`FAIL ${what}`); } };
const kinds = new Set();
for (const f of readdirSync(dir).filter((n) => n.endsWith(".yaml")).sort()) {
  for (const doc of YAML.parseAllDocuments(readFileSync(path.join(dir, f), "utf8")).map((d) => d.toJS())) {
    const key = `${doc.apiVersion}/${doc.kind}`;
    const Model = models[key];
    if (!Model) { ok(false, `${f}: no schema for ${key}`); continue; }
    try { new Model(doc).validate(); ok(true, f); } catch (e) { ok(false, `${f}: ${e.message}`); }
    kinds.add(doc.kind);
    if (doc.kind === "Deployment") {
      const pod = doc.spec.template.spec, c = pod.containers[0];
      const env = Object.fromEntries((c.env || []).map((e) => [e.name, e.value]));
      ok(c.readinessProbe?.httpGet?.path === "/readyz", "readiness on /readyz");
      ok(c.livenessProbe?.httpGet?.path === "/healthz", "liveness on /healthz");
      ok(pod.securityContext?.runAsNonRoot === true, "runAsNonRoot");
      ok(c.securityContext?.readOnlyRootFilesystem === true, "readOnlyRootFilesystem");
      ok(c.resources?.requests && c.resources?.limits, "resources");
      ok(pod.terminationGracePeriodSeconds > Number(env.SYNCPLAN_DRAIN_TIMEOUT) + 5, "grace period covers preStop + drain");
      ok(env.SYNCPLAN_BIND === "0.0.0.0", "binds all addresses");
    }
  }
}
for (const k of ["Deployment", "Service", "HorizontalPodAutoscaler", "PodDisruptionBudget"]) ok(kinds.has(k), `has a ${k}`);
console.log(`k8s: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
