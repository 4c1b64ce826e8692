#!/usr/bin/python3
"""slow_batch.py - prints a batch request that takes about a second to solve on two threads (24
harmonics make each plan's check and extrema long): the request in flight of the shutdown
and container tests."""
import json

PLANS = 400  # the tests expect this many results

harmonics = [{"type": "harmonic", "amplitude": 0.5, "angular_frequency": 80000 + 2000 * k,
              "phase": 0.1 * k} for k in range(24)]
plan = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": [5] + harmonics, "drag": 1, "control": 60}, "samples": 0}
print(json.dumps({"plans": [plan] * PLANS}))
