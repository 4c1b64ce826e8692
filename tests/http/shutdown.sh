#!/usr/bin/env bash
# shutdown.sh - SIGTERM while a slow request is in flight: it finishes with 200, /readyz turns
# 503 on open connections, new connections are refused, and the server exits 0 in bounded time.
BIN=${1:?usage: shutdown.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"

# A batch that takes about a second on two threads (24 fast harmonics per plan).
/usr/bin/python3 "$HTTP_DIR/slow_batch.py" >"$TMP/slow.json"
start_server --drain-timeout 30 || exit 1
curl -s -o "$TMP/slow.out" -w '%{http_code}' -H 'Content-Type: application/json' \
    --data-binary @"$TMP/slow.json" "$BASE/v1/batch" >"$TMP/slow.code" &
CURL=$!
# a keep-alive connection opened before the signal, to watch /readyz through the drain
/usr/bin/python3 - "$PORT" "$SERVER_PID" >"$TMP/drain.txt" 2>&1 <<'PY' &
import http.client, os, signal, sys, time, socket
port, pid = int(sys.argv[1]), int(sys.argv[2])
c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
c.request("GET", "/readyz"); r = c.getresponse(); r.read(); print("before", r.status)
time.sleep(0.3)                      # the batch is in flight by now
os.kill(pid, signal.SIGTERM)
time.sleep(0.1)
c.request("GET", "/readyz"); r = c.getresponse(); r.read(); print("during", r.status)
try:
    socket.create_connection(("127.0.0.1", port), timeout=2).close(); print("new", "accepted")
except OSError:
    print("new", "refused")
PY
WATCH=$!
wait "$WATCH"
start=$(date +%s)
wait "$CURL"
wait_server # signalled once already: a second SIGTERM would end the drain at once
elapsed=$(( $(date +%s) - start ))
check "readyz is 200 before the signal" grep -qx "before 200" "$TMP/drain.txt"
check "readyz is 503 while draining" grep -qx "during 503" "$TMP/drain.txt"
check "no new connections while draining" grep -qx "new refused" "$TMP/drain.txt"
check "the request in flight finishes with 200" grep -qx 200 "$TMP/slow.code"
check "its answer is complete" jq -e '.results | length == 400 and all(.[]; .status == 200)' "$TMP/slow.out"
check "exit status 0" test "$SERVER_RC" -eq 0
check "exit within the drain bound" test "$elapsed" -le 30
check "draining and stopped are logged" bash -c "grep -q '\"msg\":\"draining\"' '$TMP/server.log' && grep -q '\"unfinished\":0' '$TMP/server.log'"

# One worker and three slow requests: two of them wait, accepted but not yet started, when the
# signal comes; they must be answered too.
start_server --threads 1 --drain-timeout 30 || exit 1
for i in 1 2 3; do
    curl -s -o "$TMP/q$i.out" -w '%{http_code}' -H 'Content-Type: application/json' \
        --data-binary @"$TMP/slow.json" "$BASE/v1/batch" >"$TMP/q$i.code" &
done
sleep 0.3
stop_server
wait
queued_ok() {
    for i in 1 2 3; do
        grep -qx 200 "$TMP/q$i.code" || { echo "request $i: $(cat "$TMP/q$i.code")"; return 1; }
    done
}
check "requests waiting behind a busy worker are answered too" queued_ok
check "exit status 0 after the queued requests" test "$SERVER_RC" -eq 0
# Every thread but the one waiting for the signal blocks SIGTERM (the pool's threads included): a
# thread that did not would take the signal, and its default action ends the process undrained.
# The pool's workers start with the first work that needs them: a sweep shared over three.
start_server --threads 3 || exit 1
jq '.sweep = {"parameter": "/loads/control", "from": 40, "to": 90, "count": 2000}' "$EXAMPLES/plan.json" >"$TMP/sweep.json"
curl -s -o /dev/null -H 'Content-Type: application/json' --data-binary @"$TMP/sweep.json" "$BASE/v1/sweep"
blocked_everywhere() {
    local open=0 blocked=0 t mask
    for t in /proc/"$SERVER_PID"/task/*; do
        mask=$(awk '/^SigBlk:/ {print $2}' "$t/status")
        if (( (16#$mask >> 14) & 1 )); then blocked=$((blocked + 1)); else open=$((open + 1)); fi
    done
    echo "threads blocking SIGTERM: $blocked, not blocking: $open"
    [ "$open" -le 1 ] && [ "$blocked" -ge 5 ] # 3 connection threads and 2 pool threads at least
}
check "every thread but the signal waiter blocks SIGTERM" blocked_everywhere
stop_server
check "exit status 0 with a pool" test "$SERVER_RC" -eq 0
finish shutdown
