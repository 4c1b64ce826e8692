#!/usr/bin/python3
"""scipy_peer.py - the same plans solved the way a user would without syncplan: SciPy's quad and
brentq for t_s (eq. 17), the constant split's torques, and solve_ivp for the speeds. Prints
microseconds per plan and for t_s alone, for each scenario, as tab-separated lines."""
import math
import time
import warnings

import numpy as np
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq

warnings.simplefilter("ignore")  # quad's round-off notices near table kinks

JV, JR, JD, W, R1, R = 0.05, 0.001, 0.01, 100.0, 1.2, 1.5
IMPULSE = W * (JV * (R - 1) + JR * (R - R1))
TT = np.arange(1000) * 1e-4
TV = 1.0 + 0.3 * np.sin(0.05 * np.arange(1000))


def loads(kind):
    if kind == "constant":
        return (lambda t: 5.0), (lambda t: 1.0), (lambda t: 60.0)
    if kind == "3-harmonic":
        return ((lambda t: 5.0 + 8 * math.sin(150 * t + 0.3) + 4 * math.sin(420 * t - 1)
                 + 2 * math.sin(1100 * t + 2)), (lambda t: 1.0), (lambda t: 60.0))
    return (lambda t: 5.0), (lambda t: float(np.interp(t, TT, TV))), (lambda t: 60.0)


def first_root(kind):
    mv, md, mf = loads(kind)
    q = lambda t: mf(t) - mv(t) - md(t)
    g = lambda t: quad(q, 0, t, limit=200)[0] - IMPULSE
    # bracket the first root by stepping, then Brent
    h, t = 1e-3, 0.0
    while g(t + h) < 0:
        t += h
    return brentq(g, t, t + h, xtol=1e-15)


def solve(kind):
    mv, md, mf = loads(kind)
    ts = first_root(kind)
    mr = -quad(md, 0, ts, limit=200)[0] / ts
    ms = mr - JR * W * (R - R1) / ts

    def rhs(t, y):
        return [(ms - mv(t) + mf(t)) / JV, (mr - ms) / JR, (-md(t) - mr) / JD]

    sol = solve_ivp(rhs, (0, ts), [W, R1 * W, R * W], method="DOP853", rtol=1e-12, atol=1e-9,
                    t_eval=np.linspace(0, ts, 101))
    return ts, sol.y[:, -1]


def best_us(f, kind, reps):
    f(kind)
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(reps):
            f(kind)
        best = min(best, (time.perf_counter() - t0) / reps)
    return best * 1e6


def shift_us():
    """One whole shift (the single-cone example) by tests/scipy/shift_model.py: the contract's
    equations integrated by solve_ivp with events, phase 3 by quad and brentq."""
    import json
    import os
    import sys
    top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    sys.path.insert(0, os.path.join(top, "tests", "scipy"))
    from shift_model import Shift
    req = json.load(open(os.path.join(top, "api", "examples", "shift-single-cone.json")))
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        Shift(req).run()
        best = min(best, time.perf_counter() - t0)
    return best * 1e6


def main():
    print("scipy\tscenario\tus_per_plan\tus_per_ts_only")
    for kind in ("constant", "3-harmonic", "1000-point table"):
        reps = 5 if kind != "constant" else 20
        print("scipy\t%s\t%.0f\t%.0f" % (kind, best_us(solve, kind, reps),
                                          best_us(first_root, kind, reps)))
    print("scipy\tshift\t%.0f\t-" % shift_us())


if __name__ == "__main__":
    main()
