#!/usr/bin/python3
"""serving_wire.py - the serving layer on the wire: framing (smuggling, codings, NUL), headers on
every route, the open routes with a token, /metrics per route, and the memory of CSV and SVG
answers, each judged by what happens, never by how fast (serving_lib.py runs the cases)."""
from serving_lib import *  # noqa: F401,F403 (the suite's shared vocabulary)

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

summary("serving_wire")
