#!/usr/bin/python3
"""coupled_check.py - the coupled model against SciPy: random friction laws, solve_ivp with events.

For each random request (a Stribeck law, or a mu(v, T) table, with a thermal model) it runs
`syncplan solve plan` and solves the same model here, independently of syncplan's method:
- the speeds, the bulk temperature and the heat by solve_ivp (DOP853, rtol 1e-12), t_s as its
  terminal event on the slip (direction -1);
- the surface temperature from Duhamel's integral with the exact kernel 1/sqrt(t - tau), by
  Gauss-Legendre quadrature after the substitution tau = t - s^2 (smooth integrand), on panels
  split at every kink of the flux (the force's table knots, the times the sliding speed or the
  surface temperature cross a knot of the friction table, t_s);
- where mu depends on the surface temperature, the flash is taken from the previous solve
  (Picard iteration on the flash history, exact quadrature each time, interpolated in sqrt(t))
  until t_s and the heat stop changing (1e-11).
Compared: t_s within 1e-6 relative, the heat W within 1e-6 relative, the peak surface
temperature within 0.1 K (the issue's bounds); the largest differences seen are printed."""
import argparse
import json
import math
import subprocess
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq, minimize_scalar

GL_X, GL_W = np.polynomial.legendre.leggauss(24)


def term_value(term, t):
    """A term at t (a number or a numpy array of times)."""
    if isinstance(term, (int, float)):
        return float(term) + 0.0 * t
    kind = term["type"]
    if kind == "constant":
        return term["value"] + 0.0 * t
    if kind == "harmonic":
        return term["amplitude"] * np.sin(term["angular_frequency"] * t + term.get("phase", 0.0))
    if kind == "polynomial":
        return sum(c * t**k for k, c in enumerate(term["coefficients"]))
    return np.interp(t, term["t"], term["value"])


def profile(p, t):
    if isinstance(p, (int, float)):
        return float(p) + 0.0 * t
    return sum(term_value(x, t) for x in p)


def table_knots(p):
    if isinstance(p, (int, float)):
        return []
    return [k for x in p if isinstance(x, dict) and x["type"] == "table" for k in x["t"]]


class Model:
    """The coupled model of api/README.md, from a request, written from the contract."""

    def __init__(self, req):
        a = req["actuation"]
        c = a["cones"]
        self.j1 = req["inertia"]["sleeve"] + req["inertia"]["ring"]
        self.j3 = req["inertia"]["gear"]
        self.w0 = req["speed"]["omega"]
        self.r = req["speed"]["gear_step"]
        self.vehicle, self.drag = req["loads"]["vehicle"], req["loads"]["drag"]
        self.force = a["shift_force"]
        link = a.get("linkage", {})
        self.scale = link.get("ratio", 1.0) * link.get("efficiency", 1.0)
        self.n, self.rm, self.alpha, self.b = c["count"], c["mean_radius"], c["half_angle"], c["width"]
        self.cone = self.n * self.rm / math.sin(self.alpha)
        self.face = math.sin(self.alpha) * 2 * math.pi * self.rm * self.b
        self.area = self.n * 2 * math.pi * self.rm * self.b
        self.fr = c["friction"]
        th = a["thermal"]
        self.oil = th["oil"]
        self.t0 = th.get("initial", self.oil)
        self.mc = th["ring"]["mass"] * th["ring"]["specific_heat"]
        self.er = th["ring"]["effusivity"]
        self.share = th["share"] if "share" in th else self.er / (self.er + th["gear"]["effusivity"])
        cool = th.get("cooling", {"coefficient": 0.0, "area": 0.0})
        self.ha = cool["coefficient"] * cool["area"]

    def axial(self, t):
        return self.scale * profile(self.force, t)

    def mu(self, v, temp, p):
        """mu at arrays (or numbers) of sliding speed, temperature and pressure."""
        f = self.fr
        if f["law"] == "stribeck":
            m = f["dynamic"] + (f["static"] - f["dynamic"]) * np.exp(
                -((v / f["stribeck_speed"]) ** f.get("exponent", 2.0)))
        elif f["law"] == "table":
            m = table_mu(f, v, temp)
        else:
            m = f["value"] + 0.0 * v
        if "temperature_factor" in f:
            tf = f["temperature_factor"]
            m = m * np.maximum(0.0, 1.0 + tf["coefficient"] * (temp - tf["reference"]))
        return m

    def torque(self, t, w1, w3, temp):
        fa = np.maximum(self.axial(t), 0.0)
        v = self.rm * np.abs(w3 - w1)
        return self.cone * fa * self.mu(v, temp, fa / self.face)


def table_mu(f, v, temp):
    """Bilinear interpolation, held at the ends (numpy's interp clamps the same way)."""
    sp, tp, val = f["speed"], f.get("temperature"), np.array(f["value"], dtype=float)
    if tp is None:
        return np.interp(v, sp, val)
    v, temp = np.broadcast_arrays(np.asarray(v, dtype=float), np.asarray(temp, dtype=float))
    i = np.clip(np.searchsorted(sp, v, side="right") - 1, 0, len(sp) - 2)
    u = np.clip((v - np.asarray(sp)[i]) / (np.asarray(sp)[i + 1] - np.asarray(sp)[i]), 0.0, 1.0)
    lo = np.array([np.interp(x, tp, val[k]) for x, k in zip(temp.ravel(), i.ravel())])
    hi = np.array([np.interp(x, tp, val[k + 1]) for x, k in zip(temp.ravel(), i.ravel())])
    out = ((1 - u.ravel()) * lo + u.ravel() * hi).reshape(v.shape)
    return out if out.shape else float(out)


class Flash:
    """The flash temperature of a flux history: exact kernel, quadrature on kink-free panels."""

    def __init__(self, model, q, kinks, t_end):
        self.model, self.q, self.t_end = model, q, t_end
        self.kinks = sorted(k for k in kinks if 0.0 < k < t_end)

    def exact(self, t):
        if t <= 0.0:
            return 0.0
        top = math.sqrt(t)
        cuts = sorted({0.0, top} | {math.sqrt(t - k) for k in self.kinks if k < t})
        total = 0.0
        for a, b in zip(cuts[:-1], cuts[1:]):
            s = 0.5 * (a + b) + 0.5 * (b - a) * GL_X
            total += 0.5 * (b - a) * float(np.dot(GL_W, self.q(t - s * s)))
        return 2.0 * total / (self.model.er * math.sqrt(math.pi))

    def spline(self, points=600):
        u = np.linspace(0.0, math.sqrt(self.t_end), points)
        return CubicSpline(u, [self.exact(x * x) for x in u])


def solve(model, flash_of, horizon):
    """The ODE with the flash given as a function of t (None: zero flash)."""
    def rhs(t, y):
        w1, w3, tb, _ = y
        temp = tb + (flash_of(t) if flash_of else 0.0)
        mc = float(model.torque(t, w1, w3, temp))
        p = mc * (w3 - w1)
        return [(mc - profile(model.vehicle, t)) / model.j1,
                (-mc - profile(model.drag, t)) / model.j3,
                (model.share * p - model.ha * (tb - model.oil)) / model.mc, p]

    def lock(t, y):
        return y[1] - y[0]
    lock.terminal, lock.direction = True, -1
    y0 = [model.w0, model.r * model.w0, model.t0, 0.0]
    sol = solve_ivp(rhs, (0.0, horizon), y0, method="DOP853", rtol=1e-12,
                    atol=[1e-12 * model.r * model.w0] * 2 + [1e-10, 1e-12], events=lock,
                    dense_output=True, max_step=horizon / 50)
    if not sol.t_events[0].size:
        return None
    return sol


def kinks_of(model, sol, t_s, temp_of):
    """Where the flux kinks: the force's and loads' knots, speed and temperature table knots."""
    ks = set(table_knots(model.force) + table_knots(model.vehicle) + table_knots(model.drag))
    f = model.fr
    grid = np.linspace(0.0, t_s, 4001)
    if f["law"] == "table":
        y = sol.sol(grid)
        v = model.rm * np.abs(y[1] - y[0])
        for knot in f["speed"]:
            for i in np.nonzero(np.diff(np.sign(v - knot)))[0]:
                ks.add(brentq(lambda t: model.rm * abs(sol.sol(t)[1] - sol.sol(t)[0]) - knot,
                              grid[i], grid[i + 1], xtol=1e-15))
        if "temperature" in f:
            temps = temp_of(grid)
            for knot in f["temperature"]:
                for i in np.nonzero(np.diff(np.sign(temps - knot)))[0]:
                    ks.add(brentq(lambda t: float(temp_of(t)) - knot, grid[i], grid[i + 1],
                                  xtol=1e-15))
    return sorted(ks)


def reference(req):
    """t_s, W and the peak surface temperature, by SciPy, with the Picard loop when needed."""
    model = Model(req)
    horizon = req.get("horizon", 60.0)
    uses_t = "temperature_factor" in model.fr or "temperature" in model.fr
    flash_spline, last = None, None
    for it in range(40):
        flash_of = (lambda t, s=flash_spline: float(s(math.sqrt(max(t, 0.0))))) if flash_spline else None
        sol = solve(model, flash_of, horizon)
        if sol is None:
            return None
        t_s = float(sol.t_events[0][0])
        work = float(sol.y_events[0][0][3])

        def temp_of(t, sol=sol, flash_spline=flash_spline):
            t = np.asarray(t, dtype=float)
            return sol.sol(t)[2] + (flash_spline(np.sqrt(t)) if flash_spline is not None else 0.0)

        def q(tau, sol=sol, flash_spline=flash_spline, t_s=t_s):
            tau = np.clip(np.atleast_1d(tau), 0.0, t_s)
            y = sol.sol(tau)
            temp = y[2] + (flash_spline(np.sqrt(tau)) if flash_spline is not None else 0.0)
            p = model.torque(tau, y[0], y[1], temp) * (y[1] - y[0])
            return model.share * p / model.area

        flash = Flash(model, q, kinks_of(model, sol, t_s, temp_of) + [t_s], 1.02 * t_s)
        new_spline = flash.spline()
        done = last is not None and abs(t_s - last[0]) <= 1e-11 * t_s and abs(work - last[1]) <= 1e-11 * work
        flash_spline, last = new_spline, (t_s, work)
        if not uses_t or done:
            break
    # the peak of T_b + flash on [0, t_s]: a grid, then the exact flash around its best point
    grid = np.linspace(0.0, t_s, 801)
    ts_grid = sol.sol(grid)[2] + flash_spline(np.sqrt(grid))
    k = int(np.argmax(ts_grid))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    res = minimize_scalar(lambda t: -(float(sol.sol(t)[2]) + flash.exact(t)), bounds=(lo, hi),
                          method="bounded", options={"xatol": 1e-12 * t_s})
    peak = max(-res.fun, float(sol.sol(t_s)[2]) + flash.exact(t_s), ts_grid[0])
    return t_s, work, peak, it + 1


def random_request(rng, stribeck):
    dyn = 200.0 * rng.uniform(0.5, 1.5)
    req = {
        "dynamics": "coupled",
        "inertia": {"sleeve": rng.uniform(0.02, 0.2), "ring": rng.uniform(5e-4, 2e-3),
                    "gear": rng.uniform(0.005, 0.05)},
        "speed": {"omega": rng.uniform(80, 300), "ring_ratio": 1.0, "gear_step": rng.uniform(1.2, 2.0)},
        "loads": {"vehicle": rng.uniform(0, 8), "drag": rng.uniform(0, 3)},
        "actuation": {
            "shift_force": [{"type": "table", "t": [0, rng.uniform(0.005, 0.03), 5],
                             "value": [0, 2 * dyn, 2 * dyn]}],
            "linkage": {"ratio": rng.uniform(1.0, 2.0), "efficiency": rng.uniform(0.85, 1.0)},
            "cones": {"count": int(rng.integers(1, 4)), "mean_radius": rng.uniform(0.03, 0.07),
                      "half_angle": math.radians(rng.uniform(6, 8)), "width": rng.uniform(0.006, 0.012)},
            "thermal": {"oil": rng.uniform(40, 100),
                        "ring": {"mass": rng.uniform(0.03, 0.1), "specific_heat": rng.uniform(380, 480),
                                 "effusivity": rng.uniform(2000, 20000)},
                        "gear": {"effusivity": rng.uniform(10000, 15000)}}},
        "samples": 0}
    if rng.uniform() < 0.5:
        req["actuation"]["thermal"]["cooling"] = {"coefficient": rng.uniform(0, 500),
                                                  "area": rng.uniform(0, 0.005)}
    if stribeck:
        mud = rng.uniform(0.07, 0.11)
        law = {"law": "stribeck", "dynamic": mud, "static": mud + rng.uniform(0.01, 0.04),
               "stribeck_speed": rng.uniform(0.2, 2.0), "exponent": rng.uniform(1.0, 2.5)}
        if rng.uniform() < 0.5:
            law["temperature_factor"] = {"coefficient": -rng.uniform(0, 3e-3), "reference": 80.0}
    else:
        ns, nt = int(rng.integers(4, 8)), int(rng.integers(3, 6))
        speeds = sorted(set(np.round(np.concatenate([[0.0], rng.uniform(0.1, 8.0, ns - 1)]), 3)))
        temps = sorted(set(np.round(np.concatenate([[20.0], rng.uniform(30, 400, nt - 1)]), 1)))
        base = rng.uniform(0.08, 0.12)
        law = {"law": "table", "speed": speeds, "temperature": temps,
               "value": [[float(base + rng.uniform(-0.02, 0.02) - 4e-5 * (t - 20)) for t in temps]
                         for _ in speeds]}
    req["actuation"]["cones"]["friction"] = law
    return req


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--syncplan", required=True)
    ap.add_argument("--count", type=int, default=12, help="cases of each kind (Stribeck, table)")
    ap.add_argument("--seed", type=int, default=19)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    worst = {"t_s": 0.0, "W": 0.0, "peak": 0.0}
    failures, cases = 0, 0
    for k in range(2 * args.count):
        req = random_request(rng, stribeck=k % 2 == 0)
        ref = reference(req)
        if ref is None:
            continue
        t_s, work, peak, iters = ref
        out = subprocess.run([args.syncplan, "solve", "plan"], input=json.dumps(req), text=True,
                             capture_output=True)
        if out.returncode != 0:
            print("case %d: syncplan refused: %s" % (k, out.stdout.strip()))
            failures += 1
            continue
        ans = json.loads(out.stdout)
        th = ans["actuation"]["thermal"]
        d_t = abs(ans["t_s"] / t_s - 1.0)
        d_w = abs(th["friction_work"] / work - 1.0)
        d_p = abs(th["surface_temperature"]["peak"] - peak)
        worst = {"t_s": max(worst["t_s"], d_t), "W": max(worst["W"], d_w), "peak": max(worst["peak"], d_p)}
        ok = d_t <= 1e-6 and d_w <= 1e-6 and d_p <= 0.1
        cases += 1
        tag = "ok" if ok else "FAIL"
        print("%s %2d %-8s t_s %.9g (rel %.1e) W %.6g J (rel %.1e) peak T_s %.4f degC (%.1e K), "
              "%d Picard" % (tag, k, req["actuation"]["cones"]["friction"]["law"], t_s, d_t, work, d_w,
                             peak, d_p, iters))
        failures += not ok
    print("coupled vs SciPy: %d cases, largest differences: t_s %.2e relative, W %.2e relative, "
          "peak T_s %.2e K; %d failed" % (cases, worst["t_s"], worst["W"], worst["peak"], failures))
    sys.exit(1 if failures or cases < args.count else 0)


if __name__ == "__main__":
    main()
