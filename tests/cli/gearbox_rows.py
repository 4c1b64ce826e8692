#!/usr/bin/python3
"""gearbox_rows.py - every row of a /v1/gearbox matrix against /v1/plan of the request built by
hand for it. The gear train's kinematics, reflected inertias, oil viscosity (DIN 51563) and the
drag's mean over the synchronization (SciPy's quad of the laws' point values) are computed here
independently of syncplan, from the documented mapping (api/README.md, "POST /v1/gearbox"); the
plan request built from them must match the row's own request to 1e-9, and /v1/plan must answer
it with the row's figures (to 1e-9; bit for bit for the row's own request). All rows go through
`syncplan solve batch` (each plan of a batch is answered by the plan endpoint itself, a refused
one with the problem it would have on its own); every refused row and every seventh row also
through `syncplan solve plan`, one by one. Random layshaft gearboxes join the examples."""
import json
import math
import random
import subprocess
import sys

from scipy.integrate import quad

BIN = sys.argv[1]
FILES = sys.argv[2:]
passed = failed = 0


def ok(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL: " + what, file=sys.stderr)


def solve(ep, doc):
    out = subprocess.run([BIN, "solve", ep], input=json.dumps(doc).encode(), capture_output=True)
    return json.loads(out.stdout)


def close(a, b, tol):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


# ---- the train, by hand ---------------------------------------------------------------------

def train(g):
    """Bodies (shaft names, and free gear names), each body's end and speed over its end's."""
    shafts = [s["name"] for s in g["shafts"]]
    gears = {x["name"]: x for x in g["gears"]}
    body = {n: (n if x.get("mounting") == "free" else x["shaft"]) for n, x in gears.items()}
    edges = []
    for m in g["meshes"]:
        a, b = m["gears"]
        r = m["ratio"] if "ratio" in m else gears[b]["teeth"] / gears[a]["teeth"]
        sign = 1.0 if m.get("internal") else -1.0
        edges.append((body[a], body[b], sign / r))  # omega_b = omega_a * sign / r
    end, rho = {}, {}
    for root, tag in ((g["clutch"]["shaft"], "in"), (g["output"]["shaft"], "out")):
        end[root], rho[root] = tag, 1.0
        todo = [root]
        while todo:
            x = todo.pop()
            for a, b, k in edges:
                for p, q, f in ((a, b, k), (b, a, 1.0 / k)):
                    if p == x and q not in end:
                        end[q], rho[q] = tag, rho[x] * f
                        todo.append(q)
    inertia = {s["name"]: s["inertia"] for s in g["shafts"]}
    inertia[g["clutch"]["shaft"]] += g["clutch"].get("disc_inertia", 0.0)
    parts = [(s["name"], s.get("drag")) for s in g["shafts"]]
    parts.append((g["clutch"]["shaft"], g["clutch"].get("drag")))
    for n, x in gears.items():
        if x.get("mounting") == "free":
            inertia[n] = x.get("inertia", 0.0)
        else:
            inertia[x["shaft"]] += x.get("inertia", 0.0)
        parts.append((body[n], x.get("drag")))
    speeds = []
    for y in g["synchronizers"]:
        for s in y["sides"]:
            sleeve, gear = y["shaft"], body[s["gear"]]
            free, held = (gear, sleeve) if end[gear] == "in" else (sleeve, gear)
            refl = sum(j * (rho[b] / rho[free]) ** 2 for b, j in inertia.items() if end[b] == "in")
            held_j = sum(j * (rho[b] / rho[held]) ** 2 for b, j in inertia.items() if end[b] == "out")
            veh = g["output"].get("vehicle", {})
            out_j = g["output"].get("inertia", 0.0) + \
                veh.get("mass", 0.0) * (veh.get("tyre_radius", 0.0) / veh.get("final_drive", 1.0)) ** 2
            held_j += out_j / rho[held] ** 2
            speeds.append({"name": s["speed"], "raw": rho[held] / rho[free], "free": free, "held": held,
                           "gear_is_free": free == gear, "J": refl, "J_held": held_j,
                           "ring": s.get("ring_inertia", y.get("ring_inertia")),
                           "actuation": s.get("actuation", y.get("actuation")), "sync": y["name"],
                           "reverse": s.get("reverse", False)})
    sense = next((1.0 if s["raw"] > 0 else -1.0) for s in speeds if not s["reverse"])
    return speeds, rho, end, parts, sense


def viscosity(g, celsius):
    oil = g["oil"]
    w = lambda nu: math.log10(math.log10(nu + 0.8))
    l1, l2 = math.log10(313.15), math.log10(373.15)
    m = (w(oil["viscosity_40"]) - w(oil["viscosity_100"])) / (l2 - l1)
    return 10 ** (10 ** (w(oil["viscosity_40"]) - m * (math.log10(celsius + 273.15) - l1))) - 0.8


def law(d, celsius, nu, v):
    """A drag law's torque magnitude at speed v >= 0 (bilinear table, held at its edges)."""
    if d["type"] == "viscous":
        return d["coefficient"] * nu * v
    ts, ws, tq = d["temperature"], d["speed"], d["torque"]

    def interp(xs, ys, x):
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        for i in range(len(xs) - 1):
            if x <= xs[i + 1]:
                return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i])
    col = [interp(ws, row, v) for row in tq]
    return interp(ts, col, celsius) if len(ts) > 1 else col[0]


def mean_drag(g, sp, rho, end, parts, celsius, nu, a, b):
    """(1/(b - a)) * integral over the ramp of sum_k rho_k sgn(rho_k w) M_k(|rho_k w|)."""
    terms, knots = [], {0.0}
    for bname, d in parts:
        if d is None or end[bname] != "in":
            continue
        r = rho[bname] / rho[sp["free"]]
        terms.append((r, d))
        for w in d.get("speed", []):
            knots.update({w / abs(r), -w / abs(r)})
    f = lambda w: sum(r * math.copysign(1.0, r * w) * law(d, celsius, nu, abs(r * w)) for r, d in terms)
    lo, hi = min(a, b), max(a, b)
    pts = sorted(k for k in knots if lo < k < hi)
    val = quad(f, lo, hi, points=pts or None, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return val / (hi - lo)


def hand_rows(g):
    speeds, rho, end, parts, sense = train(g)
    for s in speeds:
        s["ratio"] = sense * s["raw"]
    out = g["output"]
    w_out = out["speed"] if "speed" in out else \
        out["vehicle"]["speed"] * out["vehicle"].get("final_drive", 1.0) / out["vehicle"]["tyre_radius"]
    names = [s["name"] for s in speeds]
    fwd = sorted((s for s in speeds if s["ratio"] > 0), key=lambda s: -s["ratio"])
    shifts = g.get("shifts", "all")
    pairs = [(a, b) for a in fwd for b in fwd if a is not b] if shifts == "all" else \
        [(speeds[names.index(x["from"])], speeds[names.index(x["to"])]) for x in shifts]
    temps = g["oil"]["temperatures"] if "oil" in g else [None]
    rows = []
    for a, b in pairs:
        w_in = a["raw"] * w_out
        w_free, w_held = rho[b["free"]] * w_in, rho[b["held"]] * w_out
        for t in temps:
            nu = viscosity(g, t) if t is not None else 0.0
            d = mean_drag(g, b, rho, end, parts, t if t is not None else 20.0, nu, w_free, w_held)
            slip, omega = abs(w_held - w_free), min(abs(w_free), abs(w_held))
            req = {"inertia": {"sleeve": b["J"], "ring": b["ring"], "gear": b["J_held"]},
                   "speed": {"omega": omega, "ring_ratio": 1.0, "gear_step": 1.0 + slip / omega},
                   "loads": {"vehicle": math.copysign(1.0, w_held - w_free) * d, "drag": 0.0},
                   "actuation": b["actuation"], "samples": 0}
            if "horizon" in g:
                req["horizon"] = g["horizon"]
            rows.append({"from": a["name"], "to": b["name"], "oil_temperature": t, "request": req,
                         "viscosity": nu if t is not None else None,
                         "speed": (w_held, w_free) if b["gear_is_free"] else (w_free, w_held),
                         "drag": d if w_free >= 0 else -d})
    return rows


def same_request(mine, theirs, path=""):
    if isinstance(mine, dict):
        return isinstance(theirs, dict) and mine.keys() == theirs.keys() and \
            all(same_request(mine[k], theirs[k], path + "/" + k) for k in mine)
    if isinstance(mine, list):
        return isinstance(theirs, list) and len(mine) == len(theirs) and \
            all(same_request(x, y) for x, y in zip(mine, theirs))
    if isinstance(mine, (int, float)) and not isinstance(mine, bool):
        return close(float(mine), float(theirs), 1e-9) or abs(mine - theirs) < 1e-12
    return mine == theirs


FIGURES = [("t_s", "t_s"), ("friction_work", "actuation.thermal.friction_work"),
           ("energy_per_area", "actuation.thermal.energy_per_area"),
           ("power_per_area_peak", "actuation.thermal.power_per_area_peak"),
           ("pressure_max", "actuation.thermal.pressure.max"), ("safety_min", "actuation.blocking.safety_min")]


def dig(doc, path):
    for k in path.split("."):
        doc = doc.get(k) if isinstance(doc, dict) else None
    return doc


def plans(requests):
    """/v1/plan's answer to each request, through one batch: the plan, or the problem document."""
    out = solve("batch", {"plans": requests})
    return [r["plan"] if r["status"] == 200 else r["error"] for r in out["results"]]


def check(name, g):
    g = dict(g, requests=True)
    ans = solve("gearbox", g)
    mine = hand_rows(g)
    by_hands = plans([h["request"] for h in mine])
    owns = plans([r["request"] for r in ans.get("rows", [])])
    ok(len(ans.get("rows", [])) == len(mine), "%s: %d rows, %d by hand" % (name, len(ans.get("rows", [])), len(mine)))
    for i, (r, h) in enumerate(zip(ans.get("rows", []), mine)):
        at = "%s row %d (%s -> %s at %s degC)" % (name, i, h["from"], h["to"], h["oil_temperature"])
        ok(r["from"] == h["from"] and r["to"] == h["to"] and r["oil_temperature"] == h["oil_temperature"],
           at + ": the shift and temperature")
        ok(close(r["speed"]["sleeve"], h["speed"][0], 1e-12) and close(r["speed"]["gear"], h["speed"][1], 1e-12),
           at + ": sleeve and gear speeds")
        ok(close(r["drag_torque"], h["drag"], 1e-9) or abs(r["drag_torque"] - h["drag"]) < 1e-12,
           at + ": drag %r vs %r" % (r["drag_torque"], h["drag"]))
        ok(close(r["viscosity"], h["viscosity"], 1e-12), at + ": viscosity")
        ok(same_request(h["request"], r["request"]), at + ": the request built by hand\n  %s\n  %s" %
           (json.dumps(h["request"]), json.dumps(r["request"])))
        by_hand, own = by_hands[i], owns[i]
        if i % 7 == 0 or r["status"] != 200:  # the plan endpoint itself, one request at a time
            one_hand, one_own = solve("plan", h["request"]), solve("plan", r["request"])
            ok(one_own == own if r["status"] == 200 else one_own.get("type") == own.get("type"),
               at + ": /v1/plan and the batch answer alike")
            by_hand, own = one_hand, one_own
        status = 200 if "t_s" in by_hand else by_hand.get("status")
        ok(status == r["status"], at + ": status %r vs the row's %r" % (status, r["status"]))
        if r["status"] == 200:
            ok(all(close(r[k], dig(by_hand, p), 1e-9) for k, p in FIGURES),
               at + ": figures of /v1/plan of the request built by hand")
            ok(all(r[k] == dig(own, p) for k, p in FIGURES), at + ": figures of /v1/plan of its own request")
            ok([w for w in r["warnings"] if w["code"] != "drag_table_clamped"] == own["warnings"],
               at + ": warnings")
        else:
            ok(r["error"] == own and r["error"]["type"] == by_hand.get("type"), at + ": the problem document")


def random_layshaft(rnd, n):
    """A layshaft box of n speeds, the last direct, random teeth, inertias, drag and designs."""
    g = {"shafts": [{"name": "in", "inertia": rnd.uniform(5e-4, 3e-3)},
                    {"name": "lay", "inertia": rnd.uniform(5e-4, 3e-3),
                     "drag": {"type": "viscous", "coefficient": rnd.uniform(0, 8e-5)}},
                    {"name": "out", "inertia": rnd.uniform(5e-4, 3e-3)}],
         "gears": [{"name": "c", "shaft": "in", "teeth": rnd.randint(18, 26), "inertia": rnd.uniform(0, 5e-4)},
                   {"name": "cl", "shaft": "lay", "teeth": rnd.randint(30, 42)}],
         "meshes": [{"gears": ["c", "cl"]}], "clutch": {"shaft": "in", "disc_inertia": rnd.uniform(2e-3, 8e-3),
                                                      "drag": {"type": "table", "temperature": [-20, 60],
                                                               "speed": [0, 300],
                                                               "torque": [[rnd.uniform(0, 2), rnd.uniform(1, 4)],
                                                                          [rnd.uniform(0, 0.5), rnd.uniform(0.2, 1)]]}},
         "output": {"shaft": "out", "speed": rnd.uniform(40, 200), "inertia": rnd.uniform(0, 5)},
         "oil": {"viscosity_40": rnd.uniform(25, 60), "viscosity_100": rnd.uniform(5, 10),
                 "temperatures": sorted(rnd.sample([-30, -10, 20, 40, 70, 90, 110], 2))},
         "synchronizers": [], "horizon": 30}
    sides = []
    for k in range(n - 1):
        g["gears"] += [{"name": "l%d" % k, "shaft": "lay", "teeth": 14 + 5 * k + rnd.randint(0, 3)},
                       {"name": "g%d" % k, "shaft": "out", "mounting": "free", "teeth": 44 - 4 * k - rnd.randint(0, 2),
                        "inertia": rnd.uniform(2e-4, 4e-3),
                        "drag": {"type": "viscous", "coefficient": rnd.uniform(0, 1e-6)}}]
        g["meshes"].append({"gears": ["l%d" % k, "g%d" % k]})
        sides.append({"speed": str(k + 1), "gear": "g%d" % k})
    sides.append({"speed": str(n), "gear": "c"})
    for j in range(0, len(sides), 2):
        g["synchronizers"].append({
            "name": "S%d" % j, "shaft": "out", "ring_inertia": rnd.uniform(3e-5, 2e-4),
            "actuation": {"shift_force": rnd.uniform(150, 450),
                          "cones": {"count": rnd.randint(1, 3), "mean_radius": rnd.uniform(0.03, 0.05),
                                    "half_angle": rnd.uniform(0.1, 0.13), "friction": rnd.uniform(0.07, 0.12),
                                    "width": rnd.uniform(0.005, 0.009)},
                          "blocker": {"chamfer_angle": rnd.uniform(0.9, 1.2), "pitch_radius": rnd.uniform(0.035, 0.055),
                                      "friction": rnd.uniform(0.05, 0.12)},
                          "limits": {"energy_per_area": 8e4, "pressure": 4e6}},
            "sides": sides[j:j + 2]})
    return g


def main():
    for f in FILES:
        check(f.split("/")[-1], json.load(open(f)))
    rnd = random.Random(20261215)
    for k in range(4):
        check("random layshaft %d" % k, random_layshaft(rnd, 4 + k % 3))
    print("gearbox-rows: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


main()
