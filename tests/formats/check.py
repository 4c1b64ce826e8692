#!/usr/bin/python3
"""check.py - CSV and SVG against the JSON, for every example: each CSV parses with Python's csv
module to exactly the JSON's numbers (and the control column to the request's own M_F, computed
here); each SVG is well-formed XML (xmllint), has the series its kind must have, and its plotted
points, mapped back through the plot's data-* attributes, land on the JSON's numbers to within
the 0.001 px its coordinates are printed to."""
import csv
import io
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

BIN = sys.argv[1]
TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EX = os.path.join(TOP, "api", "examples")
SVG = "{http://www.w3.org/2000/svg}"
PREFIXES = ["pareto", "sweep", "batch", "inverse", "tolerance", "gearbox", "shift", "optimize"]
# a gearbox row's text columns (names, kinds), which have no unit
GEARBOX_TEXT = ("row", "from", "to", "kind", "synchronizer", "gear", "synchronized")
GEARBOX_FIGURES = ["t_s", "friction_work", "energy_per_area", "power_per_area_peak", "pressure_max", "safety_min"]
passed = failed = 0


def ok(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL: " + what, file=sys.stderr)


def solve(ep, path, fmt):
    out = subprocess.run([BIN, "solve", "--format", fmt, ep, path], capture_output=True)
    return out.stdout


def num(field):
    return None if field == "" else float(field)


def same(a, b):
    return (a is None and b is None) or (a is not None and b is not None and a == b)


def term_value(term, t):
    if isinstance(term, (int, float)):
        return float(term)
    k = term["type"]
    if k == "constant":
        return term["value"]
    if k == "harmonic":
        return term["amplitude"] * math.sin(term["angular_frequency"] * t + term.get("phase", 0.0))
    if k == "polynomial":
        return sum(c * t ** i for i, c in enumerate(term["coefficients"]))
    ts, vs = term["t"], term["value"]
    if t <= ts[0]:
        return vs[0]
    for i in range(len(ts) - 1):
        if t <= ts[i + 1]:
            return vs[i] + (vs[i + 1] - vs[i]) * (t - ts[i]) / (ts[i + 1] - ts[i])
    return vs[-1]


def profile(p, t):
    return float(p) if isinstance(p, (int, float)) else sum(term_value(x, t) for x in p)


def control_of(req):
    if "actuation" in req:
        a = req["actuation"]
        c, l = a["cones"], a.get("linkage", {})
        k = c["count"] * c["friction"] * c["mean_radius"] / math.sin(c["half_angle"]) * l.get("ratio", 1) * l.get("efficiency", 1)
        return lambda t: k * profile(a["shift_force"], t)
    return lambda t: profile(req["loads"]["control"], t)


def check_coupled_csv(name, rows, tr):
    """A coupled plan: every column is the trajectory's own, exactly."""
    cols = [tr["t"], tr["angle"]["sleeve"], tr["angle"]["ring"], tr["angle"]["gear"],
            tr["speed"]["sleeve"], tr["speed"]["ring"], tr["speed"]["gear"],
            tr["torque"]["sleeve_ring"], tr["torque"]["ring_gear"], tr["slip"], tr["friction"],
            tr["power"]]
    if "temperature" in tr:
        cols += [tr["temperature"]["bulk"], tr["temperature"]["surface"]]
    ok(len(rows) == len(tr["t"]) and all(len(r) == len(cols) for r in rows),
       name + ": one row per instant, one column per series")
    ok(all(num(r[j]) == cols[j][i] for i, r in enumerate(rows) for j in range(len(cols))),
       name + ": CSV numbers are the JSON's")


def check_plan_csv(name, rows, plan, req, scale):
    tr = plan.get("trajectory")
    if tr is None:
        ok(len(rows) == 0, name + ": rows without a trajectory")
        return
    if plan.get("dynamics") == "coupled":
        check_coupled_csv(name, rows, tr)
        return
    cols = [tr["t"], tr["angle"]["sleeve"], tr["angle"]["ring"], tr["angle"]["gear"],
            tr["speed"]["sleeve"], tr["speed"]["ring"], tr["speed"]["gear"],
            tr["torque"]["sleeve_ring"], tr["torque"]["ring_gear"]]
    ok(len(rows) == len(tr["t"]), name + ": one row per instant")
    exact = all(num(r[j]) == cols[j][i] for i, r in enumerate(rows) for j in range(9))
    ok(exact, name + ": CSV numbers are the JSON's")
    mf = control_of(req)
    ok(all(abs(num(r[9]) - scale * mf(num(r[0]))) <= 1e-12 * max(1.0, abs(num(r[9]))) for r in rows),
       name + ": control column is the request's M_F")


def pointer_value(doc, pointer):
    """The value at a JSON Pointer of doc."""
    for tok in pointer.split("/")[1:]:
        tok = tok.replace("~1", "/").replace("~0", "~")
        doc = doc[int(tok)] if isinstance(doc, list) else doc[tok]
    return doc


def check_csv(f, ep, req, ans, text):
    name = os.path.basename(f) + " csv"
    ok(text.endswith("\r\n") or text == "", name + ": RFC 4180 CRLF line ends")
    rows = list(csv.reader(io.StringIO(text, newline="")))
    head, body = rows[0], rows[1:]
    ok(all("(" in h or h in ("reason", "plan", "status", "sample", "problem_type", "point", "admissible", "phase", "active", "feasible") + GEARBOX_TEXT
           or h.startswith("/") for h in head),
       name + ": units in the column names " + repr(head))
    ok(all("N*m" not in h and "(1)" not in h for h in head), name + ": units spelt N\u00b7m and (-) " + repr(head))
    if ep == "plan":
        check_plan_csv(name, body, ans, req, 1.0)
    elif ep == "inverse":
        inv = head.index("target_t_s (s)")
        want = [ans["target"]["t_s"], ans["scale"], ans.get("shift_force"),
                ans.get("window", {}).get("min"), ans.get("window", {}).get("max")]
        ok(head[inv:] == ["target_t_s (s)", "scale (-)", "shift_force (N)", "window_min (-)", "window_max (-)"] and
           len(body) >= 1 and all([num(x) if x else None for x in r[inv:]] == want for r in body),
           name + ": the inverse's target, scale, force and window on every row " + repr(body[:1]))
        if ans["plan"].get("trajectory") is None:
            ok(len(body) == 1 and not any(body[0][:inv]), name + ": no trajectory, one row of the inverse's figures")
        else:
            check_plan_csv(name, [r[:inv] for r in body], ans["plan"], req, ans["scale"])
    elif ep == "sweep":
        flat = ans["t_s"] if len(ans["axes"]) == 1 else [x for row in ans["t_s"] for x in row]
        reasons = ans["reasons"] if len(ans["axes"]) == 1 else [x for row in ans["reasons"] for x in row]
        ok(len(body) == len(flat), name + ": one row per point")
        ok(all(same(num(r[-2]), flat[i]) and (r[-1] or None) == reasons[i] for i, r in enumerate(body)),
           name + ": t_s and reasons are the JSON's")
    elif ep == "pareto":
        fr, n = ans["front"], len(ans["front"]["t_s"])
        ok(all(r[0] == "front" and num(r[1]) == fr["control"][i] and num(r[2]) == fr["t_s"][i] and
               num(r[3]) == fr["comfort"][i] and r[4] == "true" for i, r in enumerate(body[:n])) and len(body) == n + 2,
           name + ": the front")
        for r, key in zip(body[n:], ("paper_optimum", "optimum")):
            o = ans[key]
            ok(r[0] == key and [num(x) for x in r[1:4]] == [o["control"], o["t_s"], o["comfort"]] and
               r[4] == ("true" if o.get("admissible", True) else "false"), name + ": its " + key + " row is the JSON's")
    elif ep == "batch":
        ok(all(same(num(r[2]), (res.get("plan") or {}).get("t_s")) and int(r[1]) == res["status"]
               for r, res in zip(body, ans["results"])) and len(body) == len(ans["results"]), name + ": one row per plan")
    elif ep == "tolerance":
        col = head.index("t_s (s)")
        ok(all(same(num(r[col]), x) for r, x in zip(body, ans["samples"]["t_s"])) and len(body) == ans["count"],
           name + ": one row per sample")
        tols = req["tolerances"]
        ok(len(head) == col + 2 and all(h.startswith(t["parameter"] + " (") for h, t in zip(head[1:col], tols)) and
           head[-1] == "reason", name + ": a column per toleranced member, with its unit " + repr(head))
        for j, t in enumerate(tols):  # every sampled value within the member's tolerance
            nominal = pointer_value(req, t["parameter"])
            ok(all(nominal - t["minus"] - 1e-12 * abs(nominal) <= num(r[1 + j]) <= nominal + t["plus"] + 1e-12 * abs(nominal)
                   for r in body), name + ": " + t["parameter"] + " sampled within its tolerance")
        reasons = [r[-1].split(";") if r[-1] else [] for r in body]
        fails = ans["failures"]
        ok(sum(1 for x in reasons if x) == fails["samples"] and
           all(sum(k in x for x in reasons) == v for k, v in fails.items() if k != "samples"),
           name + ": each sample's failure reasons add up to the JSON's failures")
    elif ep == "optimize" and "front" in ans:  # a Pareto front: a row per point, the JSON's numbers
        ok(len(body) == len(ans["front"]), name + ": a row per front point")
        ok(all(same(num(r[1]), p["objectives"][0]) and same(num(r[2]), p["objectives"][1]) and
               all(same(num(r[5 + j]), x) for j, x in enumerate(p["variables"]))
               for r, p in zip(body, ans["front"])), name + ": the front's numbers are the JSON's")
    elif ep == "optimize":
        rows = [ans["objective"]] + ans["variables"] + ans["constraints"]
        ok(len(body) == len(rows), name + ": a row for the objective, each variable and constraint")
        ok(all(same(num(r[2]), x["value"]) for r, x in zip(body, rows)), name + ": the values are the JSON's")
    elif ep == "gearbox":
        check_gearbox_csv(name, head, body, ans)

    elif ep == "shift":
        tr = ans.get("trajectory")
        cols = [tr["phase"], tr["t"], tr["x"], tr["v"], tr["force"]["sleeve"], tr["force"]["lever"],
                tr["force"]["contact"], tr["speed"]["sleeve"], tr["speed"]["ring"], tr["speed"]["gear"],
                tr["ring_angle"]] if tr else []
        ok(len(body) == (len(tr["t"]) if tr else 0), name + ": one row per trajectory instant")
        ok(all(same(num(r[j]), cols[j][i]) for i, r in enumerate(body) for j in range(11)),
           name + ": every cell is the JSON's number")
        link = req["actuation"].get("linkage", {})
        rho = link.get("ratio", 1.0) * link.get("efficiency", 1.0)
        ok(all(abs(num(r[5]) * rho - num(r[4])) <= 1e-12 * max(1.0, abs(num(r[4]))) for r in body),
           name + ": the lever force is the sleeve's over ratio * efficiency")


def check_gearbox_csv(name, head, body, ans):
    ok(len(body) == len(ans["rows"]), name + ": one CSV row per matrix row")
    col = {h.split(" (")[0]: i for i, h in enumerate(head)}
    for i, (r, a) in enumerate(zip(body, ans["rows"])):
        want = {"row": str(i), "from": a["from"], "to": a["to"], "kind": a["kind"], "synchronizer": a["synchronizer"],
                "gear": a["gear"], "synchronized": a["synchronized"],
                "problem_type": a["error"]["type"] if "error" in a else ""}
        nums = {"skip": a["skip"], "oil_temperature": a["oil_temperature"], "viscosity": a["viscosity"],
                "speed_sleeve": a["speed"]["sleeve"], "speed_gear": a["speed"]["gear"],
                "speed_difference": a["speed"]["difference"], "reflected_inertia": a["reflected_inertia"],
                "drag_torque": a["drag_torque"], "status": a["status"]}
        nums.update({k: a[k] for k in GEARBOX_FIGURES})
        ok(all(r[col[k]] == v for k, v in want.items()), "%s row %d: its text columns" % (name, i))
        ok(all(same(num(r[col[k]]), v) for k, v in nums.items()), "%s row %d: numbers exactly the JSON's" % (name, i))


def series_points(root, label):
    """(x, y) in data units of a named series, through its plot's mapping."""
    for plot in root.iter(SVG + "g"):
        if plot.get("class") != "plot":
            continue
    plots = [g for g in root.iter(SVG + "g") if g.get("class") == "plot"]
    for s in root.iter(SVG + "g"):
        if s.get("data-series") != label:
            continue
        pts = []
        for pl in s.iter(SVG + "polyline"):
            pts += [tuple(map(float, p.split(","))) for p in pl.get("points").split()]
        return plots, pts
    return plots, None


def to_data(plot, x, y):
    g = {k: float(plot.get("data-" + k)) for k in ("left", "top", "width", "height", "x-min", "x-max", "y-min", "y-max")}
    dx = g["x-min"] + (x - g["left"]) / g["width"] * (g["x-max"] - g["x-min"])
    dy = g["y-min"] + (g["top"] + g["height"] - y) / g["height"] * (g["y-max"] - g["y-min"])
    tol_x = 0.002 / g["width"] * (g["x-max"] - g["x-min"])
    tol_y = 0.002 / g["height"] * (g["y-max"] - g["y-min"])
    return dx, dy, tol_x, tol_y


def frames(root):
    """The plot frames (x0, y0, x1, y1): each plot's first rect."""
    out = []
    for g in root.iter(SVG + "g"):
        if g.get("class") == "plot":
            r = g.find(SVG + "rect")
            x, y, w, h = (float(r.get(k)) for k in ("x", "y", "width", "height"))
            out.append((x, y, x + w, y + h))
    return out


def check_figure_text(name, ep, ans, plan, root):
    """What a figure must say: the JSON's warnings, legends outside the data, units, whole-number
    ticks where the axis counts, refused plans by index, clipped points noted."""
    svg_text = "".join(root.itertext())
    ok("N*m" not in svg_text and "(1)" not in svg_text, name + ": units spelt N\u00b7m, no (1)")
    fr = frames(root)
    for g in root.iter(SVG + "g"):
        if g.get("class") == "legend":
            r = g.find(SVG + "rect")
            if r is not None:  # a boxed legend: its box
                x, y, w = float(r.get("x")), float(r.get("y")), float(r.get("width"))
                ok(all(x >= f[2] or x + w <= f[0] or y >= f[3] for f in fr), name + ": legend outside the data")
            else:  # a row of entries (the kit's): each text's box, 12 px high above its baseline
                for t in g.iter(SVG + "text"):
                    x, y = float(t.get("x")), float(t.get("y"))
                    ok(all(x >= f[2] or y <= f[1] or y - 12 >= f[3] for f in fr),
                       name + ": legend entry %r outside the data" % t.text)
    warns = (plan or {}).get("warnings", []) if ep in ("plan", "inverse") else \
        ans.get("warnings", []) if ep == "shift" else []
    drawn = {g.get("data-code"): g for g in root.iter(SVG + "g") if g.get("class") == "warning"}
    for w in warns:
        g = drawn.get(w["code"])
        ok(g is not None and w["message"][:40] in " ".join(g.itertext()),
           name + ": warning %s written on the figure" % w["code"])
    ok(len(drawn) == len(warns), name + ": %d warnings drawn for %d" % (len(drawn), len(warns)))
    if ep == "batch":
        refused = [i for i, r in enumerate(ans["results"]) if r["status"] != 200]
        legend = " ".join(t for g in root.iter(SVG + "g") if g.get("class") == "legend" for t in g.itertext())
        ok(all(("plan %d " % i) in legend for i in refused) and (refused or "none" in legend),
           name + ": legend names the refused plans %r: %r" % (refused, legend))
        s = next(g for g in root.iter(SVG + "g") if g.get("data-series") == "t_s")
        ok(s.find(SVG + "polyline") is None, name + ": plans as points, not joined")
    if ep in ("batch", "tolerance"):
        cls = "tick-x" if ep == "batch" else "tick-y"
        ticks = [t.text for t in root.iter(SVG + "text") if t.get("class") == cls]
        ok(ticks and all(float(t) == int(float(t)) for t in ticks), name + ": whole-number ticks %r" % ticks)
    if ep == "pareto":
        plot = next(g for g in root.iter(SVG + "g") if g.get("class") == "plot")
        ymax = float(plot.get("data-y-max"))
        above = sum(1 for t in ans["front"]["t_s"] if t > ymax)
        notes = " ".join(t for e in root.iter(SVG + "text") if e.get("class") == "note" for t in e.itertext())
        ok(above == 0 or ("%d of %d front points" % (above, len(ans["front"]["t_s"]))) in notes,
           name + ": %d clipped front points noted: %r" % (above, notes))


def check_svg(f, ep, ans, data):
    name = os.path.basename(f) + " svg"
    lint = subprocess.run(["xmllint", "--noout", "-"], input=data, capture_output=True)
    ok(lint.returncode == 0, name + ": xmllint: " + lint.stderr.decode()[:200])
    root = ET.fromstring(data)
    if ep == "gearbox":  # a matrix: 800 wide, as tall as its shifts need
        ok(root.get("width") == "800" and int(root.get("height")) >= 150, name + ": 800 wide")
        check_gearbox_svg(name, root, ans)
        return
    tall = ep in ("plan", "inverse", "shift")  # a plan's or shift's figure grows with its warnings
    ok(root.get("width") == "800" and (tall or root.get("height") == "500"), name + ": 800 x 500")
    ok(b"<script" not in data and b"@import" not in data and b"href=\"http" not in data, name + ": nothing external")
    plan = ans.get("plan", ans) if ep in ("plan", "inverse") else None
    coupled = plan is not None and plan.get("dynamics") == "coupled"
    loads = ["M_v vehicle", "M_d drag"] + ([] if coupled else ["M_F control"])
    want = {"plan": ["speed sleeve", "speed ring", "speed gear", "M_s sleeve_ring"] + loads,
            "inverse": ["speed sleeve", "M_F control", "M_v vehicle", "M_d drag", "M_s sleeve_ring"],
            "pareto": ["front", "paper optimum", "weighted optimum"],
            "tolerance": ["histogram"], "batch": ["t_s", "refused"], "optimize": ["variables", "constraints"],
            "shift": ["phases", "force at the sleeve (actuator)", "contact force (mechanism)"]}
    if plan is not None and "actuation" in plan:
        want[ep] = want[ep] + ["slip power"]
        if plan["actuation"].get("blocking", {}).get("safety_min") is not None:
            want[ep] = want[ep] + ["blocking safety S = M_F/T_i", "S = 1: the sleeve clashes below"]
    if ep == "shift":
        want["shift"] += ["second bump over the position"] if "second_bump_distribution" in ans else \
            ["speed sleeve", "speed ring", "speed gear"]
        if ans.get("sync_force_peak", {}).get("force") is not None:
            want["shift"].append("sync force peak")
        if (ans.get("second_bump") or {}).get("contact"):
            want["shift"].append("second bump peak")
        if "trajectory" not in ans:
            return
    if ep == "optimize" and "front" in ans:  # the front, its ends, the request's design, warnings
        want["optimize"] = ["front"] + ["end: least " + f for f in ans["objective"]["minimize"]]
        want["optimize"] += ["the request's design"] if ans["before"] is not None else []
        codes = {g.get("data-code") for g in root.iter(SVG + "g") if g.get("class") == "warning"}
        ok(codes == {w["code"] for w in ans["warnings"]}, name + ": every warning drawn %r" % codes)
        units = [f + " (" + ("-" if u == "1" else u.replace("^2", "\u00b2")) + ")"
                 for f, u in zip(ans["objective"]["minimize"], ans["objective"]["units"])]
        text = "".join(root.itertext())
        ok(all(u in text for u in units), name + ": axes with units %r" % units)
        ok(len(series_points(root, "front")[1] or []) == len(ans["front"]), name + ": every front point drawn")
    if ep == "sweep":
        want["sweep"] = ["t_s"] if len(ans["axes"]) == 1 else ["t_s heat map"]
        if "shift" in ans and len(ans["axes"]) == 1:
            want["sweep"] = ["sync force peak", "second bump peak", "shift time"]
    check_figure_text(name, ep, ans, plan, root)
    if plan is not None and "trajectory" not in plan:
        if not coupled:  # samples 0: drawn anyway, from the plan resolved at the figure's instants
            labels = {g.get("data-series") for g in root.iter(SVG + "g")}
            ok(all(w in labels for w in want[ep]), name + ": samples 0 still drawn: %r" % want[ep])
            pts = series_points(root, "speed sleeve")[1] or []
            ok(len(pts) > 100, name + ": samples 0 drawn at many instants (%d)" % len(pts))
        return
    labels = {g.get("data-series") for g in root.iter(SVG + "g")}
    ok(all(w in labels for w in want[ep]), name + ": series %r in %r" % (want[ep], labels))
    # points back to the JSON's numbers
    if plan is not None:
        plots, pts = series_points(root, "speed sleeve")
        xs, ys = plan["trajectory"]["t"], plan["trajectory"]["speed"]["sleeve"]
    elif ep == "sweep" and len(ans["axes"]) == 1 and "shift" in ans:
        plots, pts = series_points(root, "second bump peak")
        pairs = [(x, y) for x, y in zip(ans["axes"][0]["values"], ans["shift"]["second_bump_peak"]) if y is not None]
        xs, ys = [p[0] for p in pairs], [p[1] for p in pairs]
    elif ep == "sweep" and len(ans["axes"]) == 1:
        plots, pts = series_points(root, "t_s")
        pairs = [(x, y) for x, y in zip(ans["axes"][0]["values"], ans["t_s"]) if y is not None]
        xs, ys = [p[0] for p in pairs], [p[1] for p in pairs]
    elif ep == "pareto":
        plots, pts = series_points(root, "front")
        xs, ys = ans["front"]["comfort"], ans["front"]["t_s"]
    elif ep == "shift":  # the force-travel curve, the travel in mm
        plots, pts = series_points(root, "contact force (mechanism)")
        xs = [1e3 * x for x in ans["trajectory"]["x"]]
        ys = ans["trajectory"]["force"]["contact"]
        ok(all(w["code"] in data.decode() for w in ans["warnings"]), name + ": every warning shown")
    else:
        return
    plot = plots[0]
    inside = [(x, y) for x, y in zip(xs, ys)]
    back = [to_data(plot, x, y) for x, y in pts]
    ok(len(back) == len(inside), name + ": one point per value (%d vs %d)" % (len(back), len(inside)))
    ok(all(abs(bx - x) <= tx and abs(by - y) <= ty for (bx, by, tx, ty), (x, y) in zip(back, inside)),
       name + ": plotted points map back to the JSON")


def check_gearbox_svg(name, root, ans):
    """Every row's every figure is a cell of the matrix whose data-* hold the JSON's value and
    share of its limit, marked over exactly when the share is above 1; heads name the units and
    the oil temperatures; the colour scale is there."""
    cells = {}
    for r in root.iter(SVG + "rect"):
        if r.get("data-row") is not None:
            cells[(int(r.get("data-row")), r.get("data-figure"))] = r
    ok(len(cells) == len(ans["rows"]) * len(GEARBOX_FIGURES), name + ": one cell per row and figure")
    for i, a in enumerate(ans["rows"]):
        for f in GEARBOX_FIGURES:
            c = cells.get((i, f))
            if c is None:
                ok(False, "%s: no cell for row %d %s" % (name, i, f))
                continue
            share = a["limit_share"].get(f)
            value = None if c.get("data-value") is None else float(c.get("data-value"))
            ok(same(value, a[f]), "%s: row %d %s value %r vs %r" % (name, i, f, value, a[f]))
            got = None if c.get("data-share") is None else float(c.get("data-share"))
            ok(same(got, share), "%s: row %d %s share" % (name, i, f))
            want = "no-plan" if a["status"] != 200 else "no-limit" if share is None else "over" if share > 1 else "within"
            ok(c.get("class") == want, "%s: row %d %s is %s, not %s" % (name, i, f, c.get("class"), want))
    text = " ".join("".join(t.itertext()) for t in root.iter(SVG + "text"))
    temps = (ans.get("oil") or {}).get("temperatures", [])
    ok(all(("%g \u00b0C" % t) in text for t in temps), name + ": the oil temperatures in the heads")
    ok(all(u in text for u in ("t_s (s)", "heat (J)", "kJ/m\u00b2", "MPa", "blocking safety (1)")), name + ": units in the heads")
    ok(any(g.get("class") == "colour-scale" for g in root.iter(SVG + "g")), name + ": the colour scale")


def main():
    if shutil.which("xmllint") is None:
        print("formats: FAIL: xmllint is not installed (tests/deps.sh installs libxml2-utils)", file=sys.stderr)
        sys.exit(1)
    for fn in sorted(os.listdir(EX)):
        if not fn.endswith(".json"):
            continue
        f = os.path.join(EX, fn)
        ep = next((p for p in PREFIXES if fn.startswith(p)), "plan")
        req = json.load(open(f))
        ans = json.loads(solve(ep, f, "json"))
        check_csv(f, ep, req, ans, solve(ep, f, "csv").decode())
        check_svg(f, ep, ans, solve(ep, f, "svg"))
    print("formats-py: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


main()
