#!/usr/bin/python3
"""hostile.py - clients that try to break syncplan serve: malformed JSON, oversize and lying
bodies, protocol abuse, slow and many connections, expensive requests. After every case the
server must answer /healthz with the right answer to the case.

Memory is judged so that the verdict never depends on where a timer stands: the server runs one
worker thread (the same allocations in the same order every time), each costly case runs
REPS times, and resident memory is read at rest after each repetition, always the same way: the
least reading over a quiet window longer than the server's once-a-second trim, so each reading
is a trimmed one. The first repetition warms; the readings after the third and later ones must
not grow past the one after the second by more than GROWTH_KB: a leak of 128 kB or more per
request fails.
Smaller leaks are LeakSanitizer's: under ASan (SYNCPLAN_UNDER_ASAN) memory is not read, and the
server's exit status at the end (LSan reports a leak as a non-zero exit) is checked instead."""
import json
import os
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time

BIN = sys.argv[1]
# Under ASan freed memory sits in its quarantine and everything runs slower: memory is then not
# judged, and time bounds stretch.
ASAN = bool(os.environ.get("SYNCPLAN_UNDER_ASAN"))
SLOW = 5.0 if ASAN else 1.0
TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EX = os.path.join(TOP, "api", "examples")
BASE = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": 5, "drag": 1, "control": 60}}
results = []


def start():
    log = tempfile.TemporaryFile()
    p = subprocess.Popen([BIN, "serve", "--port", "0", "--log-level", "warn", "--timeout", "5",
                          "--max-request-seconds", "2", "--threads", "1"],
                         stdout=subprocess.PIPE, stderr=log, env=dict(os.environ, MALLOC_ARENA_MAX="2"))
    line = p.stdout.readline().decode()
    port = int(re.search(r":(\d+)$", line.strip()).group(1))
    return p, port


PROC, PORT = start()


def rss_kb():
    with open("/proc/%d/status" % PROC.pid) as f:
        return int(re.search(r"VmRSS:\s+(\d+)", f.read()).group(1))


def raw(data, source="127.0.0.1", timeout=10.0, read=True, until_close=False):
    """Sends bytes on a new connection; returns what came back: one response, or everything
    until the server closes (until_close), or what came before a timeout."""
    s = socket.create_connection(("127.0.0.1", PORT), timeout=timeout, source_address=(source, 0))
    try:
        s.sendall(data)
        if not read:
            return b""
        out = bytearray()
        while True:
            try:
                chunk = s.recv(65536)
            except (socket.timeout, ConnectionResetError):
                break
            if not chunk:
                break
            out += chunk
            if not until_close and b"\r\n\r\n" in out:
                head, _, body = out.partition(b"\r\n\r\n")
                m = re.search(rb"[Cc]ontent-[Ll]ength: (\d+)", head)
                if m and len(body) >= int(m.group(1)) and b"Connection: close" not in head:
                    break
        return bytes(out)
    finally:
        s.close()


def post(path, body, extra=b"", ctype=b"application/json"):
    if isinstance(body, str):
        body = body.encode()
    head = b"POST " + path.encode() + b" HTTP/1.1\r\nHost: x\r\nContent-Type: " + ctype + \
        b"\r\nContent-Length: " + str(len(body)).encode() + b"\r\n" + extra + b"\r\n"
    return raw(head + body)


def status(resp):
    m = re.match(rb"HTTP/1\.[01] (\d{3})", resp)
    return int(m.group(1)) if m else None


def healthy():
    t0 = time.monotonic()
    r = raw(b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", timeout=3)
    return status(r) == 200, time.monotonic() - t0


REPS = 1 if ASAN else 4  # repetitions of a costly case: the first warms, the others are judged
GROWTH_KB = 256
QUIET_S = 1.25  # longer than the server's trim period (1 s)


def rest_rss_kb():
    """Resident memory at rest: the least of readings every 50 ms over QUIET_S with nothing in
    flight. The window always holds one of the server's trims, so this is a trimmed reading."""
    low, end = rss_kb(), time.monotonic() + QUIET_S
    while time.monotonic() < end:
        time.sleep(0.05)
        low = min(low, rss_kb())
    return low


def case(name, fn, costly=False):
    """fn returns True when the server's answer is right; then health, and for a costly case
    memory from repetition to repetition."""
    t0 = time.monotonic()
    reps = REPS if costly else 1
    ok, why, readings = True, "", []
    for _ in range(reps):
        try:
            got = fn()
            if got is not True:
                ok, why = False, "wrong answer: %r" % (got,)
        except Exception as e:  # a client-side failure is a failed case, never a crash of this script
            ok, why = False, "%s: %s" % (type(e).__name__, e)
        if not ok:
            break
        if reps > 1:
            readings.append(rest_rss_kb())
    alive, _ = healthy()
    # the first repetition warms (allocator caches, glibc's mmap threshold): the reading after
    # the second is the baseline, and the later ones must not grow past it
    growth = max(readings[2:]) - readings[1] if len(readings) > 2 else 0
    flat = growth <= GROWTH_KB
    passed = ok and alive and flat
    results.append(passed)
    mem = "rss %s kB" % "/".join(str(r) for r in readings) if readings else ""
    print("%s %-62s %6.2f s  %s%s" % ("ok  " if passed else "FAIL", name, time.monotonic() - t0, mem,
                                      "" if passed else "  " + (why or ("not healthy" if not alive else
                                                                        "memory grew %d kB from repetition to repetition" % growth))))
    sys.stdout.flush()


def expect(resp, code, ptype=None):
    if status(resp) != code:
        return "status %s: %r" % (status(resp), resp[:200])
    if ptype is not None:
        body = resp.partition(b"\r\n\r\n")[2]
        doc = json.loads(body)
        if doc.get("type") != ptype:
            return doc
    return True


def closed_or(resp, *codes):
    """For protocol violations only: RFC 9112 lets a server answer a malformed message with a
    4xx or close the connection without one, and libmicrohttpd does either depending on where in
    the message it stops reading; each caller lists the statuses that name its violation. What
    the case checks is that no other answer comes (no 200, no 5xx) and that the server stays
    healthy (checked after every case)."""
    return True if (resp == b"" or status(resp) in codes) else "got %r" % resp[:120]


valid = json.dumps(BASE)

# ---- malformed JSON
MJ = "/problems/malformed-json"
case("truncated JSON", lambda: expect(post("/v1/plan", valid[:-7]), 400, MJ))
case("trailing bytes", lambda: expect(post("/v1/plan", valid + " x"), 400, MJ))
case("invalid UTF-8", lambda: expect(post("/v1/plan", b'{"inertia": "\xff\xfe"}'), 400, MJ))
case("control character in a string", lambda: expect(post("/v1/plan", '{"a": "\x07"}'), 400, MJ))
case("byte order mark", lambda: expect(post("/v1/plan", b"\xef\xbb\xbf" + valid.encode()), 400, MJ))
case("lone surrogate", lambda: expect(post("/v1/plan", '{"a": "\\udc00"}'), 400, MJ))
case("deep nesting, 10^5 levels", lambda: expect(post("/v1/plan", "[" * 100000 + "]" * 100000), 422), costly=True)
case("huge array (about 1 MB of zeros)", lambda: expect(post("/v1/plan", "[" + "0," * 400000 + "0]"), 400, MJ), costly=True)
case("a 1 MB string", lambda: expect(post("/v1/plan", '{"x": "' + "a" * 1000000 + '"}'), 422), costly=True)
case("1e400", lambda: expect(post("/v1/plan", valid.replace("0.05", "1e400")), 422))
case("-0 as an inertia", lambda: expect(post("/v1/plan", valid.replace("0.05", "-0")), 422))
def denormal():
    # the impulse underflows to 0: a 422 naming the members, never a 200 with t_s = 0 and nulls
    r = post("/v1/plan", valid.replace("0.05", "5e-324").replace("0.001", "4.9e-324"))
    got = expect(r, 422, "/problems/invalid-request")
    if got is not True:
        return got
    pointers = [e["pointer"] for e in json.loads(r.partition(b"\r\n\r\n")[2])["errors"]]
    return True if {"/inertia/sleeve", "/inertia/ring", "/speed/omega"} <= set(pointers) else pointers
case("denormal inertias", denormal)
case("duplicate keys", lambda: expect(post("/v1/plan", valid[:-1] + ', "loads": {}}'), 422))
case("keys differing only in case", lambda: expect(post("/v1/plan", valid[:-1] + ', "Inertia": {}}'), 422))
case("NaN literal", lambda: expect(post("/v1/plan", valid.replace("0.05", "NaN")), 400, MJ))
case("empty body", lambda: expect(post("/v1/plan", ""), 400, MJ))
case("only white space", lambda: expect(post("/v1/plan", " \n\t " * 1000), 400, MJ))
case("null as the document", lambda: expect(post("/v1/plan", "null"), 400, MJ))
def many_members():
    # 100 000 distinct three-character keys: 8 bytes a member, so the body stays under 1 MiB and
    # reaches the decoder (which lists the first 100 unknown members)
    alphabet = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
    keys = (a + b + c for a in alphabet for b in alphabet for c in alphabet)
    body = "{" + ",".join('"%s":0' % k for k, _ in zip(keys, range(100000))) + "}"
    assert body.count(":") == 100000 and len(body) < 1 << 20, len(body)
    r = post("/v1/plan", body)
    got = expect(r, 422, "/problems/invalid-request")
    if got is not True:
        return got
    doc = json.loads(r.partition(b"\r\n\r\n")[2])
    return True if len(doc["errors"]) + doc.get("errors_omitted", 0) >= 100000 else doc["detail"]
case("an object of 100 000 members", many_members, costly=True)
case("a number literal of 10 000 digits", lambda: expect(post("/v1/plan", '{"a": 1' + "0" * 10000 + "}"), 400, MJ))

# ---- oversize and lying bodies
TOO = "/problems/payload-too-large"
case("over the limit by Content-Length", lambda: expect(post("/v1/plan", "[" + " " * 1100000 + "]"), 413, TOO), costly=True)
def chunked_over():
    body = b"".join(b"%x\r\n%s\r\n" % (65536, b" " * 65536) for _ in range(20)) + b"0\r\n\r\n"
    return expect(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n" + body), 413, TOO)
case("over the limit by chunked upload", chunked_over, costly=True)
case("Content-Length says less than is sent", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 10\r\n\r\n" + valid.encode()), 400))
case("Content-Length says more than is sent, then close",
     lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100000\r\n\r\n{", timeout=7)))
case("Content-Length beyond what is worth reading", lambda: expect(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 99999999999\r\n\r\n{}"), 413, TOO))
case("duplicate Content-Length headers", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 2\r\nContent-Length: 40\r\n\r\n{}"), 400, 422))
case("a flood of 20 000 headers", lambda: closed_or(raw(b"GET /healthz HTTP/1.1\r\nHost: x\r\n" + b"X-A: b\r\n" * 20000 + b"\r\n"), 400, 413, 431), costly=True)
case("a 100 kB URL", lambda: closed_or(raw(b"GET /" + b"a" * 100000 + b" HTTP/1.1\r\nHost: x\r\n\r\n"), 400, 404, 414, 431))
case("one 64 kB header", lambda: closed_or(raw(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + b"b" * 65536 + b"\r\n\r\n"), 400, 413, 431))

# ---- protocol
case("unknown method", lambda: expect(raw(b"FROB /v1/plan HTTP/1.1\r\nHost: x\r\n\r\n"), 405))
case("TRACE", lambda: expect(raw(b"TRACE /healthz HTTP/1.1\r\nHost: x\r\n\r\n"), 405))
case("CONNECT", lambda: closed_or(raw(b"CONNECT 127.0.0.1:22 HTTP/1.1\r\nHost: x\r\n\r\n"), 400, 404, 405))
case("HTTP/1.0", lambda: expect(raw(b"POST /v1/plan HTTP/1.0\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%s" % (len(valid), valid.encode())), 200))
def pipelined():
    one = b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"
    last = b"GET /readyz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"
    r = raw(one * 3 + last, until_close=True)
    return True if r.count(b"HTTP/1.1 200") == 4 else r[:300]
case("pipelined requests", pipelined)
case("client closes mid-body", lambda: raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 5000\r\n\r\n" + b"{" * 100, read=False) == b"")
case("client closes mid-headers", lambda: raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Ty", read=False) == b"")
case("binary garbage instead of HTTP", lambda: closed_or(raw(os.urandom(4096)), 400))
case("an HTTP/2 preface", lambda: closed_or(raw(b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n"), 400, 404, 405, 505))
case("a request line without a version", lambda: closed_or(raw(b"GET /healthz\r\n\r\n"), 400))
case("HTTP/1.1 without Host", lambda: expect(raw(b"GET /healthz HTTP/1.1\r\n\r\n"), 400))
case("Transfer-Encoding and Content-Length together", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 3\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n"), 400, 422))
case("an invalid chunk size", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n0\r\n\r\n"), 400))
case("a wrong media type", lambda: expect(post("/v1/plan", valid, ctype=b"text/plain"), 415))

# ---- slow and many
def slowloris():
    socks = []
    for i in range(200):
        s = socket.create_connection(("127.0.0.1", PORT), timeout=5, source_address=("127.0.0.4", 0))
        socks.append(s)
    stop = time.monotonic() + 3.0
    req = b"POST /v1/plan HTTP/1.1\r\nHost: x\r\n"
    k, worst = 0, 0.0
    while time.monotonic() < stop:
        for s in socks:
            try:
                s.send(req[k % len(req):k % len(req) + 1])
            except OSError:
                pass
        k += 1
        t0 = time.monotonic()
        r = post("/v1/plan", valid)
        worst = max(worst, time.monotonic() - t0)
        if status(r) != 200:
            return "normal client got %r" % r[:80]
        time.sleep(max(0.0, 1.0 - (time.monotonic() - t0)))
    for s in socks:
        s.close()
    # starving would show as a normal request timing out (10 s): every one got its 200
    print("    slowloris: the normal client waited at most %.3f s" % worst)
    return True
case("200 connections sending headers one byte per second", slowloris)
def idle_flood():
    socks, refused = [], 0
    for i in range(2000):
        try:
            socks.append(socket.create_connection(("127.0.0.1", PORT), timeout=2,
                                                  source_address=("127.0.%d.%d" % (1 + i // 200, 2 + i % 200), 0)))
        except OSError:
            refused += 1
    time.sleep(0.5)
    t0 = time.monotonic()
    r = post("/v1/plan", valid)
    took = time.monotonic() - t0
    for s in socks:
        s.close()
    # the connection limit (1024) holds: the normal client may be turned away at the limit, but
    # once the idle connections go, it is served again
    time.sleep(0.5)
    again = status(post("/v1/plan", valid))
    return True if again == 200 else "after the flood: %s (during: %s in %.2f s, %d refused)" % (again, status(r), took, refused)
case("2000 idle connections from many addresses", idle_flood)
def per_ip():
    socks, served = [], 0
    for i in range(300):
        socks.append(socket.create_connection(("127.0.0.1", PORT), timeout=2, source_address=("127.0.0.9", 0)))
    for s in socks:
        try:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            served += b"200" in s.recv(1024)
        except OSError:
            pass
    for s in socks:
        s.close()
    # at most --max-per-ip (256) of them are served; the rest are closed
    return True if 0 < served <= 256 else "served %d of 300 from one address" % served
case("the per-IP limit from one address", per_ip)

# ---- expensive requests: refused or done within a documented bound
IR = "/problems/invalid-request"
case("samples over the limit", lambda: expect(post("/v1/plan", json.dumps(dict(BASE, samples=100001))), 422, IR))
case("sweep points over the limit", lambda: expect(post("/v1/sweep", json.dumps(dict(BASE, sweep=[{"parameter": "/loads/control", "from": 60, "to": 90, "count": 200}, {"parameter": "/speed/omega", "from": 50, "to": 150, "count": 200}]))), 422, IR))
case("batch size over the limit", lambda: expect(post("/v1/batch", json.dumps({"plans": [BASE] * 1001})), 422, IR))
def batch_samples_over():
    # 1.1 million samples: over the batch's samples and, as JSON, over the answer's size; either
    # refusal names its limit
    r = post("/v1/batch", json.dumps({"plans": [dict(BASE, samples=100000)] * 11}))
    got = expect(r, 422)
    if got is not True:
        return got
    doc = json.loads(r.partition(b"\r\n\r\n")[2])
    return True if doc["type"] in (IR, "/problems/answer-too-large") else doc
case("batch samples over the limit", batch_samples_over)
def fast_long():
    # the longest horizon allowed (1e6 s) with a mean net torque that needs 2530 s, under a
    # harmonic whose period is 63 us: the search's step cap (20 000) stops it
    body = dict(BASE, horizon=1e6, loads={"vehicle": 0, "drag": 0, "control": [0.001, {"type": "harmonic", "amplitude": 100, "angular_frequency": 1e5}]})
    return expect(post("/v1/plan", json.dumps(body)), 422, "/problems/work-limit")
case("a huge horizon with a high-frequency harmonic", fast_long)
IMPULSE = 100 * (0.05 * 0.5 + 0.001 * 0.3)


def answer_of(r):
    return json.loads(r.partition(b"\r\n\r\n")[2])


def big_table():
    # a drag table of 10^5 points, constant 1 N*m: t_s is eq. (20) with M_d = 1
    n = 100000
    body = json.dumps(dict(BASE, loads={"vehicle": 5, "drag": [{"type": "table", "t": list(range(n)), "value": [1] * n}], "control": 60}, samples=0),
                      separators=(",", ":"))
    assert len(body) < 1 << 20, len(body)  # it must reach the solver, not the 413
    t0 = time.monotonic()
    r = post("/v1/plan", body)
    took = time.monotonic() - t0
    got = expect(r, 200)
    if got is not True:
        return got
    t_s = answer_of(r)["t_s"]
    return True if abs(t_s - IMPULSE / 54) <= 1e-12 * t_s else (t_s, took)
case("a 10^5-point table", big_table, costly=True)


def first_root_of_table(ts, vs, q0):
    """t_s for Q_c = q0 - drag(t), drag piecewise linear through (ts, vs) and held at the ends:
    the first zero of G = integral of Q_c - impulse, segment by segment (exact quadratics)."""
    g = -IMPULSE
    if ts[0] > 0:  # held at vs[0] before the first knot
        q = q0 - vs[0]
        if q > 0 and g + q * ts[0] >= 0:
            return -g / q
        g += q * ts[0]
    for k in range(len(ts) - 1):
        h = ts[k + 1] - ts[k]
        qa, qb = q0 - vs[k], q0 - vs[k + 1]
        end = g + h * (qa + qb) / 2
        if end >= 0:  # G(ts[k] + x) = g + qa x + (qb - qa) x^2 / (2 h)
            a, b, c = (qb - qa) / (2 * h), qa, g
            x = -c / b if a == 0 else (-b + (b * b - 4 * a * c) ** 0.5) / (2 * a)
            return ts[k] + x
        g = end
    q = q0 - vs[-1]
    return ts[-1] - g / q


def dense_table():
    # 60 000 knots 1 us apart, so about 47 000 lie before t_s; the body stays under 1 MiB
    n = 60000
    ts = [i / 1e6 for i in range(n)]
    vs = [i % 7 for i in range(n)]
    body = json.dumps(dict(BASE, loads={"vehicle": 5, "drag": [{"type": "table", "t": ts, "value": vs}], "control": 60}, samples=10),
                      separators=(",", ":"))
    assert len(body) < 1 << 20, len(body)
    t0 = time.monotonic()
    r = post("/v1/plan", body)
    took = time.monotonic() - t0
    got = expect(r, 200)
    if got is not True:
        return got
    t_s, want = answer_of(r)["t_s"], first_root_of_table(ts, vs, 55.0)
    knots_before = sum(1 for t in ts if t < t_s)
    return True if abs(t_s - want) <= 1e-9 * want and knots_before > 40000 else (t_s, want, knots_before, took)
case("a table with 47 000 knots before t_s", dense_table, costly=True)
def sweep_full():
    body = dict(BASE, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150, "phase": 0}], "drag": 1, "control": 60},
                sweep={"parameter": "/loads/vehicle/1/phase", "from": 0, "to": 6.28, "count": 10000})
    r = post("/v1/sweep", json.dumps(body))
    got = expect(r, 200)
    if got is not True:
        return got
    doc = answer_of(r)
    counts = doc["counts"]
    # every point is solved, or (on a slow machine) left for the 2 s budget: never dropped
    solved = [t for t in doc["t_s"] if t is not None]
    return True if (counts["ok"] + counts["time_budget"] == 10000 and counts["ok"] == len(solved) > 0
                    and all(0 < t <= 60 for t in solved)) else counts
case("a sweep of 10 000 points", sweep_full, costly=True)
def huge_polynomial():
    # G(t) = (60 + 1e300) t + 1e300 (t^2/2 + ...) - impulse: the t term rules, so
    # t_s = impulse / 1e300 = 2.53e-300 s, a normal double; every number of the answer is finite
    r = post("/v1/plan", json.dumps(dict(BASE, samples=11, loads={"vehicle": 5, "drag": 1, "control": [60, {"type": "polynomial", "coefficients": [1e300] * 9}]})))
    got = expect(r, 200)
    if got is not True:
        return got
    text = r.partition(b"\r\n\r\n")[2]
    t_s = answer_of(r)["t_s"]
    return True if abs(t_s - IMPULSE / 1e300) <= 1e-12 * t_s and b"null" not in text.replace(b'"t_s_static":null', b"") else t_s
case("a degree-8 polynomial with huge coefficients", huge_polynomial)
case("the largest trajectory allowed", lambda: expect(post("/v1/plan", json.dumps(dict(BASE, samples=100000))), 200), costly=True)
case("a batch of 1000 plans with fast vibration", lambda: expect(post("/v1/batch", json.dumps({"plans": [dict(BASE, samples=0, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 3, "angular_frequency": 5000}], "drag": 1, "control": 60})] * 1000})), 200), costly=True)

def worst_batch():
    # every plan runs the t_s search to its 20 000-step cap over 64 fast harmonics per load
    # (about 0.1 s each, far past the request's 2 s budget together); each is within its caps,
    # and the batch must come back at about the budget, its tail unsolved
    def terms(base):
        return [base] + [{"type": "harmonic", "amplitude": 1, "angular_frequency": 20000 + 7 * k} for k in range(63)]
    plan = dict(BASE, samples=0, horizon=1e6,
                loads={"vehicle": terms(5), "drag": terms(1), "control": terms(6.001)})
    body = json.dumps({"plans": [plan] * 80}, separators=(",", ":"))
    t0 = time.monotonic()
    r = post("/v1/batch", body)
    took = time.monotonic() - t0
    answer = r.partition(b"\r\n\r\n")[2]
    if status(r) != 200 or b"max-request-seconds" not in answer:
        return "status %s after %.1f s: %r (body %d bytes)" % (status(r), took, answer[:160], len(body))
    return True if took < 2 + 3 * SLOW else "took %.1f s" % took
case("a batch of worst-case plans stops at the request budget", worst_batch)

PROC.terminate()
rc = PROC.wait(timeout=30)
results.append(rc == 0)
print("%s server exits 0 after it all" % ("ok  " if rc == 0 else "FAIL"))
print("hostile: %d passed, %d failed" % (sum(results), len(results) - sum(results)))
sys.exit(0 if all(results) else 1)
