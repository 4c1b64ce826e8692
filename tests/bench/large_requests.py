#!/usr/bin/env python3
"""large_requests.py - writes the large requests that the pool shares out: a 10 000-point sweep,
a 1000-plan batch, a 2000-sample tolerance study and a 6-speed gearbox (the layshaft example: all
30 shifts at 3 oil temperatures, 90 plans), into the directory given."""
import json
import os
import sys

BASE = {
    "inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
    "speed": {"omega": 100.0, "ring_ratio": 1.2, "gear_step": 1.5},
    "loads": {
        "vehicle": [5.0, {"type": "harmonic", "amplitude": 8.0, "angular_frequency": 150.0,
                          "phase": 0.3},
                    {"type": "harmonic", "amplitude": 4.0, "angular_frequency": 420.0,
                     "phase": -1.0}],
        "drag": 1.0,
        "control": 60.0,
    },
}


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    sweep = dict(BASE, sweep=[
        {"parameter": "/loads/control", "from": 20.0, "to": 100.0, "count": 100},
        {"parameter": "/loads/vehicle/1/amplitude", "from": 0.0, "to": 40.0, "count": 100}])
    plans = []
    for i in range(1000):
        p = json.loads(json.dumps(BASE))
        p["loads"]["control"] = 40.0 + 0.05 * i
        p["samples"] = 11
        plans.append(p)
    tolerance = dict(BASE, samples=0, count=2000, seed=7, tolerances=[
        {"parameter": "/loads/control", "minus": 5.0, "plus": 5.0},
        {"parameter": "/inertia/sleeve", "minus": 0.002, "plus": 0.002, "distribution": "normal"}])
    top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    gearbox = json.load(open(os.path.join(top, "api", "examples", "gearbox-layshaft.json")))
    for name, body in (("sweep", sweep), ("batch", {"plans": plans}),
                       ("tolerance", tolerance), ("gearbox", gearbox)):
        with open(os.path.join(out, "large-%s.json" % name), "w") as f:
            json.dump(body, f)


if __name__ == "__main__":
    main()
