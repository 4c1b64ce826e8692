#!/usr/bin/env bash
# load.sh - a bounded wrk run (LOAD_SECONDS, 30 by default; 256 connections) mixing valid and
# invalid requests: no valid request fails (the server is deterministic, so a valid request can
# only fail as a 5xx, a socket error or a timeout), the share of 200s matches the mix, resident
# memory stays flat, and the latency percentiles are reported.
BIN=${1:?usage: load.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
secs=${LOAD_SECONDS:-30}
/usr/bin/python3 - "$TMP" <<'PY'
import json, sys
d = sys.argv[1]
base = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": 5, "drag": 1, "control": 60}}
harm = dict(base, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150, "phase": 0}], "drag": 1, "control": 60})
files = {
    "valid-plan.json": ("/v1/plan", dict(base, samples=11)),
    "valid-harmonic.json": ("/v1/plan", dict(harm, samples=21, gradient=True)),
    "valid-sweep.json": ("/v1/sweep", dict(harm, sweep={"parameter": "/loads/vehicle/1/phase", "from": 0, "to": 6, "count": 50})),
    "valid-pareto.json": ("/v1/pareto", dict(base, loads={"vehicle": 5, "drag": 1}, control_max=100, points=21)),
    "bad-json.json": ("/v1/plan", '{"inertia": {"sleeve": 0.05,'),
    "bad-contract.json": ("/v1/plan", dict(base, inertia={"sleeve": -1, "ring": 0, "gear": 0.01}, colour="red")),
    "bad-nosync.json": ("/v1/plan", dict(base, loads={"vehicle": 5, "drag": 1, "control": 2})),
}
with open(d + "/requests.txt", "w") as r:
    for name, (path, body) in files.items():
        open(d + "/" + name, "w").write(body if isinstance(body, str) else json.dumps(body))
        r.write("%s %s\n" % (path, name))
PY
start_server --max-per-ip 512 --log-level warn || exit 1
( for i in $(seq 1 "$secs"); do
      grep VmRSS "/proc/$SERVER_PID/status" | awk '{print $2}'
      sleep 1
  done ) >"$TMP/rss" &
sampler=$!
LOAD_DIR=$TMP wrk -t2 -c256 -d"${secs}s" --timeout 10s -s "$HTTP_DIR/load.lua" "$BASE" >"$TMP/wrk.txt" 2>&1
wait "$sampler"
sed -n '/^status\|^errors\|^latency\|^requests/p' "$TMP/wrk.txt" | sort
no_failures() {
    ! grep -Eq '^status 5[0-9][0-9] ' "$TMP/wrk.txt" &&
        grep -q '^errors connect 0 read 0 write 0 timeout 0 ' "$TMP/wrk.txt"
}
check "no 5xx, no socket error, no timeout under load" no_failures
mix() { # 4 of the 7 requests are valid
    awk '/^status / {n[$2] = $3; t += $3} END {
        v = n[200] / t; printf "200s: %.3f of %d answers (4/7 = 0.571)\n", v, t
        exit !(v > 0.55 && v < 0.60 && n[400] > 0 && n[422] > 0 && t > 1000)}' "$TMP/wrk.txt"
}
check "the share of 200s matches the mix of valid requests" mix
flat() { # resident memory in the last two thirds grows less than 10 % over its first value there
    awk -v s="$secs" 'NR > s / 3 { if (!first) first = $1; if ($1 > max) max = $1 }
        END { printf "rss %d -> max %d kB\n", first, max; exit !(max <= first * 1.10) }' "$TMP/rss"
}
check "resident memory stays flat" flat
cat "$TMP/out"
check "healthy after the load" bash -c "curl -s $BASE/healthz | grep -q ok"
stop_server
check "exits 0 after the load" test "$SERVER_RC" -eq 0
finish load
