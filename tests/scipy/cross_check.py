#!/usr/bin/python3
"""cross_check.py - syncplan against SciPy: random requests, eqs. (1)-(3) integrated by solve_ivp.

For each request it runs `syncplan solve plan`, rebuilds the internal torques of the chosen split
from the contract's definitions and the returned t_s, checks them against the returned torque
samples, integrates eqs. (1)-(3) with DOP853 (rtol 1e-12) piecewise between table knots, and
compares the final speeds with r*omega and every trajectory sample. It also checks eq. (17) at
t_s by scipy.integrate.quad and that no earlier root exists on a fine grid."""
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
        ms = lambda t: pv / ts + profile(loads["vehicle"], t) - profile(loads["control"], t)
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
    tr = plan["trajectory"]
    for k, t in enumerate(tr["t"]):
        if not close(tr["torque"]["sleeve_ring"][k], ms(t), 1e-10, 1.0):
            errs.append("torque.sleeve_ring[%d] %r vs %r" % (k, tr["torque"]["sleeve_ring"][k], ms(t)))
        if not close(tr["torque"]["ring_gear"][k], mr(t), 1e-10, 1.0):
            errs.append("torque.ring_gear[%d]" % k)

    def rhs(t, y):
        mv, md, mf = profile(loads["vehicle"], t), profile(loads["drag"], t), profile(loads["control"], t)
        m_s, m_r = ms(t), mr(t)
        return [y[3], y[4], y[5], (m_s - mv + mf) / j["sleeve"], (m_r - m_s) / j["ring"],
                (-md - m_r) / j["gear"]]

    cuts = sorted(set([0.0, ts] + [k for k in knots(loads["vehicle"]) + knots(loads["drag"]) +
                                    knots(loads["control"]) if 0 < k < ts]))
    y = [a0["sleeve"], a0["ring"], a0["gear"], w, r1 * w, rw]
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
    for name, v in zip(("sleeve", "ring", "gear"), y[3:]):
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
    q = lambda t: profile(loads["control"], t) - profile(loads["vehicle"], t) - profile(loads["drag"], t)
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


def confirm_no_root(req, problem):
    """A 422 no-synchronization answer: G(t) < 0 over (0, horizon] on a fine grid, independently."""
    j, s, loads = req["inertia"], req["speed"], req["loads"]
    w, r1, r = s["omega"], s["ring_ratio"], s["gear_step"]
    impulse = w * (j["sleeve"] * (r - 1) + j["ring"] * (r - r1))
    horizon = req.get("horizon", 60.0)
    q = lambda t: profile(loads["control"], t) - profile(loads["vehicle"], t) - profile(loads["drag"], t)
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
    print("scipy: %d requests, %d of them confirmed to have no root within the horizon"
          % (args.count, no_root))
    print("scipy: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
