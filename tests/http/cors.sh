#!/usr/bin/env bash
# cors.sh - CORS off by default; with --cors-origin, preflight answered and responses marked.
BIN=${1:?usage: cors.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"

start_server || exit 1
no_cors() {
    curl -s -D "$TMP/h" -o /dev/null -H 'Origin: https://tool.example' -H 'Content-Type: application/json' \
        --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan"
    ! grep -qi '^access-control-' "$TMP/h" &&
        [ "$(curl -s -o /dev/null -w '%{http_code}' -X OPTIONS "$BASE/v1/plan")" = 405 ]
}
check "CORS off: no headers, OPTIONS is 405" no_cors
stop_server

start_server --cors-origin https://tool.example || exit 1
preflight() {
    curl -s -D "$TMP/h" -o /dev/null -w '%{http_code}' -X OPTIONS -H 'Origin: https://tool.example' \
        -H 'Access-Control-Request-Method: POST' -H 'Access-Control-Request-Headers: content-type' \
        "$BASE/v1/sweep" >"$TMP/code"
    [ "$(cat "$TMP/code")" = 204 ] &&
        grep -qi '^access-control-allow-origin: https://tool.example' "$TMP/h" &&
        grep -qi '^access-control-allow-methods: POST, OPTIONS' "$TMP/h" &&
        grep -qi '^access-control-allow-headers: .*content-type' "$TMP/h" &&
        grep -qi '^access-control-max-age: ' "$TMP/h"
}
check "CORS on: preflight 204 with its headers" preflight
marked() {
    curl -s -D "$TMP/h" -o /dev/null -H 'Origin: https://tool.example' -H 'Content-Type: application/json' \
        --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan"
    grep -qi '^access-control-allow-origin: https://tool.example' "$TMP/h" && grep -qi '^vary: origin' "$TMP/h"
}
check "CORS on: answers carry Access-Control-Allow-Origin" marked
refusals_marked() {
    curl -s -D "$TMP/h" -o /dev/null -H 'Origin: https://tool.example' -H 'Content-Type: application/json' \
        -d '{"x":1}' "$BASE/v1/plan"
    grep -qi '^access-control-allow-origin: https://tool.example' "$TMP/h"
}
check "CORS on: problem documents are readable by the browser too" refusals_marked
allow_lists_options() {
    curl -s -D "$TMP/h" -o /dev/null -X GET "$BASE/v1/plan"
    grep -qi '^allow: POST, OPTIONS' "$TMP/h"
}
check "CORS on: 405 lists OPTIONS in Allow" allow_lists_options
stop_server
finish cors
