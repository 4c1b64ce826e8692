#!/usr/bin/python3
"""scipy_peer.py - the same plans solved the way a user would without syncplan: SciPy's quad and
brentq for t_s (eq. 17), the constant split's torques, and solve_ivp for the speeds; and the
coupled model of the brass example (a 20-point mu(v, T) table, the bulk and the flash by the same
25 exponentials) by solve_ivp's BDF with the slip's event, at syncplan's tolerances. Prints
microseconds per plan and for t_s alone, for each scenario, as tab-separated lines."""
import math
import os
import re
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


def flash_kernel():
    """The 25 rates and weights of core/sync_flash_kernel.h (unit span), scaled to 4 s."""
    top = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    text = open(os.path.join(top, "core", "sync_flash_kernel.h")).read()
    arrays = re.findall(r"\{([^}]*)\}", text)
    rate, weight = (np.array([float(x) for x in a.replace("\n", " ").split(",") if x.strip()])
                    for a in arrays[:2])
    return rate / 4.0, weight / 2.0


def coupled(_kind=None):
    """The brass example's first shift: t_s, the heat and the peak surface temperature."""
    j1, j3, w0, r = 4.004, 0.35, 160.0, 1.5
    rm, alpha, b, ftab = 0.08, 0.1222, 0.015, ([0, 0.015, 2], [0, 2500, 2500])
    cone, area = rm / math.sin(alpha), 2 * math.pi * rm * b
    sp, tp = np.array([0, 1, 2, 4, 8.0]), np.array([40, 100, 200, 300.0])
    mu_tab = np.array([[0.118, 0.114, 0.104, 0.090], [0.112, 0.109, 0.100, 0.087],
                       [0.107, 0.104, 0.096, 0.084], [0.101, 0.099, 0.092, 0.081],
                       [0.095, 0.093, 0.087, 0.077]])
    er, eg, mc, oil = 18850.0, 12880.0, 0.30 * 380.0, 80.0
    share = er / (er + eg)
    lam, w = KERNEL
    cf = share / (area * er * math.sqrt(math.pi))

    def mu(v, temp):
        per_speed = [np.interp(temp, tp, row) for row in mu_tab]
        return np.interp(v, sp, per_speed)

    def rhs(t, y):
        slip = y[1] - y[0]
        ts = y[2] + y[3:].sum()
        mcone = cone * np.interp(t, *ftab) * mu(rm * abs(slip), ts)
        p = mcone * slip
        return np.concatenate(([(mcone - 20.0) / j1, (-mcone - 4.0) / j3, share * p / mc],
                               -lam * y[3:] + w * cf * p))

    def lock(t, y):
        return y[1] - y[0]
    lock.terminal, lock.direction = True, -1
    y0 = np.concatenate(([w0, r * w0, oil], np.zeros(len(lam))))
    sol = solve_ivp(rhs, (0, 60), y0, method="BDF", rtol=1e-9,
                    atol=np.concatenate(([1e-12 * r * w0] * 2, [1e-5] * (1 + len(lam)))),
                    events=lock, dense_output=True)
    return sol.t_events[0][0]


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


KERNEL = None


def main():
    global KERNEL
    print("scipy\tscenario\tus_per_plan\tus_per_ts_only")
    for kind in ("constant", "3-harmonic", "1000-point table"):
        reps = 5 if kind != "constant" else 20
        print("scipy\t%s\t%.0f\t%.0f" % (kind, best_us(solve, kind, reps),
                                          best_us(first_root, kind, reps)))
    KERNEL = flash_kernel()
    us = best_us(coupled, None, 2)
    print("scipy\tcoupled\t%.0f\t%.0f" % (us, us))
    print("scipy\tshift\t%.0f\t-" % shift_us())


if __name__ == "__main__":
    main()
