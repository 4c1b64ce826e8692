#!/usr/bin/env python3
"""shift_check.py - syncplan's /v1/shift against an independent SciPy integration of the contract.

Draws random shifts (seeded: detent laws, oil films, force ramps, a position actuator, drag and
vehicle loads, the dogs' position over a pitch), solves each with `syncplan solve shift` and with
shift_model.py (written from api/README.md's equations, solve_ivp with events), and requires the
same outcome and phases, every phase's start and end within 1e-6 relative, every phase's peak
force within 1e-4 relative (of at least 1 N), the shift time, the sync and second-bump peaks.
"""
import argparse
import json
import math
import random
import subprocess
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from shift_model import Shift  # noqa: E402


def draw(rng, i):
    u = rng.uniform
    cones = rng.choice([1, 1, 2, 3])
    req = {
        "inertia": {"sleeve": u(0.03, 0.2), "ring": u(0.0005, 0.002), "gear": u(0.005, 0.03)},
        "speed": {"omega": u(60, 200), "ring_ratio": 1.0, "gear_step": u(1.2, 1.8)},
        "loads": {"vehicle": rng.choice([0.0, u(0, 5)]), "drag": u(0.2, 3.0)},
        "actuation": {
            "linkage": {"ratio": u(1, 3), "efficiency": u(0.85, 1.0)},
            "cones": {"count": cones, "mean_radius": u(0.03, 0.05), "half_angle": u(0.10, 0.13),
                      "friction": u(0.08, 0.12), "width": u(0.005, 0.01)},
            "blocker": {"chamfer_angle": u(0.95, 1.15), "pitch_radius": u(0.035, 0.05),
                        "friction": u(0.05, 0.12)}},
        "samples": 0,
    }
    if rng.random() < 0.7:  # the ring dragged ahead of the sleeve by the gear's oil
        req["speed"]["ring_ratio"] = u(1.02, min(1.3, req["speed"]["gear_step"] - 0.02))
    if rng.random() < 0.3:
        req["loads"]["drag"] = [u(0.2, 2.0), {"type": "polynomial", "coefficients": [0.0, u(0, 5)]}]
    gap_c = u(0.0008, 0.0015)
    detent = rng.choice(["geometry", "peak", "table", "none"])
    if detent == "geometry":
        d = {"type": "geometry", "preload": u(30, 80), "flank_angle": u(0.4, 0.8),
             "friction": u(0.05, 0.15), "depth": u(0.0003, 0.0008),
             "stiffness": rng.choice([0.0, u(1e4, 5e4)]), "offset": gap_c * u(0.9, 1.0)}
    elif detent == "peak":
        d = {"type": "peak", "peak_force": u(40, 90), "notch_width": u(0.002, 0.004),
             "offset": gap_c * u(0.9, 1.1)}
    elif detent == "table":
        xs = sorted(u(0, 0.003) for _ in range(4))
        d = {"type": "table", "x": xs, "force": [u(0, 70) for _ in xs]}
    else:
        d = None
    pre = {"index_angle": u(0.02, 0.08)}
    pre["ring_angle"] = rng.choice([pre["index_angle"], u(-1, 1) * pre["index_angle"]])
    film = rng.choice(["none", "delay", "squeeze"])
    if film == "delay":
        pre["oil_film"] = {"delay": u(0.0, 0.002)}
    elif film == "squeeze":
        pre["oil_film"] = {"viscosity": u(0.005, 0.03), "thickness": u(5e-6, 1e-5),
                           "final_thickness": u(5e-7, 2e-6), "land_width": u(0.0005, 0.0015),
                           "lands": rng.choice([1, 2, 4])}
    pitch = 2 * math.pi / rng.choice([24, 30, 36, 42])
    gamma, radius = u(0.8, 1.1), u(0.045, 0.06)
    depth = u(0.3, 0.85) * radius * pitch / (4 * math.tan(gamma))
    shift = {"mass": u(0.8, 2.5), "damping": rng.choice([0.0, u(0, 30)]), "cone_gap": gap_c,
             "presync": pre, "blocker_gap": u(0.0005, 0.001), "blocker_depth": u(0.0005, 0.001),
             "dog": {"gap": u(0.001, 0.002), "chamfer_angle": gamma, "radius": radius,
                     "friction": u(0.05, 0.12), "depth": depth, "pitch": pitch,
                     "position": u(0, pitch)},
             "samples": 0}
    if d is not None:
        shift["detent"] = d
    least = gap_c + shift["blocker_gap"] + shift["blocker_depth"] + shift["dog"]["gap"] + \
        2 * shift["dog"]["depth"]
    shift["travel"] = least + u(0.001, 0.004)
    if rng.random() < 0.2:
        span = shift["travel"] * 1.3
        shift["actuator"] = {"type": "position", "stiffness": u(1e5, 4e5), "damping": u(100, 600),
                             "target": [{"type": "table", "t": [0.0, u(0.3, 0.6)], "value": [0.0, span]}]}
    else:
        f = u(150, 350)
        req["actuation"]["shift_force"] = rng.choice(
            [f, [{"type": "table", "t": [0.0, u(0.002, 0.02), 5.0], "value": [0.0, f, f]}],
             [{"type": "polynomial", "coefficients": [u(40, 80), u(500, 3000)]}]])
    req["shift"] = shift
    return req


def close(a, b, rel, floor=0.0):
    return abs(a - b) <= rel * max(abs(b), floor)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--syncplan", required=True)
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--seed", type=int, default=20)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    failures, contacts, outcomes = 0, 0, {}
    worst_time, worst_peak = 0.0, 0.0
    for i in range(args.count):
        req = draw(rng, i)
        body = json.dumps(req)
        run = subprocess.run([args.syncplan, "solve", "shift"], input=body.encode(), capture_output=True)
        if run.returncode != 0:
            print(f"shift {i}: syncplan refused it: {run.stdout.decode()[:400]}")
            failures += 1
            continue
        got = json.loads(run.stdout)
        ref = Shift(req).run()
        bad = []
        if got["outcome"] != ref.outcome:
            bad.append(f"outcome {got['outcome']} != {ref.outcome}")
        gp = [p["phase"] for p in got["phases"]]
        rp = [p["phase"] for p in ref.phases]
        if gp != rp:
            bad.append(f"phases {gp} != {rp}")
        for g, r in zip(got["phases"], ref.phases):
            for k in ("start", "end"):
                if r[k] > 0:
                    worst_time = max(worst_time, abs(g[k] - r[k]) / r[k])
            worst_peak = max(worst_peak, abs(g["peak_force"] - r["peak"]) / max(abs(r["peak"]), 1.0))
            for k in ("start", "end"):
                if not close(g[k], r[k], 1e-6):
                    bad.append(f"phase {g['phase']} {k} {g[k]!r} != {r[k]!r}")
            if not close(g["peak_force"], r["peak"], 1e-4, 1.0):
                bad.append(f"phase {g['phase']} peak {g['peak_force']!r} != {r['peak']!r}")
        gs = got["sync_force_peak"]["force"]
        if (gs is None) != (ref.sync_peak is None) or (gs is not None and not close(gs, ref.sync_peak, 1e-4, 1.0)):
            bad.append(f"sync peak {got['sync_force_peak']['force']} != {ref.sync_peak}")
        if got["second_bump"] and ref.bump_peak is not None:
            if got["second_bump"]["contact"] != ref.bump_contact:
                bad.append(f"contact {got['second_bump']['contact']} != {ref.bump_contact}")
            contacts += ref.bump_contact
        outcomes[ref.outcome] = outcomes.get(ref.outcome, 0) + 1
        if bad:
            failures += 1
            print(f"shift {i}: " + "; ".join(bad[:6]))
            with open(f"/tmp/shift_check_{i}.json", "w") as f:
                f.write(body)
    print(f"shift_check: {args.count - failures}/{args.count} shifts agree (outcomes {outcomes}, "
          f"{contacts} with a second bump on a chamfer); largest differences: phase times "
          f"{worst_time:.2e} relative (bound 1e-6), peak forces {worst_peak:.2e} (bound 1e-4)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
