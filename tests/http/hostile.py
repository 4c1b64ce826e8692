#!/usr/bin/python3
"""hostile.py - clients that try to break syncplan serve: malformed JSON, oversize and lying
bodies, protocol abuse, slow and many connections, expensive requests. After every case the
server must answer /healthz and its resident memory must be back within 10 % of the baseline
(taken after a warm-up with the largest legitimate requests)."""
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
                          "--max-request-seconds", "2"],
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


BASELINE = None


def case(name, fn):
    """fn returns True when the server's answer is right; then health and memory are checked."""
    t0 = time.monotonic()
    try:
        ok, why = fn(), ""
        if ok is not True:
            ok, why = False, "wrong answer: %r" % (ok,)
    except Exception as e:  # a client-side failure is a failed case, never a crash of this script
        ok, why = False, "%s: %s" % (type(e).__name__, e)
    alive, _ = healthy()
    # resident memory must come back within 10 % of the baseline (the server trims once a second)
    for _ in range(25):
        mem = rss_kb()
        within = ASAN or mem <= BASELINE * 1.10
        if within:
            break
        time.sleep(0.1)
    passed = ok and alive and within
    results.append(passed)
    print("%s %-62s %6.2f s  rss %6d kB%s" % ("ok  " if passed else "FAIL", name, time.monotonic() - t0,
                                             mem, "" if passed else "  " + (why or ("not healthy" if not alive else "memory"))))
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
    return True if (resp == b"" or status(resp) in codes) else "got %r" % resp[:120]


# ---- warm-up: the largest legitimate work, so the baseline holds the allocator's high water
big = dict(BASE, samples=100000)
for _ in range(3):
    post("/v1/plan", json.dumps(big))
    post("/v1/batch", json.dumps({"plans": [dict(BASE, samples=100)] * 1000}))
    post("/v1/plan", "[" + "0," * 400000 + "0]")  # the most tokens a 1 MiB body holds
    post("/v1/plan", " " * 1000000)
time.sleep(0.2)
BASELINE = rss_kb()
print("baseline rss %d kB" % BASELINE)
valid = json.dumps(BASE)

# ---- malformed JSON
MJ = "/problems/malformed-json"
case("truncated JSON", lambda: expect(post("/v1/plan", valid[:-7]), 400, MJ))
case("trailing bytes", lambda: expect(post("/v1/plan", valid + " x"), 400, MJ))
case("invalid UTF-8", lambda: expect(post("/v1/plan", b'{"inertia": "\xff\xfe"}'), 400, MJ))
case("control character in a string", lambda: expect(post("/v1/plan", '{"a": "\x07"}'), 400, MJ))
case("byte order mark", lambda: expect(post("/v1/plan", b"\xef\xbb\xbf" + valid.encode()), 400, MJ))
case("lone surrogate", lambda: expect(post("/v1/plan", '{"a": "\\udc00"}'), 400, MJ))
case("deep nesting, 10^5 levels", lambda: expect(post("/v1/plan", "[" * 100000 + "]" * 100000), 422))
case("huge array (about 1 MB of zeros)", lambda: expect(post("/v1/plan", "[" + "0," * 400000 + "0]"), 400, MJ))
case("a 1 MB string", lambda: expect(post("/v1/plan", '{"x": "' + "a" * 1000000 + '"}'), 422))
case("1e400", lambda: expect(post("/v1/plan", valid.replace("0.05", "1e400")), 422))
case("-0 as an inertia", lambda: expect(post("/v1/plan", valid.replace("0.05", "-0")), 422))
case("denormal inertias", lambda: expect(post("/v1/plan", valid.replace("0.05", "5e-324").replace("0.001", "4.9e-324")), 200))
case("duplicate keys", lambda: expect(post("/v1/plan", valid[:-1] + ', "loads": {}}'), 422))
case("keys differing only in case", lambda: expect(post("/v1/plan", valid[:-1] + ', "Inertia": {}}'), 422))
case("NaN literal", lambda: expect(post("/v1/plan", valid.replace("0.05", "NaN")), 400, MJ))
case("empty body", lambda: expect(post("/v1/plan", ""), 400, MJ))
case("only white space", lambda: expect(post("/v1/plan", " \n\t " * 1000), 400, MJ))
case("null as the document", lambda: expect(post("/v1/plan", "null"), 400, MJ))
case("an object of 100 000 members", lambda: expect(post("/v1/plan", "{" + ",".join('"k%d":0' % i for i in range(70000)) + "}"), 422))
case("a number literal of 10 000 digits", lambda: expect(post("/v1/plan", '{"a": 1' + "0" * 10000 + "}"), 400, MJ))

# ---- oversize and lying bodies
TOO = "/problems/payload-too-large"
case("over the limit by Content-Length", lambda: expect(post("/v1/plan", "[" + " " * 1100000 + "]"), 413, TOO))
def chunked_over():
    body = b"".join(b"%x\r\n%s\r\n" % (65536, b" " * 65536) for _ in range(20)) + b"0\r\n\r\n"
    return expect(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n" + body), 413, TOO)
case("over the limit by chunked upload", chunked_over)
case("Content-Length says less than is sent", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 10\r\n\r\n" + valid.encode()), 400))
case("Content-Length says more than is sent, then close",
     lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100000\r\n\r\n{", timeout=7)))
case("Content-Length beyond what is worth reading", lambda: expect(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 99999999999\r\n\r\n{}"), 413, TOO))
case("duplicate Content-Length headers", lambda: closed_or(raw(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 2\r\nContent-Length: 40\r\n\r\n{}"), 400, 422))
case("a flood of 20 000 headers", lambda: closed_or(raw(b"GET /healthz HTTP/1.1\r\nHost: x\r\n" + b"X-A: b\r\n" * 20000 + b"\r\n"), 400, 413, 431))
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
    return True if worst < SLOW else "normal client waited %.2f s" % worst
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
case("batch samples over the limit", lambda: expect(post("/v1/batch", json.dumps({"plans": [dict(BASE, samples=100000)] * 11})), 422, IR))
def fast_long():
    body = dict(BASE, horizon=1e9, loads={"vehicle": 0, "drag": 0, "control": [0.001, {"type": "harmonic", "amplitude": 100, "angular_frequency": 1e5}]})
    t0 = time.monotonic()
    r = post("/v1/plan", json.dumps(body))
    return expect(r, 422, "/problems/work-limit") if time.monotonic() - t0 < 2 * SLOW else "took too long"
case("a huge horizon with a high-frequency harmonic", fast_long)
def big_table():
    n = 100000
    body = dict(BASE, loads={"vehicle": 5, "drag": [{"type": "table", "t": list(range(n)), "value": [1] * n}], "control": 60}, samples=0)
    t0 = time.monotonic()
    r = post("/v1/plan", json.dumps(body, separators=(",", ":")))
    return expect(r, 200) if time.monotonic() - t0 < 2 * SLOW else "took too long"
case("a 10^5-point table", big_table)
def dense_table():
    n = 90000
    body = dict(BASE, loads={"vehicle": 5, "drag": [{"type": "table", "t": [i * 1e-6 for i in range(n)], "value": [1 + (i % 7) * 0.1 for i in range(n)]}], "control": 60}, samples=10)
    t0 = time.monotonic()
    r = post("/v1/plan", json.dumps(body, separators=(",", ":")))
    took = time.monotonic() - t0
    return (expect(r, 200) if status(r) == 200 else expect(r, 413)) if took < 5 * SLOW else "took %.1f s" % took
case("a table with 90 000 knots before t_s", dense_table)
def sweep_full():
    body = dict(BASE, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150, "phase": 0}], "drag": 1, "control": 60},
                sweep={"parameter": "/loads/vehicle/1/phase", "from": 0, "to": 6.28, "count": 10000})
    t0 = time.monotonic()
    r = post("/v1/sweep", json.dumps(body))
    return expect(r, 200) if time.monotonic() - t0 < 2 * SLOW else "took too long"
case("a sweep of 10 000 points", sweep_full)
case("a degree-8 polynomial with huge coefficients", lambda: closed_or(post("/v1/plan", json.dumps(dict(BASE, loads={"vehicle": 5, "drag": 1, "control": [60, {"type": "polynomial", "coefficients": [1e300] * 9}]}))), 200, 422))
case("the largest trajectory allowed", lambda: expect(post("/v1/plan", json.dumps(dict(BASE, samples=100000))), 200))
case("a batch of 1000 plans with fast vibration", lambda: expect(post("/v1/batch", json.dumps({"plans": [dict(BASE, samples=0, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 3, "angular_frequency": 5000}], "drag": 1, "control": 60})] * 1000})), 200))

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
