#!/usr/bin/python3
"""serving.py - one client never stalls, sinks or fools another: each behaviour of the serving
layer judged by what happens (answers, log lines, /metrics counters, work that stops), never by
how fast: cancellation, deadlines, the enforced drain, signals, slow clients, the queue and the
bytes in flight (the wire's cases, framing to memory, are serving_wire.py's).

Each case starts its own `syncplan serve --port 0` with the flags it needs (serving_lib.py)."""
from serving_lib import *  # noqa: F401,F403 (the suite's shared vocabulary)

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

summary("serving")
