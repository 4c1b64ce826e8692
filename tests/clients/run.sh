#!/usr/bin/env bash
# run.sh - runs the README's Python client against a fresh server and checks what it says: the
# plan's t_s is the server's, the refusal's pointers, the sweep's 73 points and its plot; its
# usage without arguments; syncplan_client.py's problems as exceptions, a URL without http://.
BIN=${1:?usage: run.sh path/to/syncplan}
. "$(dirname "$0")/../http/lib.sh"
/usr/bin/python3 -c "import requests, matplotlib" 2>/dev/null ||
    { echo "clients: FAIL: python3-requests or python3-matplotlib is missing (tests/deps.sh installs them)" >&2; exit 1; }
start_server || exit 1
out="$TOP/build/clients"
mkdir -p "$out"
rm -f "$out/sweep-phase.png"
/usr/bin/python3 "$TOP/tests/clients/python_client.py" "127.0.0.1:$PORT" "$out" >"$TMP/said" 2>"$TMP/err"
rc=$?
cat "$TMP/said"
want=$(jq '.samples = 0' "$EXAMPLES/vibration-phase0.json" | "$BIN" solve plan | jq -r '.t_s')
check "the Python client runs" test $rc -eq 0
check "it prints the server's t_s" grep -q "t_s = $(printf '%.6f' "$want") s" "$TMP/said"
check "its sweep has 73 points and a plot" bash -c "grep -q '^73 points' '$TMP/said' && test -s '$out/sweep-phase.png'"
check "it takes a URL without http:// and prints the refusal's pointer" grep -q "^refused: 422 .* at /inertia/sleeve$" "$TMP/said"
usage() {
    local rc
    /usr/bin/python3 "$TOP/tests/clients/python_client.py" >"$TMP/o" 2>"$TMP/e"
    rc=$?
    [ $rc -eq 2 ] && grep -q "^Usage: python_client.py BASE_URL" "$TMP/e" && ! grep -q Traceback "$TMP/e"
}
check "without arguments: its usage, exit 2, no traceback" usage
check "--help: its usage, exit 0" bash -c "/usr/bin/python3 '$TOP/tests/clients/python_client.py' --help | grep -q BASE_URL"
# the module: every endpoint a method; a problem document raised with its status and pointers
module() {
    cd "$TOP/tests/clients" && BASE="$1" EXAMPLES="$EXAMPLES" /usr/bin/python3 - <<'PY'
import json, os
import syncplan_client as sc
c = sc.Client(os.environ["BASE"].replace("http://", ""))
ex = os.environ["EXAMPLES"]
for ep in sc.ENDPOINTS:
    name = {"sweep": "sweep-phase", "inverse": "inverse-constant", "tolerance": "tolerance-corners"}.get(ep, ep)
    answer = getattr(c, ep)(json.load(open("%s/%s.json" % (ex, name))))
    assert isinstance(answer, dict), ep
bad = json.loads('{"inertia":{"sleeve":-1,"ring":0.001,"gear":0.01},"speed":{"omega":100,"ring_ratio":2,'
                 '"gear_step":1.5},"loads":{"vehicle":5,"drag":1,"control":60},"colour":"red"}')
try:
    c.plan(bad)
    raise SystemExit("no Problem raised")
except sc.Problem as p:
    assert p.status == 422 and p.type == "/problems/invalid-request", p.document
    assert sorted(p.pointers) == ["/colour", "/inertia/sleeve", "/speed/gear_step"], p.pointers
    assert "/inertia/sleeve" in str(p)
assert c.csv("plan", json.load(open(ex + "/plan.json")))[0][0].startswith("t")
assert c.svg("plan", json.load(open(ex + "/plan.json"))).lstrip().startswith("<")
assert sc.base_url("localhost:8080/") == "http://localhost:8080"
assert sc.base_url("https://x.example") == "https://x.example"
print("module ok")
PY
}
check "syncplan_client: every endpoint, CSV, SVG, a Problem with its pointers" module "$BASE"
stop_server
finish clients
