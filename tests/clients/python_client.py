#!/usr/bin/python3
"""python_client.py - the README's Python client: a plan, and a sweep plotted from its CSV.

Usage: python_client.py BASE_URL OUT_DIR (make test runs it against a fresh server)."""
import csv
import io
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import requests

base, out = sys.argv[1], sys.argv[2]
plan = {
    "inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
    "speed": {"omega": 100.0, "ring_ratio": 1.2, "gear_step": 1.5},
    "loads": {"vehicle": [5.0, {"type": "harmonic", "amplitude": 20.0, "angular_frequency": 150.0, "phase": 0.0}],
              "drag": 1.0, "control": 60.0},
    "samples": 0,
}

# a plan: JSON in, JSON out
r = requests.post(base + "/v1/plan", json=plan, timeout=10)
r.raise_for_status()
print("t_s = %.6f s, t_s_static = %.6f s" % (r.json()["t_s"], r.json()["t_s_static"]))

# a sweep of the vibration's phase, asked for as CSV, plotted with matplotlib
sweep = dict(plan, sweep={"parameter": "/loads/vehicle/1/phase", "from": 0.0, "to": 6.283185307179586, "count": 73})
r = requests.post(base + "/v1/sweep", json=sweep, headers={"Accept": "text/csv"}, timeout=10)
r.raise_for_status()
rows = list(csv.DictReader(io.StringIO(r.text)))
phase = [float(row["/loads/vehicle/1/phase (rad)"]) for row in rows]
t_s = [float(row["t_s (s)"]) * 1e3 for row in rows]
plt.figure(figsize=(7, 4))
plt.plot(phase, t_s, marker=".")
plt.xlabel("vibration phase (rad)")
plt.ylabel("t_s (ms)")
plt.title("Synchronization time against the driveline vibration's phase")
plt.grid(True)
plt.savefig(out + "/sweep-phase.png", dpi=100)
print("%d points, t_s from %.3f to %.3f ms; plot in %s/sweep-phase.png" % (len(rows), min(t_s), max(t_s), out))
