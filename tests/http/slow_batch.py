#!/usr/bin/python3
"""slow_batch.py - prints a batch request that takes about a second to solve (fast vibration
makes each plan's ODE check long): the request in flight of the shutdown and container tests."""
import json

plan = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": [5, {"type": "harmonic", "amplitude": 3, "angular_frequency": 20000}],
                  "drag": 1, "control": 60}, "samples": 0}
print(json.dumps({"plans": [plan] * 1000}))
