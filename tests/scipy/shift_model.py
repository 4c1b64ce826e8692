"""shift_model.py - the whole shift of api/README.md integrated by SciPy, independently of the C.

Written from the contract's equations ("POST /v1/shift"), not from syncplan's code: solve_ivp
(DOP853, rtol 1e-12) between events, each event a terminal event function (positions, the
detent's breakpoints, the sleeve's speed reaching 0, the rest's end, the ring's stops, the
film, the slip, a contact opening or closing), phase 3 from eq. (17) by quadrature and brentq.
Shift(request).run() returns the phases (start, end, x, peak force) and the headline figures.
"""
import math

import numpy as np
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq, minimize_scalar

RTOL = 1e-12
X, V, WS, WR, WG, PHI, S, FILM = range(8)
NAMES = ["free_travel", "presynchronization", "blocking", "unblocking", "free_fly",
         "second_bump", "engagement"]


class Profile:
    """A torque, force or position profile: a number or terms (constant, harmonic, polynomial,
    table), evaluated at the time t (s) since neutral."""

    def __init__(self, spec):
        if spec is None:
            spec = []
        self.terms = [{"type": "constant", "value": spec}] if isinstance(spec, (int, float)) \
            else [t if isinstance(t, dict) else {"type": "constant", "value": t} for t in spec]

    def __call__(self, t):
        v = 0.0
        for term in self.terms:
            k = term["type"]
            if k == "constant":
                v += term["value"]
            elif k == "harmonic":
                v += term["amplitude"] * math.sin(term["angular_frequency"] * t + term.get("phase", 0.0))
            elif k == "polynomial":
                v += sum(c * t ** i for i, c in enumerate(term["coefficients"]))
            else:
                v += float(np.interp(t, term["t"], term["value"]))
        return v

    def knots_after(self, t):
        ks = [k for term in self.terms if term["type"] == "table" for k in term["t"] if k > t]
        return min(ks) if ks else math.inf


class Detent:
    """F_d(x): none, geometry, peak or table; pieces between breakpoints (README)."""

    def __init__(self, d):
        self.d = d or {"type": "none"}
        k = self.d["type"]
        if k == "geometry":
            o = self.d.get("offset", 0.0)
            self.breaks = [o, o + self.d["depth"] / math.tan(self.d["flank_angle"])]
        elif k == "peak":
            o, w = self.d.get("offset", 0.0), self.d["notch_width"]
            self.breaks = [o - w / 2, o + w / 2]
        elif k == "table":
            self.breaks = list(self.d["x"])
        else:
            self.breaks = []

    def piece(self, x):
        return sum(1 for b in self.breaks if b <= x)

    def force(self, p, x):
        """Piece p's formula at x (a number or a NumPy array)."""
        d, k = self.d, self.d["type"]
        zero = 0.0 * x
        if k == "geometry":
            if p == 0:
                return zero
            fk, ks, phi, mu = d["preload"], d.get("stiffness", 0.0), d["flank_angle"], d["friction"]
            if p == 1:
                return (fk + ks * (x - d.get("offset", 0.0)) * math.tan(phi)) * math.tan(phi + math.atan(mu))
            return zero + mu * (fk + ks * d["depth"])
        if k == "peak":
            if p != 1:
                return zero
            return d["peak_force"] * np.sin(2 * math.pi * (x - d.get("offset", 0.0)) / d["notch_width"])
        if k == "table":
            xs, fs = d["x"], d["force"]
            if p == 0:
                return zero + fs[0]
            if p >= len(xs):
                return zero + fs[-1]
            return fs[p - 1] + (fs[p] - fs[p - 1]) * (x - xs[p - 1]) / (xs[p] - xs[p - 1])
        return zero

    def next_break(self, x):
        bs = [b for b in self.breaks if b > x]
        return min(bs) if bs else math.inf

    def max_over(self, a, b):
        """The largest force over [a, b] the sleeve covered: each piece on a fine grid, its ends
        included (the left end of a piece is where it starts, the right its limit)."""
        edges = [a] + [q for q in self.breaks if a < q < b] + [b]
        best = self.force(self.piece(a), a)
        for lo, hi in zip(edges[:-1], edges[1:]):
            p = self.piece(lo)
            best = max(best, float(np.max(self.force(p, np.linspace(lo, hi, 200001)))))
        return best


class Shift:
    def __init__(self, req):
        self.req = req
        sh, act = req["shift"], req["actuation"]
        self.sh = sh
        self.jv, self.jr, self.jd = (req["inertia"][k] for k in ("sleeve", "ring", "gear"))
        sp = req["speed"]
        self.omega, self.r1, self.r = sp["omega"], sp["ring_ratio"], sp["gear_step"]
        self.mv, self.md = Profile(req["loads"]["vehicle"]), Profile(req["loads"]["drag"])
        link = act.get("linkage", {})
        self.rho = link.get("ratio", 1.0) * link.get("efficiency", 1.0)
        c = act["cones"]
        self.kcone = c["count"] * c["friction"] * c["mean_radius"] / math.sin(c["half_angle"])
        self.cones = c
        b = act["blocker"]
        self.blocker = b
        self.m, self.c = sh["mass"], sh.get("damping", 0.0)
        a = sh.get("actuator", {"type": "force"})
        self.position = a["type"] == "position"
        if self.position:
            self.target, self.ka, self.ca = Profile(a["target"]), a["stiffness"], a.get("damping", 0.0)
        else:
            self.shift_force = Profile(act["shift_force"])
        self.detent = Detent(sh.get("detent"))
        pre = sh.get("presync", {})
        self.phi_i, self.phi0 = pre.get("index_angle", 0.0), pre.get("ring_angle", 0.0)
        self.film = pre.get("oil_film")
        dog = sh["dog"]
        self.dog = dog
        self.pitch = dog["pitch"] if "pitch" in dog else 2 * math.pi / dog["teeth"]
        self.xc = sh["cone_gap"]
        self.xb = self.xc + sh["blocker_gap"]
        self.hb = sh["blocker_depth"]
        self.xd = self.xb + self.hb + dog["gap"]
        self.travel = sh["travel"]
        self.share = sh.get("bump_share", 1 / 3)
        self.horizon = req.get("horizon", 60.0)

    # ---- forces ------------------------------------------------------------------------------
    def F(self, t, y):
        if self.position:
            return self.ka * (self.target(t) - y[X]) - self.ca * y[V]
        return self.rho * self.shift_force(t)

    def knot_after(self, t):
        drive = self.target if self.position else self.shift_force
        return min(drive.knots_after(t), self.mv.knots_after(t), self.md.knots_after(t), self.horizon)

    # ---- the equations of each mode (README) ------------------------------------------------
    def deriv(self, m, t, y):
        dy = np.zeros(8)
        mv, md = self.mv(t), self.md(t)
        fd = self.detent.force(m["piece"], y[X])
        fnet = self.F(t, y) - self.c * y[V] - fd
        a, n = fnet / self.m, 0.0
        ph = m["phase"]
        if ph in (1, 2):
            fp = max(fd, 0.0) if ph == 2 else 0.0
            mp = self.kcone * fp if m["cone"] else 0.0
            js = self.jv + (self.jr if m["ring"] != "free" else 0.0)
            dy[WS] = ((mp if m["ring"] == "index" else 0.0) - mv) / js
            if m["ring"] == "free":
                dy[WR] = mp / self.jr
                dy[PHI] = y[WR] - y[WS]
            else:
                dy[WR] = dy[WS]
            dy[WG] = (-mp - md) / self.jd
            if ph == 2 and m["film"]:
                dy[FILM] = fp
        elif ph in (4, 6):
            js, jb, R, tn, k = m["js"], m["jb"], m["R"], m["tan"], m["k"]
            J = js * jb / (js + jb)
            E = md / jb - mv / js
            q = m.get("q", 1)
            if m["contact"] and not m["rest"]:
                a = (fnet + q * (J / k) * E) / (self.m + J * tn / (k * R))
                n = J / (k * R) * (a * tn - q * R * E)
                dy[WS] = (q * k * n - mv) / js
                dy[WG] = (-q * k * n - md) / jb
            elif m["contact"]:
                n = -q * (J / k) * E
                dy[WS] = dy[WG] = -(mv + md) / (js + jb)
            else:
                dy[WS] = -mv / js
                dy[WG] = -md / jb
            dy[S] = R * (y[WS] - y[WG])
            if ph == 4:
                dy[WR] = dy[WG]
                dy[PHI] = y[WG] - y[WS]
            else:
                dy[WR] = dy[WS]
        elif ph == 5:
            j1 = self.jv + self.jr
            dy[WS] = dy[WR] = -mv / j1
            dy[WG] = -md / self.jd
        else:
            j = self.jv + self.jr + self.jd
            dy[WS] = dy[WR] = dy[WG] = -(mv + md) / j
        if not m["rest"]:
            dy[X], dy[V] = y[V], a
        return dy, n

    def accel_at_rest(self, m, t, y):
        mm = dict(m, rest=False)
        yy = np.array(y, float)
        yy[V] = 0.0
        return self.deriv(mm, t, yy)[0][V]

    def contact_force(self, m, t, y):
        if m["rest"]:
            return max(self.F(t, y), 0.0)
        fd = self.detent.force(m["piece"], y[X])
        if m.get("contact"):
            return fd + self.deriv(m, t, y)[1]
        return fd

    def gap(self, m, y, which):
        """The sleeve tooth lies between dog teeth n and n + 1 (n P <= s < (n + 1) P): the gap
        of the face below it (which 0, q = +1) or above it (which 1, q = -1)."""
        tn, P, n = m["tan"], m.get("P", 0.0), m.get("cell", 0)
        a = y[X] - m["x0"]
        return y[S] - n * P - a * tn if which == 0 else (n + 1) * P - y[S] - a * tn

    # ---- the event loop ------------------------------------------------------------------
    def events(self, m):
        ev = []

        def add(f, direction, name):
            g = (lambda t, y, f=f: f(t, y))
            g.terminal, g.direction, g.name = True, direction, name
            ev.append(g)
        if not m["rest"]:
            add(lambda t, y: y[X] - m["x_end"], 1, "end")
            nb = self.detent.next_break(m["x_start"])
            if nb < m["x_end"]:
                add(lambda t, y, nb=nb: y[X] - nb, 1, "break")
            add(lambda t, y: y[V], -1, "stop")
        else:
            add(lambda t, y: self.accel_at_rest(m, t, y), 1, "resume")
        if m["phase"] in (1, 2) and m["ring"] == "free":
            add(lambda t, y: y[PHI] - self.phi_i, 1, "ring_up")
            add(lambda t, y: y[PHI] + self.phi_i, -1, "ring_low")
        if m["phase"] == 2:
            if m["film"]:
                if "delay" in self.film:
                    add(lambda t, y: t - m["grip_at"], 1, "film")
                else:
                    add(lambda t, y: y[FILM] - self.film_impulse, 1, "film")
            if m["cone"]:
                add(lambda t, y: y[WG] - y[WR], -1, "slip")
        if m["phase"] in (4, 6):
            if m["contact"]:
                add(lambda t, y: self.deriv(m, t, y)[1], -1, "separate")
            else:
                m["cell"] = math.floor(self.y_leg[S] / m["P"]) if m["phase"] == 6 else 0
                add(lambda t, y: self.gap(m, y, 0), -1, "gap_low")
                if m["phase"] == 6:
                    add(lambda t, y: self.gap(m, y, 1), -1, "gap_high")
        return ev

    def settle(self, m, t, y):
        """v = 0: rest when the sleeve would not move forward; a face that would pull lets go
        (moving off, the force of the moving contact; staying, the force that holds the body)."""
        m["rest"] = False
        a = self.accel_at_rest(m, t, y)
        if m.get("contact"):
            y0 = np.where(np.arange(8) == V, 0.0, y)
            n = self.deriv(dict(m, rest=a <= 0), t, y0)[1]
            if not n >= 0:
                m["contact"] = False
                a = self.accel_at_rest(m, t, y)
        if a <= 0:
            m["rest"] = True
            if m.get("contact"):
                w = (m["js"] * y[WS] + m["jb"] * y[WG]) / (m["js"] + m["jb"])
                y[WS] = y[WG] = w
                y[WR] = w if m["phase"] == 4 else y[WS]
                if m["phase"] == 6:
                    self.stall = True

    def impact(self, m, y, q):
        js, jb, R, tn, k = m["js"], m["jb"], m["R"], m["tan"], m["k"]
        J = js * jb / (js + jb)
        w = y[V] * tn - q * R * (y[WS] - y[WG])
        p = 0.0
        m["contact"], m["q"], m["rest"] = True, q, False
        if w > 0:
            p = w / (R * k / J + tn / self.m)
            v = y[V] - p / self.m
            if v >= 0:
                y[V] = v
                y[WS] += q * k * p / js
                y[WG] -= q * k * p / jb
            else:
                p = J * abs(y[WS] - y[WG]) / k
                y[V] = 0.0
                wl = (js * y[WS] + jb * y[WG]) / (js + jb)
                y[WS] = y[WG] = wl
            y[WR] = y[WG] if m["phase"] == 4 else y[WS]
        if y[V] <= 0:
            y[V] = 0.0
            self.settle(m, self.t, y)
        return p

    def run_phase(self, m, x_end):
        """Integrates until x = x_end (True) or the horizon (False); the phase's peak."""
        m["x_end"] = x_end
        peak = -math.inf
        t, y = self.t, self.y
        while True:
            m["piece"] = self.detent.piece(y[X])
            m["x_start"] = y[X]
            peak = max(peak, self.contact_force(m, t, y))
            self.y_leg = y
            ev = self.events(m)
            t_stop = self.knot_after(t)
            if t >= self.horizon:
                self.t, self.y = t, y
                return False, peak
            sol = solve_ivp(lambda tt, yy: self.deriv(m, tt, yy)[0], (t, t_stop), y,
                            method="DOP853", rtol=RTOL, atol=self.atol, events=ev,
                            dense_output=True)
            hit = [i for i, te in enumerate(sol.t_events) if len(te)]
            t1 = min(sol.t_events[i][0] for i in hit) if hit else sol.t[-1]
            y1 = np.array(sol.sol(t1)) if hit else sol.y[:, -1].copy()
            # the contact force's largest over this stretch: moving without contact, the
            # detent over the ground covered; else a fine grid and a bounded search
            if not m["rest"] and not m.get("contact"):
                peak = max(peak, self.detent.max_over(y[X], y1[X]))
            elif t1 > t:
                ts = np.linspace(t, t1, 401)
                cs = [self.contact_force(m, tt, sol.sol(tt)) for tt in ts]
                i = int(np.argmax(cs))
                peak = max(peak, cs[i], self.contact_force(m, t1, y1))
                lo, hi = ts[max(i - 1, 0)], ts[min(i + 1, 400)]
                if hi > lo:
                    r = minimize_scalar(lambda tt: -self.contact_force(m, tt, sol.sol(tt)),
                                        bounds=(lo, hi), method="bounded",
                                        options={"xatol": 1e-14 * max(abs(hi), 1e-300)})
                    peak = max(peak, -r.fun)
            t, y = t1, y1
            if not hit:
                continue  # a profile's point or the horizon
            names = {ev[i].name for i in hit}
            if names & {"ring_up", "ring_low"}:
                up = "ring_up" in names
                w = (self.jv * y[WS] + self.jr * y[WR]) / (self.jv + self.jr)
                y[WS] = y[WR] = w
                y[PHI] = self.phi_i if up else -self.phi_i
                m["ring"] = "index" if up else "back"
                if up and self.index_time is None:
                    self.index_time = t
            if "film" in names:
                m["film"] = False
                m["cone"] = y[WG] > y[WR]
                self.grip_time = t
            if "slip" in names:
                m["cone"] = False
            if m["phase"] == 2 and m["cone"] and m["ring"] == "back":
                m["ring"] = "free"
            if "break" in names:
                y[X] = self.detent.next_break(m["x_start"])
            if "separate" in names:
                m["contact"] = False
                if m["rest"]:
                    self.t = t
                    self.settle(m, t, y)
            if names & {"gap_low", "gap_high"}:
                q = 1 if "gap_low" in names else -1
                self.t = t
                p = self.impact(m, y, q)
                if m["phase"] == 6:
                    self.bump_contact = True
                    self.bump_impulse = max(self.bump_impulse, p) if self.bump_impulse else p
            if "stop" in names:
                y[V] = 0.0
                self.t = t
                self.settle(m, t, y)
            if "resume" in names:
                m["rest"] = False
            if "end" in names:
                y[X] = x_end
                self.t, self.y = t, y
                return True, peak

    # ---- the shift ------------------------------------------------------------------------
    def plan_ts(self, t2, w, r):
        """Phase 3 by eq. (17): the smallest t with int_0^t (M_F - M_v - M_d) = impulse."""
        impulse = w * (self.jv * (r - 1.0) + self.jr * (r - 1.0))
        if self.position:
            mf = lambda tau: self.kcone * self.ka * (self.target(t2 + tau) - self.xb)
        else:
            mf = lambda tau: self.kcone * self.rho * self.shift_force(t2 + tau)
        q = lambda tau: mf(tau) - self.mv(t2 + tau) - self.md(t2 + tau)
        drive = self.target if self.position else self.shift_force
        knots = sorted({k - t2 for p in (drive, self.mv, self.md) for term in p.terms
                        if term["type"] == "table" for k in term["t"] if k > t2})

        def G(tt):  # quadrature with the tables' points as breakpoints (quad misses a kink)
            inside = [k for k in knots if k < tt]
            return quad(q, 0.0, tt, points=inside or None, limit=400, epsabs=1e-15 * impulse,
                        epsrel=1e-13)[0] - impulse
        hi = 1e-3
        while G(hi) < 0:
            hi *= 2
            if hi > self.horizon:
                return None, mf
        return brentq(G, hi / 2 if G(hi / 2) < 0 else 0.0, hi, xtol=1e-15, rtol=1e-15), mf

    def run(self):
        self.phases, self.index_time, self.grip_time = [], None, None
        self.bump_contact, self.bump_impulse, self.stall = False, 0.0, False
        self.outcome, self.sync_peak, self.bump_peak = "not_engaged", None, None
        y = np.array([0.0, 0.0, self.omega, self.r1 * self.omega, self.r * self.omega, self.phi0, 0.0, 0.0])
        speed = self.r * self.omega
        self.atol = RTOL * np.array([self.travel, 1.0, speed, speed, speed, 0.01, 0.01 * self.dog["radius"], 1e-6])
        m = {"phase": 1, "rest": False, "contact": False, "ring": "free", "cone": False, "film": False}
        rel = y[WR] - y[WS]
        up, low = self.phi0 >= self.phi_i, self.phi0 <= -self.phi_i
        if self.phi_i == 0 or (up and rel >= 0) or (low and not up and rel <= 0):
            up = up or self.phi_i == 0
            y[WS] = y[WR] = (self.jv * y[WS] + self.jr * y[WR]) / (self.jv + self.jr)
            m["ring"] = "index" if up else "back"
            if up:
                self.index_time = 0.0
        self.t, self.y = 0.0, y
        m["piece"] = self.detent.piece(0.0)
        self.settle(m, 0.0, y)

        def phase(number, x_end):
            t0, x0 = self.t, self.y[X]
            m["phase"] = number
            ok, peak = self.run_phase(m, x_end)
            self.phases.append({"phase": number, "start": t0, "end": self.t, "x_start": x0,
                                "x_end": self.y[X], "peak": peak})
            return ok
        if not phase(1, self.xc):
            return self
        film = self.film
        squeeze = film is not None and "delay" not in film
        if squeeze:
            B = film.get("land_width", self.cones.get("width"))
            self.film_impulse = math.sin(self.cones["half_angle"]) * film["viscosity"] * 2 * math.pi * \
                self.cones["mean_radius"] * film.get("lands", 1) * B ** 3 * \
                (1 / film["final_thickness"] ** 2 - 1 / film["thickness"] ** 2) / 2
        m["film"] = film is not None and not ("delay" in film and film["delay"] <= 0) and \
            not (squeeze and self.film_impulse <= 0)
        m["grip_at"] = self.t + (film["delay"] if film and "delay" in film else 0.0)
        m["cone"] = not m["film"] and self.y[WG] > self.y[WR]
        if not m["film"]:
            self.grip_time = self.t
        if m["cone"] and m["ring"] == "back":
            m["ring"] = "free"
        if not phase(2, self.xb):
            return self
        if m["ring"] != "index":
            self.outcome = "clash"
            return self
        y = self.y
        y[V] = 0.0
        m["cone"] = m["film"] = False
        b = self.blocker
        tb = math.tan(b["chamfer_angle"])
        kb = b["pitch_radius"] * (1 - b["friction"] * tb) / (b["friction"] + tb)
        t2 = self.t
        if kb > 0 and self.kcone / kb < 1:
            self.outcome = "clash"
            self.phases.append({"phase": 3, "start": t2, "end": t2, "x_start": y[X], "x_end": y[X], "peak": 0.0})
            return self
        if not y[WG] > y[WS]:
            w = ((self.jv + self.jr) * y[WS] + self.jd * y[WG]) / (self.jv + self.jr + self.jd)
            y[WS] = y[WR] = y[WG] = w
            t3, peak3 = t2, 0.0
        else:
            w, r = y[WS], y[WG] / y[WS]
            ts, mf = self.plan_ts(t2, w, r)
            if ts is None:
                self.phases.append({"phase": 3, "start": t2, "end": self.horizon, "x_start": y[X], "x_end": y[X], "peak": 0.0})
                return self
            t3 = t2 + ts
            grid = np.linspace(0.0, ts, 20001)
            vals = [mf(tau) for tau in grid]
            i = int(np.argmax(vals))
            lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, 20000)]
            best = max(vals)
            if hi > lo:
                rr = minimize_scalar(lambda tau: -mf(tau), bounds=(lo, hi), method="bounded",
                                     options={"xatol": 1e-15})
                best = max(best, -rr.fun)
            peak3 = best / self.kcone
            self.sync_peak = peak3
            y[WS] = y[WR] = y[WG] = r * w
            self.t_s = ts
        self.phases.append({"phase": 3, "start": t2, "end": t3, "x_start": y[X], "x_end": y[X], "peak": max(peak3, 0.0)})
        self.t = t3
        if kb <= 0:
            return self
        m.update(phase=4, contact=True, q=1, js=self.jv, jb=self.jr + self.jd, R=b["pitch_radius"],
                 tan=tb, k=kb, x0=self.xb, rest=False, piece=self.detent.piece(self.xb))
        y[S] = 0.0
        self.settle(m, self.t, y)
        if not phase(4, self.xb + self.hb):
            return self
        y = self.y
        y[WS] = y[WR] = (self.jv * y[WS] + self.jr * y[WG]) / (self.jv + self.jr)
        m["contact"] = False
        if not phase(5, self.xd):
            return self
        y = self.y
        self.dog_speed_difference = y[WS] - y[WG]
        d = self.dog
        tg = math.tan(d["chamfer_angle"])
        kd = d["radius"] * (1 - d["friction"] * tg) / (d["friction"] + tg)
        P = d["radius"] * self.pitch
        m.update(phase=6, contact=False, js=self.jv + self.jr, jb=self.jd, R=d["radius"], tan=tg,
                 k=kd, x0=self.xd, P=P, piece=self.detent.piece(self.xd))
        pos = math.fmod(d["position"], self.pitch)
        if pos < 0:
            pos += self.pitch
        s = d["radius"] * pos
        if s > P / 2:
            s -= P
        y[S] = s
        if s == 0.0:
            rel = y[WS] - y[WG]
            drift = rel if rel != 0 else self.md(self.t) / self.jd - self.mv(self.t) / (self.jv + self.jr)
            if drift == 0:
                self.stall = True
                self.phases.append({"phase": 6, "start": self.t, "end": self.horizon, "x_start": y[X], "x_end": y[X], "peak": 0.0})
                return self
            q = 1 if drift > 0 else -1
            if y[V] * tg - q * d["radius"] * rel > 0:
                m["phase"] = 6
                self.bump_impulse = self.impact(m, y, q)
                self.bump_contact = True
        if not phase(6, self.xd + 2 * d["depth"]):
            return self
        self.bump_peak = self.phases[-1]["peak"]
        y = self.y
        j1 = self.jv + self.jr
        w = (j1 * y[WS] + self.jd * y[WG]) / (j1 + self.jd)
        y[WS] = y[WR] = y[WG] = w
        m["contact"] = False
        if phase(7, self.travel):
            self.outcome = "engaged"
        return self
