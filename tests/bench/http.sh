#!/usr/bin/env bash
# http.sh - `make bench-http`: wrk against syncplan serve and against the ceiling program, the
# servers pinned to core 0 and wrk to core 1, 64 connections, BENCH_SECONDS (10) per scenario.
# BASELINE_BIN=path/to/an/older/syncplan adds that build's figures, measured in the same run
# (alternating with this one), and the ratio of the two.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin="$top/build/syncplan"
ceiling="$top/build/ceiling"
secs=${BENCH_SECONDS:-10}
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$tmp"' EXIT
cores=$(nproc)
pin_server="taskset -c 0"
pin_wrk="taskset -c $((cores > 1 ? 1 : 0))"

# the scenarios' requests, made here so the figures need nothing else
/usr/bin/python3 - "$tmp" <<'PY'
import json, sys
d = sys.argv[1]
base = {"inertia": {"sleeve": 0.05, "ring": 0.001, "gear": 0.01},
        "speed": {"omega": 100, "ring_ratio": 1.2, "gear_step": 1.5},
        "loads": {"vehicle": 5, "drag": 1, "control": 60}}
harm = dict(base, loads={"vehicle": [5, {"type": "harmonic", "amplitude": 8, "angular_frequency": 150, "phase": 0.3},
                                     {"type": "harmonic", "amplitude": 4, "angular_frequency": 420, "phase": -1},
                                     {"type": "harmonic", "amplitude": 2, "angular_frequency": 1100, "phase": 2}],
                         "drag": 1, "control": 60}, samples=101)
cases = {"a": ("plan", dict(base, samples=0)), "b": ("plan", dict(base, samples=101)),
         "c": ("plan", harm), "d": ("plan", dict(base, samples=10000)),
         "e": ("batch", {"plans": [dict(base, samples=0, loads=dict(base["loads"], control=40 + i)) for i in range(100)]})}
for k, (ep, body) in cases.items():
    open(f"{d}/{k}.json", "w").write(json.dumps(body))
    open(f"{d}/{k}.ep", "w").write(ep)
PY
declare -A names
names[a]="(a) constant plan, samples 0"; names[b]="(b) constant plan, 101 samples"
names[c]="(c) 3-harmonic plan, 101 samples"; names[d]="(d) constant plan, 10 000 samples"
names[e]="(e) batch of 100 plans"
declare -A targets
targets[a]=">= 0.80, p99 <= 2 ms"; targets[b]=">= 0.50"; targets[c]=">= 0.30"; targets[d]=">= 0.30"
targets[e]="(none)"

run_wrk() { # port path body -> "req/s p50 p99 MB/s"
    BODY_FILE=$3 URL_PATH=$2 $pin_wrk wrk -t1 -c64 -d"${secs}s" --latency -s "$top/tests/bench/post.lua" \
        "http://127.0.0.1:$1" >"$tmp/wrk.txt"
    awk '/Requests\/sec/ {r=$2} /^ +50%/ {p50=$2} /^ +99%/ {p99=$2}
         /Transfer\/sec/ {t=$2; if (t ~ /GB/) m=t*1024; else if (t ~ /MB/) m=t*1; else if (t ~ /KB/) m=t/1024; else m=t/1048576}
         /Non-2xx/ {bad=$NF} END {printf "%s %s %s %.1f %s\n", r, p50, p99, m, (bad == "" ? 0 : bad)}' "$tmp/wrk.txt"
}

. "$top/tests/lib.sh"
wait_port() { wait_http "http://127.0.0.1:$1/"; }

baseline=${BASELINE_BIN:-}
echo "HTTP benchmark: wrk 1 thread, 64 connections, ${secs} s per run; servers on core 0 (1 thread), wrk on core 1"
[ -z "$baseline" ] || echo "baseline: $baseline, run right after each scenario's own run"
printf '%-36s %10s %9s %9s %9s | %10s %9s | %6s  %s\n' scenario "req/s" p50 p99 "MB/s" "ceiling" "p99" ratio target
for k in a b c d e; do
    ep=$(cat "$tmp/$k.ep")
    "$bin" solve "$ep" "$tmp/$k.json" >"$tmp/$k.answer"
    $pin_server "$bin" serve --port 18481 --threads 1 --log-level warn >/dev/null 2>&1 &
    spid=$!
    wait_port 18481
    read -r rps p50 p99 mbs bad < <(run_wrk 18481 "/v1/$ep" "$tmp/$k.json")
    kill -TERM $spid; wait $spid || true
    if [ -n "$baseline" ]; then
        $pin_server "$baseline" serve --port 18483 --threads 1 --log-level warn >/dev/null 2>&1 &
        bpid=$!
        wait_port 18483
        read -r brps bp50 bp99 bmbs bbad < <(run_wrk 18483 "/v1/$ep" "$tmp/$k.json")
        kill -TERM $bpid; wait $bpid || true
    fi
    $pin_server "$ceiling" 18482 1 "$tmp/$k.answer" &
    cpid=$!
    wait_port 18482
    read -r crps cp50 cp99 cmbs cbad < <(run_wrk 18482 "/v1/$ep" "$tmp/$k.json")
    kill -TERM $cpid; wait $cpid || true
    ratio=$(awk -v a="$rps" -v b="$crps" 'BEGIN {printf "%.2f", a / b}')
    printf '%-36s %10s %9s %9s %9s | %10s %9s | %6s  %s%s\n' "${names[$k]}" "$rps" "$p50" "$p99" "$mbs" "$crps" "$cp99" "$ratio" \
        "${targets[$k]}" "$([ "$bad" = 0 ] || echo "  ($bad non-2xx!)")"
    if [ -n "$baseline" ]; then
        printf '%-36s %10s %9s %9s %9s | %21s | %6s  %s\n' "  baseline" "$brps" "$bp50" "$bp99" "$bmbs" "this / baseline" \
            "$(awk -v a="$rps" -v b="$brps" 'BEGIN {printf "%.2f", a / b}')" "(ceiling ratio $(awk -v a="$brps" -v b="$crps" 'BEGIN {printf "%.2f", a / b}'))"
    fi
done
