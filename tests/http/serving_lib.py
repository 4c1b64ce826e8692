"""serving_lib.py - what the serving suites share: the server under test, raw HTTP, the cases' runner.

Each case starts its own `syncplan serve --port 0` with the flags it needs; every wait is
bounded (a case that waits in vain fails) and no bound depends on the machine's speed."""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

BIN = sys.argv[1]
TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EX = os.path.join(TOP, "api", "examples")
ASAN = bool(os.environ.get("SYNCPLAN_UNDER_ASAN"))
BASE = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": 5, "drag": 1, "control": 60}}
PLAN = json.dumps(dict(BASE, samples=0)).encode()
# a plan that is no closed form (a harmonic load): always computed on the pool
HARMONIC = json.dumps(dict(BASE, samples=0, loads=dict(BASE["loads"], vehicle=[
    5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150}]))).encode()
results = []


def study(count=10000):
    """A study whose samples take about a millisecond each: about 10 s of work on one core."""
    h = [{"type": "harmonic", "amplitude": 1.0, "angular_frequency": 2000.0 + 37 * k, "phase": 0.1 * k}
         for k in range(16)]
    return json.dumps(dict(BASE, loads={"vehicle": [5] + h, "drag": 1, "control": 7}, samples=0,
                           horizon=600, tolerances=[{"parameter": "/loads/control", "minus": 0.2, "plus": 0.2}],
                           count=count)).encode()


def slow_inverse():
    """An inverse whose search takes about 7 CPU-s here (180 harmonic terms in the three loads, a
    target of 200 s: each of the bisection's t_s searches takes thousands of steps)."""
    h = lambda s, a: [{"type": "harmonic", "amplitude": a, "angular_frequency": 1e3 * (1 + 0.013 * k * s),
                       "phase": 0.1 * k} for k in range(60)]
    return json.dumps(dict(BASE, loads={"vehicle": [0] + h(1, 0.05), "drag": [0] + h(1.7, 0.05),
                                        "control": [0.5] + h(2.3, 0.004)},
                           horizon=1e6, samples=0, target={"t_s": 200})).encode()


def slow_coupled_inverse():
    """A coupled-model inverse whose bisection takes about 5 CPU-s here (a mu(v, T) table, the
    thermal model, 60 fast harmonics in the vehicle's load: every solve takes thousands of steps)."""
    h = [{"type": "harmonic", "amplitude": 0.5, "angular_frequency": 600 + 37 * k, "phase": 0.1 * k}
         for k in range(60)]
    return json.dumps({
        "dynamics": "coupled", "inertia": {"sleeve": 4.0, "ring": 0.004, "gear": 0.35},
        "speed": {"omega": 160.0, "ring_ratio": 1.0, "gear_step": 1.5}, "loads": {"vehicle": [20.0] + h, "drag": 4.0},
        "actuation": {"shift_force": [{"type": "table", "t": [0, 0.015, 60], "value": [0, 300, 300]}],
                      "cones": {"count": 1, "mean_radius": 0.08, "half_angle": 0.1222, "width": 0.015,
                                "friction": {"law": "table", "speed": [0, 1, 2, 4, 8], "temperature": [40, 100, 200, 300],
                                             "value": [[0.118, 0.114, 0.104, 0.09], [0.112, 0.109, 0.1, 0.087],
                                                       [0.107, 0.104, 0.096, 0.084], [0.101, 0.099, 0.092, 0.081],
                                                       [0.095, 0.093, 0.087, 0.077]]}},
                      "thermal": {"oil": 80.0, "ring": {"mass": 0.3, "specific_heat": 380.0, "effusivity": 18850.0},
                                  "gear": {"effusivity": 12880.0}}},
        "horizon": 5, "target": {"t_s": 1.0}}).encode()


class Server:
    def __init__(self, *flags, log_file=None):
        self.log = tempfile.NamedTemporaryFile(prefix="serving-", suffix=".log", delete=False).name
        args = [BIN, "serve", "--port", "0", "--log-level", "info"] + list(flags)
        self.p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=open(self.log, "wb"))
        line = self.p.stdout.readline().decode()
        m = re.search(r":(\d+)$", line.strip())
        if not m:
            raise RuntimeError("the server did not start: %r %s" % (line, open(self.log).read()[-400:]))
        self.port = int(m.group(1))

    def log_text(self, path=None):
        with open(path or self.log, errors="replace") as f:
            return f.read()

    def stop(self, sig=signal.SIGTERM, timeout=60):
        if self.p.poll() is None:
            self.p.send_signal(sig)
        try:
            return self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.p.kill()
            self.p.wait()
            return None

    def connect(self, source="127.0.0.1", timeout=30):
        return socket.create_connection(("127.0.0.1", self.port), timeout=timeout, source_address=(source, 0))

    def metric(self, name, **labels):
        """The value of one /metrics sample (0 when it is not there)."""
        text = self.get("/metrics")[1].decode()
        want = ",".join('%s="%s"' % kv for kv in labels.items())
        for line in text.splitlines():
            if line.startswith(name + ("{" + want + "}" if want else " ")):
                return float(line.rsplit(" ", 1)[1])
        return 0.0

    def get(self, path, headers=b""):
        s = self.connect()
        s.sendall(b"GET " + path.encode() + b" HTTP/1.1\r\nHost: x\r\nConnection: close\r\n" + headers + b"\r\n")
        data = read_all(s)
        s.close()
        return split(data)


def read_all(s, limit=60.0):
    out, end = bytearray(), time.monotonic() + limit
    while time.monotonic() < end:
        try:
            chunk = s.recv(65536)
        except socket.timeout:
            break
        except (ConnectionResetError, BrokenPipeError):
            break
        if not chunk:
            break
        out += chunk
    return bytes(out)


def read_response(s, limit=60.0):
    """One response (by Content-Length) from a keep-alive connection."""
    out, end = bytearray(), time.monotonic() + limit
    while time.monotonic() < end:
        if b"\r\n\r\n" in out:
            head, _, body = out.partition(b"\r\n\r\n")
            m = re.search(rb"(?i)content-length: *(\d+)", head)
            if m and len(body) >= int(m.group(1)):
                return bytes(out)
        try:
            chunk = s.recv(65536)
        except socket.timeout:
            break
        if not chunk:
            break
        out += chunk
    return bytes(out)


def split(resp):
    head, _, body = resp.partition(b"\r\n\r\n")
    m = re.match(rb"HTTP/1\.[01] (\d{3})", head)
    headers = {}
    for line in head.split(b"\r\n")[1:]:
        k, _, v = line.partition(b":")
        headers[k.strip().lower().decode()] = v.strip().decode()
    return (int(m.group(1)) if m else None), body, headers


def post_bytes(path, body, extra=b"", ctype=b"application/json"):
    return (b"POST " + path.encode() + b" HTTP/1.1\r\nHost: x\r\nContent-Type: " + ctype +
            b"\r\nContent-Length: " + str(len(body)).encode() + b"\r\n" + extra + b"\r\n" + body)


def post(srv, path, body, extra=b""):
    s = srv.connect()
    s.sendall(post_bytes(path, body, extra + b"Connection: close\r\n"))
    r = split(read_all(s))
    s.close()
    return r


def until(fn, limit=60.0, step=0.05):
    """Waits for fn() to be true, at most `limit` s (a generous bound: only a broken server
    waits that long); returns its last value."""
    end = time.monotonic() + limit
    v = fn()
    while not v and time.monotonic() < end:
        time.sleep(step)
        v = fn()
    return v


ONLY = os.environ.get("SERVING_ONLY", "")  # run the cases whose name holds it (for debugging)


def case(name, fn):
    if ONLY not in name:
        return
    t0 = time.monotonic()
    try:
        got = fn()
    except Exception as e:  # a client-side failure is a failed case
        got = "%s: %s" % (type(e).__name__, e)
    ok = got is True
    results.append(ok)
    print("%s %-72s %6.2f s%s" % ("ok  " if ok else "FAIL", name, time.monotonic() - t0, "" if ok else "  " + str(got)[:400]))
    sys.stdout.flush()


def started(srv, route):
    return until(lambda: srv.metric("syncplan_work_steps_total", route=route) > 0)


def working(srv, route="/v1/tolerance", body=None):
    """A connection whose long request is under way (its work has passed checkpoints), or None."""
    s = srv.connect()
    s.sendall(post_bytes(route, body if body is not None else study()))
    return s if started(srv, route) else None


def with_server(flags, check):
    """A case: check(srv) on a server started with flags, stopped afterwards whatever happened."""
    def run():
        srv = Server(*flags)
        try:
            return check(srv)
        finally:
            srv.stop()
    return run


def with_work(flags, check, route="/v1/tolerance", body=None):
    """A case: check(srv, s) on a server started with flags once a long request is under way on
    s; the server stopped afterwards whatever happened."""
    def run():
        srv = Server(*flags)
        try:
            s = working(srv, route, body)
            return check(srv, s) if s is not None else "the work never started"
        finally:
            srv.stop()
    return run


def summary(name):
    """Prints the suite's closing line and exits 1 when any case failed."""
    print("%s: %d passed, %d failed" % (name, sum(results), len(results) - sum(results)))
    sys.exit(0 if all(results) else 1)
