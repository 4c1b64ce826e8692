#!/usr/bin/python3
"""serving.py - one client never stalls, sinks or fools another: each behaviour of the serving
layer judged by what happens (answers, log lines, /metrics counters, work that stops), never by
how fast: cancellation, deadlines, the enforced drain, signals, slow clients, the queue and the
bytes in flight, framing, headers, open routes, and the memory of CSV and SVG answers.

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


# ---- cancellation --------------------------------------------------------------------------

def cancelled_when_the_client_leaves(route, body):
    def check(srv, s):
        s.close()  # the client goes away mid-work
        logged = until(lambda: '"cancelled":"client_gone"' in srv.log_text())
        if not logged:
            return "no log line says cancelled"
        line = [l for l in srv.log_text().splitlines() if '"cancelled"' in l][0]
        if '"status":499' not in line or '"path":"%s"' % route not in line:
            return "the log line: " + line
        if srv.metric("syncplan_requests_cancelled_total", route=route, reason="client_gone") != 1:
            return "/metrics does not count it as cancelled"
        if srv.metric("syncplan_requests_total", route=route, status="200") != 0:
            return "/metrics counts it as a 200"
        # the work stopped: its checkpoints counter stands still from now on
        a = srv.metric("syncplan_work_steps_total", route=route)
        time.sleep(1.0)
        b = srv.metric("syncplan_work_steps_total", route=route)
        return True if a == b else "the work went on: %d then %d checkpoints" % (a, b)
    return with_work(("--threads", "2", "--max-request-seconds", "120"), check, route, body)


case("a study stops when its client disconnects: logged 499, counted, work stops",
     cancelled_when_the_client_leaves("/v1/tolerance", study()))
case("an inverse search stops when its client disconnects",
     cancelled_when_the_client_leaves("/v1/inverse", slow_inverse()))


# ---- deadlines -----------------------------------------------------------------------------

def search_keeps_the_deadline(body):
    """An inverse search stops at the deadline (a 422 that says so); on a machine fast enough to
    end the search within it, the answer is a 200 that came in time (the search's nine tenths,
    and what remains of the budget for the plan at the scale found and its writing, with a
    second of slack for a loaded machine)."""
    def check(srv):
        t0 = time.monotonic()
        code, answer, _ = post(srv, "/v1/inverse", body)
        took = time.monotonic() - t0
        doc = json.loads(answer)
        stopped = code == 422 and doc["type"] == "/problems/work-limit" and "max-request-seconds" in doc["detail"]
        in_time = code == 200 and took <= 2.0
        return True if stopped or in_time else (code, "%.2f s" % took, str(doc)[:300])
    return check


case("/v1/inverse stops its search at --max-request-seconds (a 422 that says so)", with_server(("--max-request-seconds", "1"), search_keeps_the_deadline(slow_inverse())))


# the coupled model's bisection asks the budget before and within every solve: the same answers
case("/v1/inverse with the coupled model stops its bisection at --max-request-seconds",
     with_server(("--max-request-seconds", "1"), search_keeps_the_deadline(slow_coupled_inverse())))


def coupled_gradient_keeps_the_deadline(srv):
    """A coupled plan with its gradient (16 harmonics in the vehicle's load: 49 sensitivities, about
    8 CPU-s here): the sensitivities stop at the deadline, and the plan is answered with a null
    gradient that says why; or, on a machine fast enough, the whole gradient came in time."""
    req = json.loads(slow_coupled_inverse())
    del req["target"]
    req["loads"]["vehicle"] = req["loads"]["vehicle"][:17]
    req.update(horizon=1.2, gradient=True, samples=0)
    req["actuation"]["shift_force"][0]["value"] = [0, 360, 360]
    t0 = time.monotonic()
    code, body, _ = post(srv, "/v1/plan", json.dumps(req).encode())
    took = time.monotonic() - t0
    doc = json.loads(body)
    codes = [w["code"] for w in doc.get("warnings", [])]
    stopped = code == 200 and doc.get("gradient") is None and "gradient_deadline" in codes
    in_time = code == 200 and isinstance(doc.get("gradient"), dict) and took <= 2.0
    return True if stopped or in_time else (code, "%.2f s" % took, str(doc)[:300])


case("a coupled plan's gradient stops at --max-request-seconds: the plan kept, gradient null and why",
     with_server(("--max-request-seconds", "1"), coupled_gradient_keeps_the_deadline))


def renderers_keep_the_deadline():
    # the study runs its 9 tenths, then its CSV is written within the rest: 200 with time_budget
    srv = Server("--max-request-seconds", "1", "--threads", "1")
    try:
        s = srv.connect()
        s.sendall(post_bytes("/v1/tolerance?format=csv", study()))
        code, body, headers = split(read_response(s))
        s.close()
        rows = body.decode().splitlines()
        if code != 200 or not headers.get("content-type", "").startswith("text/csv"):
            return (code, body[:200])
        empty = sum(1 for r in rows[1:] if r.endswith(","))
        return True if len(rows) == 10001 and empty > 0 else (len(rows), empty)
    finally:
        srv.stop()


case("a study past its budget is still written as CSV within it (unsolved samples empty)", renderers_keep_the_deadline)


# ---- the drain and signals -----------------------------------------------------------------

def drain_is_enforced(srv, s1):
    s2 = srv.connect()
    s2.sendall(post_bytes("/v1/tolerance", study()))  # a second one, sharing the one slot
    until(lambda: srv.metric("syncplan_requests_queued") >= 2)
    srv.p.send_signal(signal.SIGTERM)
    answers = [split(read_response(x)) for x in (s1, s2)]
    rc = srv.p.wait(timeout=60)
    for code, body, headers in answers:
        if code != 503 or headers.get("connection", "").lower() != "close" or \
                json.loads(body)["type"] != "/problems/shutting-down":
            return (code, headers, body[:200])
    log = srv.log_text()
    if "drain timeout: cancelling" not in log or rc != 0:
        return "exit %s; log: %s" % (rc, log[-300:])
    return True


case("at the drain's end work in flight is cancelled: 503, Connection: close, exit 0",
     with_work(("--threads", "1", "--drain-timeout", "1", "--max-request-seconds", "120"), drain_is_enforced))


def second_signal_exits_at_once(srv, s):
    srv.p.send_signal(signal.SIGTERM)
    if not until(lambda: '"msg":"draining"' in srv.log_text()):
        return "no drain"
    srv.p.send_signal(signal.SIGINT)
    rc = srv.p.wait(timeout=60)  # a 600 s drain with 10 s of work would not end in 60
    return True if rc == 1 and "second signal" in srv.log_text() else "exit %s" % rc


case("a second SIGTERM/SIGINT during the drain exits at once (status 1)",
     with_work(("--threads", "1", "--drain-timeout", "600", "--max-request-seconds", "120"),
               second_signal_exits_at_once))


def sighup_reopens_the_log():
    d = tempfile.mkdtemp()
    log = os.path.join(d, "syncplan.log")
    srv = Server("--log-file", log)
    try:
        post(srv, "/v1/plan", PLAN)
        os.rename(log, log + ".1")  # what logrotate does
        srv.p.send_signal(signal.SIGHUP)
        if not until(lambda: os.path.exists(log)):
            return "SIGHUP did not reopen the log"
        post(srv, "/v1/plan", PLAN)
        srv.p.send_signal(signal.SIGUSR1)
        code = post(srv, "/v1/plan", PLAN)[0]
        alive = srv.p.poll() is None
        new, old = open(log).read(), open(log + ".1").read()
        ok = alive and code == 200 and '"msg":"reopened"' in new and '"path":"/v1/plan"' in new and \
            '"msg":"start"' in old and '"msg":"start"' not in new
        return True if ok else (alive, code, new[-300:])
    finally:
        srv.stop()


case("SIGHUP (and SIGUSR1) reopen --log-file, and the server goes on", sighup_reopens_the_log)


# ---- slow clients ----------------------------------------------------------------------------

def trickle(s, pieces, pause):
    """Sends pieces() on a non-blocking socket every `pause` s until the server closes it (at
    most 30 s); returns what the server wrote."""
    got, end = bytearray(), time.monotonic() + 30
    s.setblocking(False)
    while time.monotonic() < end:
        try:
            s.send(pieces())
            chunk = s.recv(4096)
            if not chunk:
                break
            got += chunk
        except BlockingIOError:
            pass
        except (ConnectionResetError, BrokenPipeError):
            break
        time.sleep(pause)
    s.close()
    return bytes(got)


def header_deadline(srv):
    idle = srv.connect()  # a keep-alive connection between requests is not held to it
    idle.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
    read_response(idle)
    req = b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
    sent = iter(req[i:i + 1] for i in range(len(req)))
    got = trickle(srv.connect(), lambda: next(sent, b"x"), 0.2)  # a byte every 0.2 s
    if not got.startswith(b"HTTP/1.1 408"):
        return "got %r" % got[:100]
    idle.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
    still = split(read_response(idle))[0]
    n = srv.metric("syncplan_connections_closed_total", reason="header_timeout")
    return True if n >= 1 and still == 200 else (n, still)


case("headers trickled a byte at a time: 408 and closed at --header-timeout", with_server(("--header-timeout", "1"), header_deadline))


def body_rate(srv):
    s = srv.connect()
    s.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              b"Content-Length: 500000\r\n\r\n")
    got = trickle(s, lambda: b" " * 200, 0.1)  # 2 kB/s, half the minimum
    n = srv.metric("syncplan_connections_closed_total", reason="body_rate")
    logged = until(lambda: '"status":408' in srv.log_text())
    return True if got.startswith(b"HTTP/1.1 408") and n >= 1 and logged else (got[:80], n)


case("a body slower than --min-body-rate: 408 and closed", with_server(("--header-timeout", "1", "--min-body-rate", "4096"), body_rate))


def per_address_limit(srv):
    socks, served = [srv.connect(source="127.0.0.7") for _ in range(4)], 0
    for s in socks:
        try:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            served += split(read_response(s, 5))[0] == 200
        except OSError:
            pass
    for s in socks:
        s.close()
    code = srv.get("/healthz")[0]  # another address still gets in
    return True if served == 3 and code == 200 else (served, code)


case("--max-per-ip is the per-address limit (4 from one address: 3 served)", with_server(("--max-per-ip", "3"), per_address_limit))


# ---- the queue and the bytes in flight -------------------------------------------------------

def queue_full(srv, s):
    code, body, headers = post(srv, "/v1/plan", HARMONIC)
    small = post(srv, "/v1/plan", PLAN)[0]  # a closed form needs no place in the queue
    s.close()  # the study is cancelled: room again
    until(lambda: srv.metric("syncplan_requests_queued") == 0)
    again = post(srv, "/v1/plan", HARMONIC)[0]
    ok = code == 503 and headers.get("retry-after") == "1" and json.loads(body)["type"] == "/problems/overloaded" \
        and again == 200 and small == 200 and srv.metric("syncplan_requests_refused_busy_total") == 1
    return True if ok else (code, headers, small, again)


case("a full queue answers 503 with Retry-After, and takes work again once it has room",
     with_work(("--threads", "1", "--max-queue", "1", "--max-request-seconds", "120"), queue_full))


def inflight_budget(srv):
    a = srv.connect()  # 700 kB declared and on its way: holds its bytes
    a.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              b"Content-Length: 700000\r\n\r\n" + b" " * 1000)
    time.sleep(0.2)
    b = srv.connect()
    b.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              b"Content-Length: 700000\r\nExpect: 100-continue\r\n\r\n")
    code, body, headers = split(read_response(b, 10))
    small = post(srv, "/v1/plan", PLAN)[0]  # a small body still has its room
    a.close()
    b.close()
    ok = code == 503 and json.loads(body)["type"] == "/problems/overloaded" and small == 200
    return True if ok else (code, body[:120], small)


case("bodies beyond --max-inflight-bytes: 503 before 100 Continue; small bodies still served", with_server(("--max-inflight-bytes", str(1 << 20)), inflight_budget))


def rss_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        return int(re.search(r"VmRSS:\s+(\d+)", f.read()).group(1))


def slow_uploads_memory():
    if ASAN:
        return True  # ASan's allocator keeps freed memory: resident size says nothing there
    srv = Server("--max-inflight-bytes", str(8 << 20))
    try:
        time.sleep(0.3)
        before = rss_kb(srv.p.pid)
        socks = []
        for i in range(100):  # each declares 1 MiB and sends half of it, then stalls
            s = srv.connect(source="127.0.1.%d" % (1 + i % 200))
            s.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                      b"Content-Length: 1048576\r\n\r\n")
            socks.append(s)
        for s in socks:
            try:
                s.sendall(b" " * (512 * 1024))
            except OSError:
                pass
        time.sleep(0.5)
        grown = rss_kb(srv.p.pid) - before
        for s in socks:
            s.close()
        # at most the budget's 8 MiB of bodies, libmicrohttpd's 16 kB per connection and slack;
        # without a budget 100 x 512 kB would be held
        bound = 8 * 1024 + 100 * 16 + 8 * 1024
        return True if grown <= bound else "grew %d kB, bound %d kB" % (grown, bound)
    finally:
        srv.stop()


case("100 uploads of half a MiB each hold at most --max-inflight-bytes", slow_uploads_memory)


# ---- framing ---------------------------------------------------------------------------------

def framing(raw, code, ptype, hidden=None):
    def run():
        srv = Server()
        try:
            s = srv.connect()
            s.settimeout(10)
            s.sendall(raw)
            data = read_all(s, 10)  # the server closes after its one answer
            s.close()
            got, body, headers = split(data)
            if got != code or headers.get("connection", "").lower() != "close" or json.loads(body)["type"] != ptype:
                return (got, headers, data[:200])
            if data.count(b"HTTP/1.1 ") != 1:
                return "more than one answer: %r" % data[:300]
            srv.stop()
            if hidden and hidden in srv.log_text():
                return "the hidden request was executed"
            return True
        finally:
            srv.stop()
    return run


H = b"Host: x\r\nContent-Type: application/json\r\n"
case("Content-Length with Transfer-Encoding: 400 and close",
     framing(b"POST /v1/plan HTTP/1.1\r\n" + H + b"Content-Length: 3\r\nTransfer-Encoding: chunked\r\n\r\n"
             b"2\r\n{}\r\n0\r\n\r\n", 400, "/problems/bad-request"))
case("two Content-Lengths that differ: 400 and close, the hidden request never runs",
     framing(b"POST /v1/plan HTTP/1.1\r\n" + H + b"Content-Length: 0\r\nContent-Length: 37\r\n\r\n"
             b"GET /v1/smuggled HTTP/1.1\r\nHost: x\r\n\r\n", 400, "/problems/bad-request", "/v1/smuggled"))
case("Transfer-Encoding: xchunked: 501 at once",
     framing(b"POST /v1/plan HTTP/1.1\r\n" + H + b"Transfer-Encoding: xchunked\r\n\r\n{}", 501, "/problems/not-implemented"))
case("an obs-folded Transfer-Encoding: 400 and close",
     framing(b"POST /v1/plan HTTP/1.1\r\n" + H + b"Transfer-Encoding:\r\n chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n",
             400, "/problems/bad-request"))
case("two Transfer-Encoding headers: 400 and close",
     framing(b"POST /v1/plan HTTP/1.1\r\n" + H + b"Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked\r\n\r\n"
             b"2\r\n{}\r\n0\r\n\r\n", 400, "/problems/bad-request"))
case("Transfer-Encoding in an HTTP/1.0 request: 400 and close",
     framing(b"POST /v1/plan HTTP/1.0\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"
             b"2\r\n{}\r\n0\r\n\r\n", 400, "/problems/bad-request"))
case("%00 in the path: 400", framing(b"GET /healthz%00.txt HTTP/1.1\r\nHost: x\r\n\r\n", 400, "/problems/bad-request"))
case("%00 in the query: 400 (never the SVG)",
     framing(post_bytes("/v1/plan?format=svg%00", PLAN), 400, "/problems/bad-request"))


# ---- headers and open routes -----------------------------------------------------------------

def headers_everywhere(srv):
    answers = {p: srv.get(p) for p in ["/healthz", "/readyz", "/metrics", "/openapi.yaml", "/",
                                       "/examples.json", "/docs", "/problems/invalid-request", "/nope"]}
    answers["POST /v1/plan"] = post(srv, "/v1/plan", PLAN)
    answers["POST /v1/plan 422"] = post(srv, "/v1/plan", b"{}")
    answers["POST /v1/plan?format=svg"] = post(srv, "/v1/plan?format=svg", PLAN)
    for name, (code, _, h) in answers.items():
        if h.get("x-content-type-options") != "nosniff":
            return "%s: no nosniff" % name
        static = name in ("/openapi.yaml", "/", "/examples.json", "/docs", "/problems/invalid-request")
        if static:
            etag = h.get("etag", "")
            again = srv.get(name, b"If-None-Match: " + etag.encode() + b"\r\n")
            if not etag or again[0] != 304 or again[1] != b"" or "no-store" in h.get("cache-control", ""):
                return "%s: ETag %r, revalidated %s" % (name, etag, again[0])
        elif h.get("cache-control") != "no-store":
            return "%s: Cache-Control %r" % (name, h.get("cache-control"))
        rendered = h.get("content-type", "").startswith(("text/html", "image/svg"))
        if rendered and "frame-ancestors 'none'" not in h.get("content-security-policy", ""):
            return "%s: CSP %r" % (name, h.get("content-security-policy"))
    csp = answers["/"][2]["content-security-policy"]
    m = re.search(r"script-src ([^;]*)", csp)
    if not m or not re.fullmatch(r"'sha256-[A-Za-z0-9+/=]+'", m.group(1).strip()):
        return "the playground's script-src: %r" % csp
    # the API reference: its inline scripts pinned by hash, nothing from anywhere else
    csp = answers["/docs"][2].get("content-security-policy", "")
    m = re.search(r"script-src ([^;]*)", csp)
    if (not csp.startswith("default-src 'none';") or not m or
            not re.fullmatch(r"('sha256-[A-Za-z0-9+/=]+' ?)+", m.group(1).strip()) or
            re.search(r"https?:|\*|'self'", csp)):
        return "the reference's CSP: %r" % csp
    return True


case("nosniff everywhere, no-store on answers and problems, ETags on pages, CSP on what browsers render",
     with_server((), headers_everywhere))


def open_routes_as_the_readme_lists():
    readme = open(os.path.join(TOP, "README.md")).read()
    m = re.search(r"Open without the token: (.*)", readme)
    if not m:
        return "the README has no 'Open without the token:' line"
    listed = re.findall(r"`(/[^`]*)`", m.group(1).split(" (")[0])
    d = tempfile.mkdtemp()
    tok = os.path.join(d, "token")
    with open(tok, "w") as f:
        f.write("0123456789abcdef0123456789\n")
    os.chmod(tok, 0o600)
    srv = Server("--token-file", tok)
    try:
        for p in listed:
            path = p.replace("<type>", "invalid-request")
            if srv.get(path)[0] != 200:
                return "%s is listed as open but is not" % p
        for p in ["/v1/plan", "/v2/plan", "/nope", "/problems", "/metrics/x", "/.git/config"]:
            if srv.get(p)[0] != 401:
                return "%s answers without the token" % p
        for ep in ["plan", "pareto", "sweep", "batch", "inverse", "tolerance", "optimize"]:
            if post(srv, "/v1/" + ep, PLAN)[0] != 401:
                return "/v1/%s answers without the token" % ep
        return True if len(listed) >= 7 else listed
    finally:
        srv.stop()


case("with a token: exactly the README's open routes answer without it, all else 401", open_routes_as_the_readme_lists)


def metrics_count_every_route(srv):
    text = srv.get("/metrics")[1].decode()
    routes = ["/v1/plan", "/v1/pareto", "/v1/sweep", "/v1/batch", "/v1/inverse", "/v1/tolerance", "/v1/gearbox", "/v1/optimize", "/healthz",
              "/readyz", "/metrics", "/openapi.yaml", "/problems/*", "/", "/examples.json", "/docs"]
    for r in routes:  # a fresh server shows every route, at 0
        if 'syncplan_requests_total{route="%s",status="200"}' % r not in text:
            return "no 200 line for %s" % r
    for ep, f in (("inverse", "inverse-constant.json"), ("tolerance", "tolerance-corners.json"),
                  ("optimize", "optimize-triple-cone-ramp.json")):
        if post(srv, "/v1/" + ep, open(os.path.join(EX, f), "rb").read())[0] != 200:
            return "%s did not answer" % ep
        if srv.metric("syncplan_requests_total", route="/v1/" + ep, status="200") != 1:
            return "/v1/%s is not counted" % ep
    return True


case("/metrics counts every route, /v1/inverse, /v1/tolerance and /v1/optimize included", with_server((), metrics_count_every_route))


# ---- memory of CSV and SVG answers -----------------------------------------------------------

def peak_kb(args):
    """The peak resident memory of one `syncplan solve --peak-memory` (its VmHWM: getrusage of a
    child would count the Python that forked it), and its output."""
    r = subprocess.run([args[0], "solve", "--peak-memory"] + args[2:], capture_output=True)
    m = re.search(rb"peak resident memory: (\d+) kB", r.stderr)
    return int(m.group(1)) if m else 1 << 30, r.stdout


def memory_within_twice_the_answer():
    if ASAN:
        return True  # ASan's shadow memory and quarantine are no measure of the program's
    case_file = os.path.join(TOP, "tests", "fuzz", "regressions", "issue17-batch-csv-memory.json")
    base_kb, _ = peak_kb([BIN, "solve", "--format", "csv", "plan", os.path.join(EX, "plan.json")])
    lines = []
    for fmt in ("csv", "svg"):
        kb, out = peak_kb([BIN, "solve", "--format", fmt, "batch", case_file])
        bound = base_kb + 2 * len(out) // 1024 + 1024  # the constant: 1 MiB
        lines.append("%s: %d bytes, peak %d kB (a tiny request's %d kB; bound %d kB)" %
                     (fmt, len(out), kb, base_kb, bound))
        if len(out) == 0 or kb > bound:
            return "; ".join(lines)
    print("    " + "\n    ".join(lines))
    return True


case("batch-csv-memory.json as CSV and SVG peaks below twice its answer + 1 MiB", memory_within_twice_the_answer)

print("serving: %d passed, %d failed" % (sum(results), len(results) - sum(results)))
sys.exit(0 if all(results) else 1)
