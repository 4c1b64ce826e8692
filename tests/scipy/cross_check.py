#!/usr/bin/python3
"""cross_check.py - syncplan against SciPy: random requests, eqs. (1)-(3) integrated by solve_ivp.

For each request it runs `syncplan solve plan`, rebuilds the internal torques of the chosen split
from the contract's definitions and the returned t_s, checks them against the returned torque
samples, integrates eqs. (1)-(3) with DOP853 (rtol 1e-12) piecewise between table knots, and
compares the final speeds with r*omega and every trajectory sample. It also checks eq. (17) at
t_s by scipy.integrate.quad and that no earlier root exists on a fine grid.

Every fourth request gives an actuation (shift force, linkage, cones, blocker) instead of the
control: the control is then rebuilt here as n mu R_m ratio efficiency / sin(alpha) times the
force, the cone's friction work W_c = integral of M_F (w_g - w_s) is integrated by solve_ivp as
a seventh state, and the per-area, pressure and index-torque figures are compared with it."""
import argparse
import json
import math
import subprocess
import sys
import warnings

import numpy as np
from scipy.integrate import IntegrationWarning, quad, solve_ivp

# quad warns when it cannot prove 1e-12 near table kinks; the comparisons below use 1e-10
warnings.simplefilter("ignore", IntegrationWarning)

RTOL = 1e-8


def term_value(term, t):
    if isinstance(term, (int, float)):
        return float(term)
    kind = term["type"]
    if kind == "constant":
        return term["value"]
    if kind == "harmonic":
        return term["amplitude"] * math.sin(term["angular_frequency"] * t + term.get("phase", 0.0))
    if kind == "polynomial":
        return sum(c * t**k for k, c in enumerate(term["coefficients"]))
    return float(np.interp(t, term["t"], term["value"]))


def profile(p, t):
    if isinstance(p, (int, float)):
        return float(p)
    return sum(term_value(x, t) for x in p)


def knots(p):
    if isinstance(p, (int, float)):
        return []
    return [k for x in p if isinstance(x, dict) and x["type"] == "table" for k in x["t"]]


def random_term(rng, kind, scale):
    if kind == "constant":
        return {"type": "constant", "value": rng.uniform(0, scale)}
    if kind == "harmonic":
        return {"type": "harmonic", "amplitude": rng.uniform(0.1, scale),
                "angular_frequency": rng.uniform(10, 600), "phase": rng.uniform(-math.pi, math.pi)}
    if kind == "polynomial":
        deg = int(rng.integers(0, 5))
        return {"type": "polynomial", "coefficients": [rng.uniform(-scale, scale) * 4.0**(k)
                                                        for k in range(deg + 1)]}
    n = int(rng.integers(2, 12))
    ts = np.cumsum(rng.uniform(0.002, 0.02, n)) - 0.002
    return {"type": "table", "t": [max(0.0, float(x)) for x in ts],
            "value": [float(v) for v in rng.uniform(-scale, scale, n)]}


def scale_profile(p, k):
    """The profile k * p, term by term."""
    if isinstance(p, (int, float)):
        return k * p
    out = []
    for x in p:
        if isinstance(x, (int, float)):
            out.append(k * x)
            continue
        x = dict(x)
        if x["type"] == "constant":
            x["value"] *= k
        elif x["type"] == "harmonic":
            x["amplitude"] *= k
        elif x["type"] == "polynomial":
            x["coefficients"] = [k * c for c in x["coefficients"]]
        else:
            x["value"] = [k * v for v in x["value"]]
        out.append(x)
    return out


def torque_per_shift_newton(act):
    c, l = act["cones"], act.get("linkage", {})
    return (c["count"] * c["friction"] * c["mean_radius"] / math.sin(c["half_angle"])
            * l.get("ratio", 1.0) * l.get("efficiency", 1.0))


def control_of(req):
    """The control profile: given, or produced by the actuation."""
    if "actuation" in req:
        return scale_profile(req["actuation"]["shift_force"], torque_per_shift_newton(req["actuation"]))
    return req["loads"]["control"]


def random_request(rng, i):
    kinds = ["constant", "harmonic", "polynomial", "table"]
    r1 = rng.uniform(0.8, 1.4)
    req = {
        "inertia": {"sleeve": rng.uniform(0.01, 0.1), "ring": rng.uniform(1e-4, 5e-3),
                    "gear": rng.uniform(2e-3, 0.05)},
        "speed": {"omega": rng.uniform(50, 300), "ring_ratio": r1,
                  "gear_step": max(1.0, r1) + rng.uniform(0.1, 1.0)},
        "angle0": {"sleeve": rng.uniform(-1, 1), "ring": rng.uniform(-1, 1), "gear": rng.uniform(-1, 1)},
        "split": ["constant", "uniform", "gear_steady"][i % 3],
        "samples": int(rng.integers(2, 40)),
    }
    # every kind appears in every load across the run; the control keeps a clear margin
    vehicle = [random_term(rng, "constant", 15.0), random_term(rng, kinds[i % 4], 5.0)]
    drag = [random_term(rng, kinds[(i // 4) % 4], 2.0)]
    control = [{"type": "constant", "value": rng.uniform(60, 150)},
               random_term(rng, kinds[(i // 16) % 4], 8.0)]
    if i % 5 == 0:
        vehicle = float(rng.uniform(0, 10))  # a plain number as a profile
    req["loads"] = {"vehicle": vehicle, "drag": drag, "control": control}
    if i % 4 == 3:  # the same control, produced by a shift force through cones
        act = {"linkage": {"ratio": rng.uniform(0.8, 2.0), "efficiency": rng.uniform(0.7, 1.0)},
               "cones": {"count": int(rng.integers(1, 4)), "mean_radius": rng.uniform(0.03, 0.06),
                         "half_angle": rng.uniform(0.1, 0.15), "friction": rng.uniform(0.06, 0.12),
                         "width": rng.uniform(0.005, 0.01)},
               "blocker": {"chamfer_angle": rng.uniform(0.9, 1.2), "pitch_radius": rng.uniform(0.04, 0.05),
                           "friction": rng.uniform(0.05, 0.12)}}
        act["shift_force"] = scale_profile(control, 1.0 / torque_per_shift_newton(act))
        req["actuation"] = act
        del req["loads"]["control"]
    return req


def internal_torques(req, plan):
    """The split's M_s(t), M_r(t) from the contract's definitions and the returned t_s."""
    j, s, loads = req["inertia"], req["speed"], req["loads"]
    w, r1, r = s["omega"], s["ring_ratio"], s["gear_step"]
    ts = plan["t_s"]
    pv, pr = j["sleeve"] * w * (r - 1), j["ring"] * w * (r - r1)
    split = req["split"]
    if split == "constant":
        pts = [0.0] + sorted(k for k in knots(loads["drag"]) if k < ts) + [ts]
        d1 = sum(quad(lambda t: profile(loads["drag"], t), a, b, epsabs=0, epsrel=1e-12, limit=200)[0]
                 for a, b in zip(pts, pts[1:]))
        mr0 = -d1 / ts
        ms0 = mr0 - pr / ts
        return (lambda t: ms0), (lambda t: mr0)
    if split == "uniform":
        control = control_of(req)
        ms = lambda t: pv / ts + profile(loads["vehicle"], t) - profile(control, t)
        return ms, (lambda t: ms(t) + pr / ts)
    mr = lambda t: -profile(loads["drag"], t)
    return (lambda t: mr(t) - pr / ts), mr


def close(a, b, rtol, floor):
    return abs(a - b) <= rtol * max(abs(b), floor)


def check(req, plan):
    errs = []
    j, s, a0, loads = req["inertia"], req["speed"], req["angle0"], req["loads"]
    w, r1, r = s["omega"], s["ring_ratio"], s["gear_step"]
    ts, rw = plan["t_s"], s["gear_step"] * s["omega"]
    ms, mr = internal_torques(req, plan)
    control = control_of(req)
    tr = plan["trajectory"]
    for k, t in enumerate(tr["t"]):
        if not close(tr["torque"]["sleeve_ring"][k], ms(t), 1e-10, 1.0):
            errs.append("torque.sleeve_ring[%d] %r vs %r" % (k, tr["torque"]["sleeve_ring"][k], ms(t)))
        if not close(tr["torque"]["ring_gear"][k], mr(t), 1e-10, 1.0):
            errs.append("torque.ring_gear[%d]" % k)

    def rhs(t, y):
        mv, md, mf = profile(loads["vehicle"], t), profile(loads["drag"], t), profile(control, t)
        m_s, m_r = ms(t), mr(t)
        # the seventh state: the cone's friction work, M_F times the gear-sleeve slip
        return [y[3], y[4], y[5], (m_s - mv + mf) / j["sleeve"], (m_r - m_s) / j["ring"],
                (-md - m_r) / j["gear"], mf * (y[5] - y[3])]

    cuts = sorted(set([0.0, ts] + [k for k in knots(loads["vehicle"]) + knots(loads["drag"]) +
                                    knots(control) if 0 < k < ts]))
    y = [a0["sleeve"], a0["ring"], a0["gear"], w, r1 * w, rw, 0.0]
    samples = list(tr["t"])
    got = {}
    for a, b in zip(cuts, cuts[1:]):
        inside = [t for t in samples if a <= t <= b]
        # the segment's end is always evaluated: the next segment starts from it
        sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-12 * rw,
                        t_eval=sorted(set(inside + [b])))
        if not sol.success:
            errs.append("solve_ivp: " + sol.message)
            return errs
        for idx, t in enumerate(inside):
            got[t] = sol.y[:, idx]
        y = sol.y[:, -1]
    for name, v in zip(("sleeve", "ring", "gear"), y[3:6]):
        if not close(v, rw, RTOL, 1.0):
            errs.append("final speed %s %r vs r*omega %r" % (name, v, rw))
    for k, t in enumerate(samples):
        ref = got[t]
        for i, body in enumerate(("sleeve", "ring", "gear")):
            if not close(tr["angle"][body][k], ref[i], RTOL, 1.0):
                errs.append("angle.%s[%d] %r vs %r" % (body, k, tr["angle"][body][k], ref[i]))
            if not close(tr["speed"][body][k], ref[3 + i], RTOL, 1.0):
                errs.append("speed.%s[%d] %r vs %r" % (body, k, tr["speed"][body][k], ref[3 + i]))
    # eq. (17) at t_s, and no earlier root on a fine grid of the integral of Q_c
    if "actuation" in req:
        errs += check_design(req, plan, control, cuts, y[6], got, samples)
    q = lambda t: profile(control, t) - profile(loads["vehicle"], t) - profile(loads["drag"], t)
    impulse = w * (j["sleeve"] * (r - 1) + j["ring"] * (r - r1))
    total = sum(quad(q, a, b, epsabs=0, epsrel=1e-12, limit=200)[0] for a, b in zip(cuts, cuts[1:]))
    if not close(total, impulse, 1e-10, 1.0):
        errs.append("eq. (17) at t_s: %r vs %r" % (total, impulse))
    grid = np.linspace(0, ts, 4001)
    qs = np.array([q(t) for t in grid])
    cum = np.concatenate([[0.0], np.cumsum((qs[1:] + qs[:-1]) / 2 * np.diff(grid))])
    if np.any(cum[:-40] > impulse * (1 + 1e-6)):
        errs.append("an earlier root of eq. (17) exists")
    return errs


def check_design(req, plan, control, cuts, work, states, samples):
    """The actuation's figures against the integrated work and quadrature of the force."""
    errs, act, d = [], req["actuation"], plan["actuation"]
    c, b = act["cones"], act["blocker"]
    ts = plan["t_s"]
    if not close(d["thermal"]["friction_work"], work, 1e-8, 1e-6):
        errs.append("friction_work %r vs solve_ivp %r" % (d["thermal"]["friction_work"], work))
    area = c["count"] * 2 * math.pi * c["mean_radius"] * c["width"]
    if not close(d["thermal"]["energy_per_area"], work / area, 1e-8, 1e-6):
        errs.append("energy_per_area %r vs %r" % (d["thermal"]["energy_per_area"], work / area))
    # the peak of M_F * slip bounds every sampled instant's power from above, and is reached
    powers = [profile(control, t) * (states[t][5] - states[t][3]) for t in samples]
    peak = d["thermal"]["power_per_area_peak"] * area
    if max(powers) > peak * (1 + 1e-8) + 1e-9:
        errs.append("power peak %r below a sampled power %r" % (peak, max(powers)))
    tp = d["thermal"]["peak_time"]
    if not 0 <= tp <= ts:
        errs.append("peak_time %r outside [0, t_s]" % tp)
    k = torque_per_shift_newton(act)
    force_axial = lambda t: profile(control, t) * math.sin(c["half_angle"]) / (
        c["count"] * c["friction"] * c["mean_radius"])
    f_mean = sum(quad(force_axial, a, e, epsabs=0, epsrel=1e-12, limit=200)[0]
                 for a, e in zip(cuts, cuts[1:])) / ts
    face = math.sin(c["half_angle"]) * 2 * math.pi * c["mean_radius"] * c["width"]
    if not close(d["thermal"]["pressure"]["mean"], f_mean / face, 1e-9, 1e-6):
        errs.append("pressure.mean %r vs %r" % (d["thermal"]["pressure"]["mean"], f_mean / face))
    tb = math.tan(b["chamfer_angle"])
    kb = b["pitch_radius"] * (1 - b["friction"] * tb) / (b["friction"] + tb)
    if not close(d["blocking"]["index_torque"]["mean"], kb * f_mean, 1e-9, 1e-6):
        errs.append("index_torque.mean %r vs %r" % (d["blocking"]["index_torque"]["mean"], kb * f_mean))
    kc = c["count"] * c["friction"] * c["mean_radius"] / math.sin(c["half_angle"])
    if not close(d["blocking"]["safety_min"], kc / kb, 1e-12, 1.0) or d["blocking"]["blocks"] != (kc / kb >= 1):
        errs.append("safety %r vs %r" % (d["blocking"]["safety_min"], kc / kb))
    if not close(d["control"]["torque_per_newton"] * act["linkage"]["ratio"] * act["linkage"]["efficiency"], k, 1e-14, 1.0):
        errs.append("torque_per_newton")
    return errs


def confirm_no_root(req, problem):
    """A 422 no-synchronization answer: G(t) < 0 over (0, horizon] on a fine grid, independently."""
    j, s, loads = req["inertia"], req["speed"], req["loads"]
    w, r1, r = s["omega"], s["ring_ratio"], s["gear_step"]
    impulse = w * (j["sleeve"] * (r - 1) + j["ring"] * (r - r1))
    horizon = req.get("horizon", 60.0)
    control = control_of(req)
    q = lambda t: profile(control, t) - profile(loads["vehicle"], t) - profile(loads["drag"], t)
    grid = np.linspace(0, horizon, 200001)
    qs = np.array([q(t) for t in grid])
    cum = np.concatenate([[0.0], np.cumsum((qs[1:] + qs[:-1]) / 2 * np.diff(grid))])
    errs = []
    if problem.get("type") != "/problems/no-synchronization":
        errs.append("refused: " + json.dumps(problem))
    elif np.max(cum) >= impulse * (1 - 1e-6):
        errs.append("refused as no root, but the integral reaches the impulse")
    elif not close(problem["mean_net_torque"], cum[-1] / horizon, 1e-4, 1.0):
        errs.append("mean net torque %r vs %r" % (problem["mean_net_torque"], cum[-1] / horizon))
    return errs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--syncplan", required=True)
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--seed", type=int, default=20261214)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    passed = failed = no_root = 0
    for i in range(args.count):
        req = random_request(rng, i)
        out = subprocess.run([args.syncplan, "solve", "plan"], input=json.dumps(req).encode(),
                             capture_output=True)
        answer = json.loads(out.stdout)
        if out.returncode == 1 and answer.get("status") == 422:
            errs = confirm_no_root(req, answer)
            no_root += 1
        elif out.returncode != 0:
            errs = ["exit %d: %s" % (out.returncode, out.stdout[:400])]
        else:
            errs = check(req, answer)
        if errs:
            failed += 1
            print("FAIL request %d (%s): %s\n  %s" % (i, req["split"], "; ".join(errs[:5]),
                                                       json.dumps(req)), file=sys.stderr)
        else:
            passed += 1
    print("scipy: %d requests (%d with actuation), %d of them confirmed to have no root within the horizon"
          % (args.count, sum(1 for i in range(args.count) if i % 4 == 3), no_root))
    print("scipy: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
