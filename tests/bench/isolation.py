#!/usr/bin/python3
"""isolation.py - `make bench-isolation`: a small plan's latency from a second client while
another client loads the server, side by side with the idle figure, for --threads 1 and 2.

The small plan has 3-harmonic loads and no samples, so it is computed on the pool like any
request (a constant-load plan would be answered on the connection thread). The loads: a 10 s
tolerance study, a large batch, three big requests at once (with the server's CPU time over
wall time), 256 slow connections from the client's own address (headers a byte a second), and
250 slow 1-MiB uploads. Nothing is asserted: the figures are printed with their targets."""
import json
import os
import re
import socket
import subprocess
import sys
import threading
import time

BIN = sys.argv[1]
WINDOW = float(os.environ.get("ISOLATION_SECONDS", "4"))
BASE = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5}}
SMALL = json.dumps(dict(BASE, samples=0, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150},
                                                            {"type": "harmonic", "amplitude": 4, "angular_frequency": 420},
                                                            {"type": "harmonic", "amplitude": 2, "angular_frequency": 1100}],
                                                "drag": 1, "control": 60})).encode()
H16 = [{"type": "harmonic", "amplitude": 1.0, "angular_frequency": 2000.0 + 37 * k, "phase": 0.1 * k} for k in range(16)]
H48 = [{"type": "harmonic", "amplitude": 1.0, "angular_frequency": 2000.0 + 37 * k, "phase": 0.1 * k} for k in range(48)]
# about 2.5 ms a sample (t_s near 12 s under 48 fast harmonics): 10 s of work on one core
STUDY = json.dumps(dict(BASE, loads={"vehicle": [5] + H48, "drag": 1, "control": 6.2}, samples=0, horizon=600,
                        tolerances=[{"parameter": "/loads/control", "minus": 0.05, "plus": 0.05}], count=4000)).encode()
H8 = H16[:8]
# 1000 plans (the batch limit) in 0.83 MB (under the 1 MiB body limit), about 9 ms each
BATCH = json.dumps({"plans": [dict(BASE, loads={"vehicle": [5] + H8, "drag": 1, "control": 6.8 + 0.0001 * i},
                                   samples=11, horizon=600) for i in range(1000)]}, separators=(",", ":")).encode()


def request(path, body):
    return (b"POST " + path + b" HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
            str(len(body)).encode() + b"\r\n\r\n" + body)


def read_response(s):
    out = bytearray()
    while True:
        if b"\r\n\r\n" in out:
            head, _, body = out.partition(b"\r\n\r\n")
            m = re.search(rb"(?i)content-length: *(\d+)", head)
            if m and len(body) >= int(m.group(1)):
                return bytes(out)
        chunk = s.recv(1 << 20)
        if not chunk:
            return bytes(out)
        out += chunk


class Server:
    def __init__(self, threads):
        self.p = subprocess.Popen([BIN, "serve", "--port", "0", "--threads", str(threads), "--log-level", "warn",
                                   "--max-request-seconds", "120"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        self.port = int(re.search(rb":(\d+)$", self.p.stdout.readline().strip()).group(1))

    def connect(self, source="127.0.0.1"):
        return socket.create_connection(("127.0.0.1", self.port), timeout=60, source_address=(source, 0))

    def cpu_s(self):
        with open("/proc/%d/stat" % self.p.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def stop(self):
        self.p.terminate()
        self.p.wait(timeout=60)


def measure(srv, conns, seconds):
    """Small plans back to back on the client's own keep-alive connections for `seconds`:
    latencies (s) and failures."""
    lat, failed, end, i = [], 0, time.monotonic() + seconds, 0
    while time.monotonic() < end:
        s = conns[i % len(conns)]
        i += 1
        t0 = time.monotonic()
        try:
            s.sendall(request(b"/v1/plan", SMALL))
            r = read_response(s)
            ok = r.startswith(b"HTTP/1.1 200")
        except OSError:
            ok = False
        lat.append(time.monotonic() - t0)
        failed += not ok
    return lat, failed


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p / 100.0 * len(xs)))] if xs else float("nan")


class Load(threading.Thread):
    """Sends one large request after another on its own connection until stopped."""
    def __init__(self, srv, path, body):
        super().__init__(daemon=True)
        self.srv, self.path, self.body, self.stopped = srv, path, body, threading.Event()
        self.started_work = threading.Event()

    def run(self):
        s = self.srv.connect()
        try:
            while not self.stopped.is_set():
                s.sendall(request(self.path, self.body))
                self.started_work.set()
                if not read_response(s).startswith(b"HTTP/1.1 200") and not self.stopped.is_set():
                    print("the load %s was refused: the figures below do not measure it" % self.path.decode(),
                          file=sys.stderr)
                    break
        except OSError:
            pass  # the server stopped at the end of the scenario
        s.close()


class Trickle(threading.Thread):
    """n connections that send their request a little at a time: headers a byte a second, or a
    declared 1 MiB body 4 kB every half second."""
    def __init__(self, srv, n, upload, sources):
        super().__init__(daemon=True)
        self.srv, self.n, self.upload, self.sources = srv, n, upload, sources
        self.stopped, self.ready = threading.Event(), threading.Event()

    def run(self):
        socks = []
        for i in range(self.n):
            try:
                s = self.srv.connect(self.sources(i))
                s.setblocking(False)
                if self.upload:
                    s.send(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                           b"Content-Length: 1048576\r\n\r\n")
                socks.append(s)
            except OSError:
                pass
        self.ready.set()
        head = b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
        k = 0
        while not self.stopped.is_set():
            for s in socks:
                try:
                    s.send(b" " * 4096 if self.upload else head[k % len(head):k % len(head) + 1])
                except OSError:
                    pass
            k += 1
            self.stopped.wait(0.5 if self.upload else 1.0)
        for s in socks:
            s.close()


def scenario(threads, name, setup):
    srv = Server(threads)
    try:
        conns = [srv.connect() for _ in range(2)]  # the client's pooled connections, opened first
        idle, _ = measure(srv, conns, 1.0)
        loads = setup(srv)
        time.sleep(0.5)
        c0, w0 = srv.cpu_s(), time.monotonic()
        lat, failed = measure(srv, conns, WINDOW)
        cpu = (srv.cpu_s() - c0) / (time.monotonic() - w0)
        # the server's own use of the cores under the load alone: the measuring client above
        # takes part of a core itself on a 2-core machine
        c0, w0 = srv.cpu_s(), time.monotonic()
        time.sleep(2.0)
        alone = (srv.cpu_s() - c0) / (time.monotonic() - w0)
        for l in loads:
            l.stopped.set()
        return idle, lat, failed, cpu, alone
    finally:
        srv.stop()


def loads_of(kind):
    def setup(srv):
        if kind == "study":
            ls = [Load(srv, b"/v1/tolerance", STUDY)]
        elif kind == "batch":
            ls = [Load(srv, b"/v1/batch", BATCH)]
        elif kind == "three":
            ls = [Load(srv, b"/v1/tolerance", STUDY) for _ in range(3)]
        elif kind == "slow":
            ls = [Trickle(srv, 256, False, lambda i: "127.0.0.1")]
        else:
            ls = [Trickle(srv, 250, True, lambda i: "127.0.%d.%d" % (2 + i // 200, 1 + i % 200))]
        for l in ls:
            l.start()
        for l in ls:
            (l.started_work if isinstance(l, Load) else l.ready).wait(60)
        return ls
    return setup


SCENARIOS = [("a 10 s tolerance study", "study", 0.050), ("a large batch (1000 plans)", "batch", 0.050),
             ("three big requests at once", "three", 0.050),
             ("256 slow connections, client's own address", "slow", 1.0), ("250 slow 1-MiB uploads", "uploads", 1.0)]

print("Isolation: a small plan (3-harmonic, samples 0) from a second client, %g s per scenario, "
      "its two keep-alive connections opened first" % WINDOW)
print("CPU/wall is the server's CPU time over wall time while the client measures; 'alone' is the same for")
print("2 s of the load alone (the measuring client takes part of a core itself)")
print("%-44s %7s | %9s %9s | %9s %9s %6s %6s | %8s %6s  %s" % ("load", "threads", "idle p50", "idle p99", "p50", "p99",
                                                       "plans", "failed", "CPU/wall", "alone", "target"))
for threads in (1, 2):
    for name, kind, target in SCENARIOS:
        idle, lat, failed, cpu, alone = scenario(threads, name, loads_of(kind))
        note = "p99 <= %g ms" % (target * 1000)
        if kind == "three":
            note += ", alone >= 1.7 at 2 threads"
        print("%-44s %7d | %7.2f ms %7.2f ms | %7.2f ms %7.2f ms %6d %6d | %8.2f %6.2f  %s" % (
            name, threads, pct(idle, 50) * 1e3, pct(idle, 99) * 1e3, pct(lat, 50) * 1e3, pct(lat, 99) * 1e3,
            len(lat), failed, cpu, alone, note))
        sys.stdout.flush()
