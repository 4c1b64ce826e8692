#!/usr/bin/env bash
# routes.sh - every route and example over HTTP, every status with its problem and headers,
# HEAD, keep-alive, chunked uploads, Expect: 100-continue, metrics and logs.
BIN=${1:?usage: routes.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
start_server || { echo "routes: cannot start"; exit 1; }

# CLI and HTTP give byte-identical bodies for every example, with status 200 and JSON.
same_as_cli() {
    local f=$1 ep
    ep=$(endpoint_of "$f")
    post "/v1/$ep" "$f" >"$TMP/http"
    "$BIN" solve "$ep" "$f" >"$TMP/cli"
    cmp "$TMP/http" "$TMP/cli" && [ "$(cat "$TMP/meta")" = "200 application/json" ]
}
for f in "$EXAMPLES"/*.json; do
    check "HTTP = CLI for $(basename "$f")" same_as_cli "$f"
done

status_is() { # expected-status expected-type problem-type, then curl args
    local want=$1 type=$2 ptype=$3
    shift 3
    curl -s -o "$TMP/b" -D "$TMP/h" -w '%{http_code} %{content_type}' "$@" >"$TMP/meta"
    [ "$(cat "$TMP/meta")" = "$want $type" ] || { cat "$TMP/meta"; return 1; }
    grep -qi '^content-length: ' "$TMP/h" || { echo "no Content-Length"; return 1; }
    [ -z "$ptype" ] || jq -e --arg t "$ptype" --argjson s "$want" \
        '.type == $t and .status == $s and (.title|type) == "string"' "$TMP/b" >/dev/null
}
P=application/problem+json
J='-H Content-Type:application/json'
check "400 malformed JSON" status_is 400 $P /problems/malformed-json $J -d '{"inertia": ' "$BASE/v1/plan"
check "400 trailing bytes" status_is 400 $P /problems/malformed-json $J -d '{} {}' "$BASE/v1/plan"
check "400 not an object" status_is 400 $P /problems/malformed-json $J -d '[1]' "$BASE/v1/plan"
check "404 unknown path" status_is 404 $P /problems/not-found "$BASE/v2/plan"
check "404 unknown path with a body" status_is 404 $P /problems/not-found $J -d '{}' "$BASE/v1/plans"
check "415 form body" status_is 415 $P /problems/unsupported-media-type -d '{}' "$BASE/v1/plan"
check "415 text/json" status_is 415 $P /problems/unsupported-media-type -H 'Content-Type: text/json' -d '{}' "$BASE/v1/plan"
check "200 with charset parameter" status_is 200 application/json "" -H 'Content-Type: application/json; charset=utf-8' \
    --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan"
check "422 invalid request" status_is 422 $P /problems/invalid-request $J -d '{"inertia":{}}' "$BASE/v1/plan"
check "422 no synchronization" status_is 422 $P /problems/no-synchronization $J \
    -d '{"inertia":{"sleeve":0.05,"ring":0.001,"gear":0.01},"speed":{"omega":100,"ring_ratio":1.2,"gear_step":1.5},"loads":{"vehicle":5,"drag":1,"control":3}}' "$BASE/v1/plan"
allow_is() { # path method allow
    curl -s -o /dev/null -D "$TMP/h" -w '%{http_code}' -X "$2" "$BASE$1" >"$TMP/code"
    [ "$(cat "$TMP/code")" = 405 ] && grep -qi "^allow: $3"$'\r'"\?$" "$TMP/h"
}
check "405 GET /v1/plan with Allow: POST" allow_is /v1/plan GET POST
check "405 DELETE /v1/batch with Allow: POST" allow_is /v1/batch DELETE POST
check "405 GET /v1/shift with Allow: POST" allow_is /v1/shift GET POST
check "405 POST /healthz with Allow: GET, HEAD" allow_is /healthz POST "GET, HEAD"
check "405 OPTIONS without CORS" allow_is /v1/plan OPTIONS POST
big_body() { head -c 1100000 /dev/zero | tr '\0' ' '; }
over_limit_by_length() {
    big_body >"$TMP/big"
    status_is 413 $P /problems/payload-too-large $J --data-binary @"$TMP/big" "$BASE/v1/plan"
}
check "413 over the limit by Content-Length" over_limit_by_length
over_limit_expect() {
    big_body >"$TMP/big"
    status_is 413 $P /problems/payload-too-large $J -H 'Expect: 100-continue' --data-binary @"$TMP/big" "$BASE/v1/plan" -v 2>"$TMP/v"
    ! grep -q "100 Continue" "$TMP/v" # refused before the body was sent
}
# a proxy answers 100 Continue itself and forwards the body
[ -n "$PROXIED" ] || check "413 with Expect: 100-continue, before the body is sent" over_limit_expect
over_limit_chunked() {
    big_body >"$TMP/big"
    status_is 413 $P /problems/payload-too-large $J -H 'Transfer-Encoding: chunked' --data-binary @"$TMP/big" "$BASE/v1/plan"
}
check "413 over the limit by chunked upload" over_limit_chunked
chunked_ok() {
    post /v1/plan "$EXAMPLES/plan.json" -H 'Transfer-Encoding: chunked' >"$TMP/http"
    "$BIN" solve plan "$EXAMPLES/plan.json" | cmp - "$TMP/http"
}
check "chunked upload is answered like a plain one" chunked_ok
expect_continue() {
    post /v1/batch "$EXAMPLES/batch.json" -H 'Expect: 100-continue' -v 2>"$TMP/v" >"$TMP/http"
    grep -q "HTTP/1.1 100 Continue" "$TMP/v" && "$BIN" solve batch "$EXAMPLES/batch.json" | cmp - "$TMP/http"
}
check "Expect: 100-continue" expect_continue
head_matches_get() {
    local path len
    for path in /healthz /readyz /metrics /openapi.yaml; do
        # a HEAD, then a GET on the same connection: body bytes after the HEAD would corrupt it
        curl -sv -I "$BASE$path" --next -o "$TMP/b" -w '%{http_code}' "$BASE$path" >"$TMP/h" 2>"$TMP/v"
        grep -q "Re-using existing connection" "$TMP/v" || return 1
        len=$(sed -n 's/^[Cc]ontent-[Ll]ength: \([0-9]*\).*/\1/p' "$TMP/h" | head -1)
        [ -n "$len" ] && [ "$len" -gt 0 ] && grep -q '200$' "$TMP/h" || return 1
        [ "$path" = /metrics ] || [ "$(stat -c %s "$TMP/b")" -eq "$len" ] || return 1
    done
}
check "HEAD: headers with a Content-Length, no body" head_matches_get
keep_alive() {
    curl -sv -o /dev/null "$BASE/healthz" --next -H 'Content-Type: application/json' --data-binary @"$EXAMPLES/plan.json" \
        -o /dev/null "$BASE/v1/plan" --next -o /dev/null "$BASE/nope" --next -o /dev/null "$BASE/readyz" 2>"$TMP/v"
    [ "$(grep -c 'Re-using existing connection' "$TMP/v")" -eq 3 ]
}
check "keep-alive: four requests on one connection, refusals included" keep_alive
health() {
    curl -s "$BASE/healthz" | jq -e --arg v "$("$BIN" --version | cut -d' ' -f2)" '.status == "ok" and .version == $v' >/dev/null &&
        curl -s "$BASE/readyz" | jq -e '.status == "ready"' >/dev/null
}
check "healthz and readyz" health
openapi_served() {
    curl -s -D "$TMP/h" "$BASE/openapi.yaml" | cmp - "$TOP/api/openapi.yaml" && grep -qi '^content-type: application/yaml' "$TMP/h"
}
check "/openapi.yaml is the document" openapi_served
metrics_parse() {
    curl -s "$BASE/metrics" >"$TMP/metrics"
    promtool check metrics <"$TMP/metrics"
}
check "/metrics passes promtool check metrics" metrics_parse
metrics_count() {
    local before after
    before=$(curl -s "$BASE/metrics" | sed -n 's/^syncplan_requests_total{route="\/v1\/pareto",status="200"} //p')
    post /v1/pareto "$EXAMPLES/pareto.json" >/dev/null
    post /v1/pareto "$EXAMPLES/pareto.json" >/dev/null
    after=$(curl -s "$BASE/metrics" | sed -n 's/^syncplan_requests_total{route="\/v1\/pareto",status="200"} //p')
    [ "$after" -eq $((before + 2)) ] &&
        curl -s "$BASE/metrics" | grep -q '^syncplan_request_duration_seconds_count{route="/v1/pareto"} [1-9]' &&
        curl -s "$BASE/metrics" | grep -q '^syncplan_requests_in_flight 1$' # this request itself
}
# behind a load balancer each /metrics is one replica's
[ -n "$PROXIED" ] || check "/metrics counts requests by route and status" metrics_count

# Every problem type the code can answer with resolves to a page: GET /problems/<name> is 200
# HTML that names the type and its status; an unknown name is a 404 problem.
problem_pages() {
    local t code n=0
    for t in $(grep -rhoE '"/problems/[a-z-]+' "$TOP/api" "$TOP/service" | sort -u | cut -c12-); do
        code=$(curl -s -o "$TMP/page" -w '%{http_code} %{content_type}' "$BASE/problems/$t")
        [ "$code" = "200 text/html; charset=utf-8" ] || { echo "/problems/$t: $code"; return 1; }
        grep -q "<code>/problems/$t</code>" "$TMP/page" || { echo "/problems/$t: no name"; return 1; }
        n=$((n + 1))
    done
    [ "$n" -ge 12 ] && [ "$(curl -s -o /dev/null -w '%{http_code}' "$BASE/problems/nonsense")" = 404 ]
}
check "every problem type resolves to its page" problem_pages

if [ -n "$EXTERNAL" ]; then
    finish routes
    exit $?
fi
stop_server
check "SIGTERM exits 0" test "$SERVER_RC" -eq 0
logs_are_json() {
    jq -e -c . "$TMP/server.log" >/dev/null &&
        jq -e -s 'map(.msg) | (index("start") == 0) and (.[-1] == "stopped") and (map(select(. == "request")) | length > 20)' "$TMP/server.log" >/dev/null &&
        jq -e -s 'map(select(.msg == "request")) | all(has("method") and has("path") and has("status") and has("bytes") and has("duration_ms"))' "$TMP/server.log" >/dev/null
}
check "logs are JSON lines: start, one per request, stop" logs_are_json
finish routes
