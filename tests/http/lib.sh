#!/usr/bin/env bash
# lib.sh - shared by the HTTP suites: start and stop `syncplan serve --port 0`, count checks.
# Sourced with BIN set to the syncplan binary; defines start_server, stop_server, finish and post
# (check and the waits come from tests/lib.sh).
set -u
HTTP_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TOP=$(cd "$HTTP_DIR/../.." && pwd)
. "$TOP/tests/lib.sh"
EXAMPLES="$TOP/api/examples"
suite_begin
TMP=$TEST_TMP
SERVER_PID=
trap 'stop_server >/dev/null 2>&1; suite_cleanup' EXIT

# With SYNCPLAN_URL set (a container, or nginx in front of replicas) the suites test that server
# instead of starting one; SYNCPLAN_PROXIED=1 says a proxy answers in front of it.
EXTERNAL=${SYNCPLAN_URL:+1}
PROXIED=${SYNCPLAN_PROXIED:-}

# start_server [FLAGS...]: starts the server on a free loopback port; sets PORT and BASE.
start_server() {
    if [ -n "$EXTERNAL" ]; then
        BASE=$SYNCPLAN_URL
        PORT=${BASE##*:}
        return 0
    fi
    "$BIN" serve --port 0 "$@" >"$TMP/server.out" 2>"$TMP/server.log" &
    SERVER_PID=$!
    PORT=$(listening_port "$TMP/server.out" "$SERVER_PID") || { cat "$TMP/server.log" >&2; return 1; }
    BASE="http://127.0.0.1:$PORT"
    wait_ready "$BASE"
}

# stop_server: SIGTERM, then waits; sets SERVER_RC. Bounded: SIGKILL after 30 s.
stop_server() {
    SERVER_RC=0
    [ -n "$SERVER_PID" ] || return 0
    kill -TERM "$SERVER_PID" 2>/dev/null
    wait_server
}

# wait_server: waits for a server that was already signalled (a second SIGTERM would make it
# exit at once); sets SERVER_RC. Bounded: SIGKILL after 30 s.
wait_server() {
    SERVER_RC=0
    [ -n "$SERVER_PID" ] || return 0
    local i
    for i in $(seq 1 300); do
        kill -0 "$SERVER_PID" 2>/dev/null || break
        sleep 0.1
    done
    kill -KILL "$SERVER_PID" 2>/dev/null
    wait "$SERVER_PID"
    SERVER_RC=$?
    SERVER_PID=
}

finish() { suite_end "$1"; } # suite name

# post PATH FILE [curl args...]: the body to stdout, "status content-type" to $TMP/meta
post() {
    local path=$1 file=$2
    shift 2
    curl -s -o "$TMP/body" -w '%{http_code} %{content_type}' -H 'Content-Type: application/json' \
        --data-binary @"$file" "$@" "$BASE$path" >"$TMP/meta"
    cat "$TMP/body"
}
