#!/usr/bin/python3
"""tolerance_check.py - /v1/tolerance against SciPy: the statistics of a Latin hypercube study of
constant loads, where t_s = impulse / (M_F - M_v - M_d) in closed form, compared with 10^6 plain
Monte Carlo samples of that closed form drawn by NumPy (uniform) and scipy.stats.truncnorm
(normal, truncated at 3 sd). Stated tolerances: the mean within 4 standard errors of the study's
own sample mean; each percentile p's value, looked up in the Monte Carlo distribution, at a
probability within 4 sqrt(p (1 - p) / n) of p; the standard deviation within 10 %. Also: the
same seed gives the same bytes twice."""
import argparse
import json
import subprocess
import sys

import numpy as np
from scipy.stats import truncnorm

REQUEST = {
    "inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
    "speed": {"omega": 100.0, "ring_ratio": 1.2, "gear_step": 1.5},
    "loads": {"vehicle": 5.0, "drag": 1.0, "control": 60.0},
    "tolerances": [
        {"parameter": "/inertia/sleeve", "minus": 0.01, "plus": 0.01},
        {"parameter": "/loads/control", "minus": 10.0, "plus": 20.0, "distribution": "normal"},
        {"parameter": "/loads/vehicle", "minus": 2.0, "plus": 2.0},
    ],
    "method": "latin_hypercube", "count": 2000, "seed": 20261214,
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--syncplan", required=True)
    args = ap.parse_args()
    body = json.dumps(REQUEST).encode()
    runs = [subprocess.run([args.syncplan, "solve", "tolerance"], input=body, capture_output=True)
            for _ in range(2)]
    passed = failed = 0

    def check(ok, what):
        nonlocal passed, failed
        if ok:
            passed += 1
        else:
            failed += 1
            print("FAIL: " + what, file=sys.stderr)

    check(runs[0].returncode == 0, "exit %d: %s" % (runs[0].returncode, runs[0].stdout[:300]))
    check(runs[0].stdout == runs[1].stdout, "the same seed gave different bytes")
    ans = json.loads(runs[0].stdout)
    n = ans["t_s"]["samples"]
    rng = np.random.default_rng(1)
    m = 1_000_000
    jv = rng.uniform(0.04, 0.06, m)
    # centred on [50, 80], 3 sd = half its width, truncated to it
    mf = 65.0 + 5.0 * truncnorm.rvs(-3, 3, size=m, random_state=rng)
    mv = rng.uniform(3.0, 7.0, m)
    ts = 100.0 * (jv * 0.5 + 0.001 * (1.5 - 1.2)) / (mf - mv - 1.0)
    ts.sort()
    mean, sd = ts.mean(), ts.std()
    check(n == 2000, "samples %d" % n)
    check(abs(ans["t_s"]["mean"] - mean) <= 4 * sd / np.sqrt(n),
          "mean %r vs Monte Carlo %r (4 se = %r)" % (ans["t_s"]["mean"], mean, 4 * sd / np.sqrt(n)))
    check(abs(ans["t_s"]["sd"] - sd) <= 0.1 * sd, "sd %r vs %r" % (ans["t_s"]["sd"], sd))
    for key, p in (("p1", 0.01), ("p5", 0.05), ("p50", 0.5), ("p95", 0.95), ("p99", 0.99)):
        v = ans["t_s"]["percentiles"][key]
        prob = np.searchsorted(ts, v) / m
        tol = 4 * np.sqrt(p * (1 - p) / n)
        check(abs(prob - p) <= tol, "%s = %r sits at probability %.4f, not %.2f +- %.4f" % (key, v, prob, p, tol))
    check(ans["t_s"]["min"] >= ts[0] * (1 - 1e-12) and ans["t_s"]["max"] <= ts[-1] * (1 + 1e-12),
          "samples outside the closed form's range")
    # the linear estimate's sd from the exact gradient against the Monte Carlo sd (first order)
    check(abs(ans["linear"]["sd"] - sd) <= 0.15 * sd, "linear sd %r vs %r" % (ans["linear"]["sd"], sd))
    print("tolerance-scipy: LHS of %d against %d Monte Carlo samples: mean %.6g (MC %.6g), sd %.4g (MC %.4g)"
          % (n, m, ans["t_s"]["mean"], mean, ans["t_s"]["sd"], sd))
    print("tolerance-scipy: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
