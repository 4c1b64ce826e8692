#!/usr/bin/env bash
# lib.sh - what every bash suite shares; sourced, defines functions and the endpoint rule only.

# endpoint_of FILE: the endpoint an example or request file is for, from its name: pareto*,
# sweep*, batch*, inverse*, tolerance*, gearbox*, shift* and optimize* are for those endpoints, everything else for
# plan. One rule for all suites (tests/openapi/validate.mjs reads ENDPOINT_PREFIXES below).
ENDPOINT_PREFIXES="pareto sweep batch inverse tolerance gearbox shift optimize"
endpoint_of() {
    local name p
    name=$(basename "$1" .json)
    for p in $ENDPOINT_PREFIXES; do
        case $name in "$p"*) echo "$p"; return ;; esac
    done
    echo plan
}

# suite_begin: the counters check() keeps and TEST_TMP, a temporary directory for the checks'
# output (suites may keep their own files in it; suite_cleanup removes it unless KEEP_TMP).
suite_begin() {
    TEST_PASS=0
    TEST_FAIL=0
    TEST_TMP=$(mktemp -d)
}
suite_cleanup() { [ -n "${KEEP_TMP:-}" ] || rm -rf "$TEST_TMP"; }

# check NAME COMMAND...: runs the command; counts a pass when it succeeds, else prints
# "FAIL: NAME" and the first lines of what it wrote (stderr, then stdout). TIME_CHECKS=1 prints
# each check's duration.
check() {
    local name=$1 t0
    t0=$(date +%s%N)
    shift
    if "$@" >"$TEST_TMP/out" 2>"$TEST_TMP/err"; then
        TEST_PASS=$((TEST_PASS + 1))
        [ -z "${TIME_CHECKS:-}" ] || echo "  $(( ($(date +%s%N) - t0) / 1000000 )) ms  $name" >&2
    else
        TEST_FAIL=$((TEST_FAIL + 1))
        echo "FAIL: $name" >&2
        sed 's/^/    /' "$TEST_TMP/err" "$TEST_TMP/out" | head -20 >&2
    fi
}

# pass NAME / fail NAME: a check decided by the suite itself.
pass() { TEST_PASS=$((TEST_PASS + 1)); }
fail() { TEST_FAIL=$((TEST_FAIL + 1)); echo "FAIL: $1" >&2; }

# suite_end NAME: "NAME: P passed, F failed"; succeeds when nothing failed and something passed.
suite_end() {
    echo "$1: $TEST_PASS passed, $TEST_FAIL failed"
    [ "$TEST_FAIL" -eq 0 ] && [ "$TEST_PASS" -gt 0 ]
}

# wait_ready URL [TRIES]: until GET URL/readyz answers 200, 0.05 s apart (default 100 tries).
wait_ready() {
    local i
    for i in $(seq 1 "${2:-100}"); do
        [ "$(curl -s -o /dev/null -w '%{http_code}' "$1/readyz")" = 200 ] && return 0
        sleep 0.05
    done
    echo "$1 did not become ready" >&2
    return 1
}

# wait_http URL [TRIES]: until anything answers HTTP at URL (a server without /readyz).
wait_http() {
    local i
    for i in $(seq 1 "${2:-100}"); do
        curl -s -o /dev/null "$1" && return 0
        sleep 0.05
    done
    echo "$1 did not answer" >&2
    return 1
}

# listening_port FILE PID: the port `syncplan serve` printed to FILE ("syncplan listening on
# http://ADDR:PORT"), waiting up to 5 s while PID runs.
listening_port() {
    local i port
    for i in $(seq 1 100); do
        port=$(sed -n 's|^syncplan listening on https\{0,1\}://.*:\([0-9]*\)$|\1|p' "$1")
        [ -n "$port" ] && { echo "$port"; return 0; }
        kill -0 "$2" 2>/dev/null || return 1
        sleep 0.05
    done
    return 1
}

# free_port: a TCP port free on 127.0.0.1 now.
free_port() {
    /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
