#!/usr/bin/python3
"""python_client.py - the README's Python client: a plan, a refusal, a sweep plotted from its CSV.

Usage: python_client.py BASE_URL [OUT_DIR]
  BASE_URL  the server, e.g. localhost:8080 (http:// is added when no scheme is given)
  OUT_DIR   where the plot sweep-phase.png goes (default: the current directory)
make test runs it against a fresh server. The client itself: syncplan_client.py beside it."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from syncplan_client import Client, Problem  # noqa: E402


def main(argv):
    if len(argv) not in (2, 3) or argv[1] in ("-h", "--help"):
        print(__doc__.split("\n\n", 1)[1], file=sys.stderr if len(argv) not in (2, 3) else sys.stdout)
        return 2 if len(argv) not in (2, 3) else 0
    client = Client(argv[1], timeout=30)
    out = argv[2] if len(argv) == 3 else "."
    plan = {
        "inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100.0, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": [5.0, {"type": "harmonic", "amplitude": 20.0, "angular_frequency": 150.0,
                                    "phase": 0.0}],
                  "drag": 1.0, "control": 60.0},
        "samples": 0,
    }
    # a plan: a dict in, a dict out
    answer = client.plan(plan)
    print("t_s = %.6f s, t_s_static = %.6f s" % (answer["t_s"], answer["t_s_static"]))

    # a refused request: the problem document as an exception, with a pointer per problem
    try:
        client.plan(dict(plan, inertia={"sleeve": -1, "ring": 0.001, "gear": 0.01}))
    except Problem as p:
        print("refused: %s %s at %s" % (p.status, p.title, ", ".join(p.pointers)))

    # a sweep of the vibration's phase, asked for as CSV, plotted with matplotlib
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
    sweep = dict(plan, sweep={"parameter": "/loads/vehicle/1/phase", "from": 0.0, "to": 6.283185307179586,
                              "count": 73})
    rows = client.csv("sweep", sweep)[1:]  # the header first; columns: phase, t_s, reason
    phase = [float(row[0]) for row in rows]
    t_s = [float(row[1]) * 1e3 for row in rows]
    plt.figure(figsize=(7, 4))
    plt.plot(phase, t_s, marker=".")
    plt.xlabel("vibration phase (rad)")
    plt.ylabel("t_s (ms)")
    plt.title("Synchronization time against the driveline vibration's phase")
    plt.grid(True)
    plt.savefig(os.path.join(out, "sweep-phase.png"), dpi=100)
    print("%d points, t_s from %.3f to %.3f ms; plot in %s/sweep-phase.png" % (len(rows), min(t_s), max(t_s), out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
